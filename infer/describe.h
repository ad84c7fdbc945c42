// Describer: the paper's describe module (after "Tracking Module", Nikdel & Vaughan). Of the
// tracked features, those within range_m (5 m, inclusive) of the robot are placed by Q, the
// angle between the robot->feature line and the robot's heading:
//   Q = atan2(y, x) of the feature in the robot frame (x forward, y left, REP 103), so Q is
//   positive to the LEFT (counter-clockwise), in (-180°, 180°].
//   "left"  if  50° < Q < 120°,   "front" if |Q| < 30°,   "right" if -120° < Q < -50°,
// and nothing in the gaps (30..50°, beyond 120°); all bounds strict, as in the paper (which
// writes the left range with negative angles, i.e. Q clockwise-positive; same sides here).
//
// Announcing: a feature is stable once it has been seen in >= min_frames frames and its
// class has not changed for >= min_class_age_s. A stable feature in range and in a direction
// is announced once; it is announced again only when its class differs from the class it was
// last announced with. The features announced at one update are grouped by class, one
// sentence per class in FeatureClass order, plural when more than one feature:
//   "closed-room on the right", "corridors on the left and right", "corridor in front",
//   "open-rooms on the left, in front and on the right".
#ifndef NAVFEAT_INFER_DESCRIBE_H_
#define NAVFEAT_INFER_DESCRIBE_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "infer/tracker.h"

namespace navfeat::infer {

struct DescribeOptions {
  double range_m = 5.0;
  double front_max_deg = 30.0;  // front: |Q| < front_max_deg
  double side_min_deg = 50.0;   // left / right: side_min_deg < |Q| < side_max_deg
  double side_max_deg = 120.0;
  int min_frames = 3;            // stable: seen in at least this many frames ...
  double min_class_age_s = 0.5;  // ... with the class unchanged for at least this long
};

enum class Direction { kLeft = 0, kFront = 1, kRight = 2 };

// Q in degrees, positive to the left, of a global point seen from a robot at `robot`.
double BearingDeg(const Pose2& robot, const Eigen::Vector2d& p_m);
// The direction of a bearing, or none in the gaps.
std::optional<Direction> DirectionOf(double q_deg, const DescribeOptions& options);

// "closed-room", "open-room", "corridor" (the paper's names).
const char* SpokenName(FeatureClass cls);
// One class group: e.g. (kCorridor, 2, {left, right}) -> "corridors on the left and right".
// `directions` need not be sorted or unique; count > 1 makes the name plural.
std::string Phrase(FeatureClass cls, int count, const std::vector<Direction>& directions);

struct Sentence {
  double time_s = 0.0;
  FeatureClass cls = FeatureClass::kClosedRoom;
  std::string text;
  std::vector<int> feature_ids;  // ascending
};
// "[12.30 s] open-room on the left", the time counted from origin_s.
std::string FormatSentence(const Sentence& s, double origin_s = 0.0);

class Describer {
 public:
  explicit Describer(const DescribeOptions& options = {});

  // The sentences to say at `time_s` for a robot at `robot` given the tracker's features.
  std::vector<Sentence> Update(double time_s, const Pose2& robot,
                               const std::vector<TrackedFeature>& features);

  bool IsStable(const TrackedFeature& f, double time_s) const;
  const DescribeOptions& options() const { return options_; }

 private:
  DescribeOptions options_;
  std::map<int, FeatureClass> announced_;  // id -> class it was last announced with
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_DESCRIBE_H_
