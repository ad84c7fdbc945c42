// Tracker: the paper's tracking module ("Tracking Module", Nikdel & Vaughan). Detections of
// every frame are stored as points in the global (SLAM map) frame; all live points are
// clustered by single linkage — two points belong to one cluster iff a chain of points joins
// them with every link short enough, i.e. the connected components of a radius graph, which
// does not depend on the order points arrived in. The paper links any two points within 1 m
// (TrackLink::Paper()). Class-aware linking (TrackLink, not in the paper) gives two points of
// the same own (argmax) class a link length per class and two points of different classes
// their own, shorter one (0: never): the three mouths of a T, 1.1-1.6 m apart, or a door
// beside a corridor mouth then stay apart instead of chaining into one feature. In
// each cluster P(class) = P(class | object) * P(object) is averaged over the points for each
// of the three classes, the most probable class wins (ties: the lower FeatureClass), and the
// cluster sits at the mean of the points whose own (argmax) class is the winner (none: the
// mean of all points weighted by their P(winner)). A point lives `lifetime_s` (30 s) after its
// detection: it is dropped at the first update with time_s - detection time >= lifetime_s.
//
// Ids (deterministic): every point remembers the id of the cluster it was in. After
// re-clustering, the (old id, new cluster) pairs are visited oldest id first (then most shared
// points, then the cluster's earliest point) and an id goes to the first free cluster it
// reaches. So on a merge the oldest id survives and the others end; on a split the id stays
// with the part holding most of its points and the others get new ids. A cluster of new
// points only takes the id of an archived final feature of its class's link length (a revisit)
// (within the link length of the cluster's class), else a new id (1, 2, ...).
//
// Field of view: a feature is in view iff, in the robot frame, it lies in the detector's
// robot-centred square crop (|x|, |y| <= half_extent_m) and inside the laser fan
// (|bearing| <= fan_half_angle_rad, 135° for the 270° SICK LMS-111) and within max_range_m.
// A feature is final while it is out of view: when it leaves, its state is frozen (the
// paper evaluates a feature once it has left the field of view) and reported as is; if it
// comes back into view it is live again. When all points of a final feature have expired it
// moves to the archive (Map()); a non-final feature whose points expire is dropped.
//
// Support (confirmation, not in the paper): a track is reported — features(), Map(), and so
// the describer, features.json and the evaluation — only once it is confirmed: its cluster
// holds live points of at least `support.min_frames` distinct updates AND the sum of its
// live points' detection probabilities P(own class) reaches `support.min_support`. So one
// frame's false detection, which a low detection threshold lets through, never becomes a
// feature, while a real one is seen in frame after frame. Confirmation is kept: a cluster
// holding a point of a confirmed track (after a merge or split) is confirmed, and so is an
// archived feature given back on a revisit. An unconfirmed track follows the deletion rule
// above except that it is never archived: when its points expire it is dropped, final or
// not (tentative() lists the unconfirmed live tracks). Unconfirmed tracks take ids too, so
// reported ids may have gaps. Class and position are the same evidence-weighted cluster
// values as before (the class's mean P over all points), confirmed or not. The paper's rule
// (every track reported at once) is min_frames 1, min_support 0 (TrackSupport::Paper()).
//
// Frames: robot frame x forward, y left (REP 103); robot poses and all feature positions are
// in the global map frame of common/map/grid.h, Pose2 conventions (slam/pose2.h).
#ifndef NAVFEAT_INFER_TRACKER_H_
#define NAVFEAT_INFER_TRACKER_H_

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "dataset/targets.h"
#include "slam/pose2.h"

namespace navfeat::infer {

using common::map::FeatureClass;
using slam::Pose2;

struct FieldOfView {
  double half_extent_m = dataset::kNetworkViewM / 2;  // the detector crop (GridOptions)
  double fan_half_angle_rad = 135.0 * M_PI / 180.0;   // 270° laser fan
  double max_range_m = INFINITY;                      // no extra range limit by default
};

// Whether a global-frame point is in the field of view of a robot at `robot` (boundaries
// count as inside).
bool InFieldOfView(const FieldOfView& view, const Pose2& robot, const Eigen::Vector2d& p_m);

// When a track is confirmed (reported): both conditions, over its cluster's live points.
struct TrackSupport {
  int min_frames = 3;        // distinct updates with a point in the cluster
  double min_support = 0.0;  // sum of the points' P(own class)
  // The paper: every track is reported from its first detection.
  static TrackSupport Paper() { return {1, 0.0}; }
  bool operator==(const TrackSupport&) const = default;
};

// "paper" (1 frame, support 0), "frames=N", "support=S" or "frames=N+support=S"; the
// condition not named keeps the paper's value (1 frame, support 0). Throws Error naming
// what was expected.
TrackSupport ParseTrackSupport(const std::string& text);
// The canonical text of a rule: "paper", "frames=3", "support=1.5", "frames=2+support=1".
std::string TrackSupportName(const TrackSupport& support);
// The commands' help text for a support rule.
inline constexpr char kTrackSupportHelp[] =
    "when a track is reported (infer/tracker.h): paper (every track at once, the paper's "
    "rule), frames=N (its cluster holds detections of >= N frames), support=S (their "
    "P(class) sum to >= S) or frames=N+support=S";

// Single-linkage link lengths (a link of exactly this length joins). Two points whose own
// (argmax) class is c link within same_class_m[c]; two points of different classes within
// cross_class_m (0: never). cross_class_m may not exceed any same_class_m (points of one
// class closer than the cross link are then always joined, which keeps clustering linear).
struct TrackLink {
  std::array<double, 3> same_class_m{1.0, 1.0, 1.0};  // by FeatureClass
  double cross_class_m = 1.0;
  // Mode split (not in the paper), by FeatureClass, 0: off. A cluster whose class is c and
  // whose points spread beyond mode_m[c] from their mean is split at the density modes of
  // its points (mean shift with a flat kernel of radius mode_m[c], each point weighted by
  // its P(own class)); each point goes to the mode it climbs to, modes closer than
  // mode_m[c] / 2 are one. Single linkage chains the detections of neighbouring features
  // (the mouths of one junction, 1.1-1.6 m apart) through the scatter between them; the
  // modes stay apart.
  std::array<double, 3> mode_m{0.0, 0.0, 0.0};
  // The paper: any two points within 1 m, whatever their classes.
  static TrackLink Paper() { return {}; }
  // The default (chosen on the validation buildings, docs/runtime.md "Track links"): corridor
  // mouths link within 0.6 m, points of different classes within 0.5 m, the rest 1 m, and
  // corridor clusters split at their modes within 0.5 m (session 10).
  static TrackLink Default() { return {{1.0, 1.0, 0.6}, 0.5, {0.0, 0.0, 0.5}}; }
  bool operator==(const TrackLink&) const = default;
};

// "paper", or '+'-joined keys: "same=R" (every class), "closed=R", "open=R", "corridor=R"
// (one class), "cross=R" (different classes, 0: never), and "class" (= cross=0); keys not
// named keep the paper's 1 m, except that an unnamed cross link is at most the shortest
// same-class one. Mode split radii: "closed-modes=R", "open-modes=R", "corridor-modes=R"
// (R > 0; unnamed: off). Throws Error naming what was expected.
TrackLink ParseTrackLink(const std::string& text);
// The canonical text: "paper", "cross=0", "same=1+cross=0.5", "closed=1+open=1+corridor=0.6+
// cross=0" (the class lengths listed one by one only when they differ).
std::string TrackLinkName(const TrackLink& link);
// The commands' help text for link lengths.
inline constexpr char kTrackLinkHelp[] =
    "which detections the tracker links into one feature (infer/tracker.h): paper (any two "
    "within 1 m), or '+'-joined same=R (two of the same class within R m), closed=R, "
    "open=R, corridor=R (that class only), cross=R (two of different classes; 0 or class: "
    "never); unnamed lengths stay 1 m (an unnamed cross link at most the shortest other); "
    "closed-modes=R, open-modes=R, corridor-modes=R split that class's clusters at their "
    "density modes (mean shift, radius R), e.g. class+corridor=0.6+corridor-modes=0.4";

struct TrackerOptions {
  TrackLink link = TrackLink::Default();  // single-linkage link lengths
  double lifetime_s = 30.0;               // a point's life after its detection
  TrackSupport support;                   // when a track is reported
  FieldOfView view;
};

struct TrackedFeature {
  int id = 0;
  FeatureClass cls = FeatureClass::kClosedRoom;
  std::array<double, 3> class_probability{};  // mean P(class) over the cluster's points
  Eigen::Vector2d position_m{0, 0};           // global frame
  int num_points = 0;
  int num_frames = 0;          // distinct updates that contributed a live point
  double first_seen_s = 0.0;   // when the id was created
  double last_seen_s = 0.0;    // the latest detection in the cluster
  double class_since_s = 0.0;  // since when `cls` has been the cluster's class
  double support = 0.0;        // sum of the live points' P(own class)
  bool confirmed = false;      // TrackSupport met (now or earlier); features() holds only these
  bool in_view = true;
  bool final = false;  // out of view; the values are those of the moment it left
};

class Tracker {
 public:
  explicit Tracker(const TrackerOptions& options = {});

  // One frame: `detections` (robot frame, dataset::DecodeTargets) seen at `time_s` by a
  // robot at `robot` (global frame). time_s must not decrease. Returns features().
  const std::vector<TrackedFeature>& Update(double time_s, const Pose2& robot,
                                            const std::vector<dataset::Detection>& detections);

  // The live confirmed features of the last update, by id.
  const std::vector<TrackedFeature>& features() const { return features_; }
  // The live tracks of the last update not (yet) confirmed, by id.
  const std::vector<TrackedFeature>& tentative() const { return tentative_; }
  // Every confirmed feature known: the live ones and the archived final ones, by id.
  std::vector<TrackedFeature> Map() const;

  // A correction of the global frame (SLAM loop closure): every stored point and feature p
  // becomes new_from_old.Apply(p). Takes effect in the clustering of the next update.
  void ApplyCorrection(const Pose2& new_from_old);

  const TrackerOptions& options() const { return options_; }
  size_t num_points() const { return points_.size(); }

 private:
  struct Point {
    Eigen::Vector2d position_m;
    std::array<float, 3> probability;
    FeatureClass cls;
    double time_s;
    int64_t frame;
    int64_t seq;  // arrival order, for deterministic tie-breaks
    int id;       // the feature the point belonged to at the last update, 0 if none
  };
  struct State {
    double created_s = 0.0;
    FeatureClass cls = FeatureClass::kClosedRoom;
    double class_since_s = 0.0;
    bool final = false;
    bool confirmed = false;
    TrackedFeature frozen;  // valid while final
  };

  // Connected components of the link graph (TrackLink); each cluster lists point indices,
  // clusters in the order of their earliest point.
  std::vector<std::vector<int>> Cluster() const;
  // Cluster() with every cluster of a class with a mode radius split at its modes; clusters
  // in the order of their earliest point.
  std::vector<std::vector<int>> SplitAtModes(std::vector<std::vector<int>> clusters) const;
  std::vector<int> AssignIds(const std::vector<std::vector<int>>& clusters, double time_s);
  TrackedFeature Summarise(const std::vector<int>& cluster) const;
  static double PointWeight(const Point& p);  // P(own class), at least 1e-6

  TrackerOptions options_;
  std::vector<Point> points_;
  std::map<int, State> states_;            // live ids
  std::map<int, TrackedFeature> archive_;  // final features without live points
  std::vector<TrackedFeature> features_;
  std::vector<TrackedFeature> tentative_;
  int next_id_ = 1;
  int64_t frame_ = 0;
  int64_t next_seq_ = 0;
  double last_time_s_ = -INFINITY;
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_TRACKER_H_
