#include "infer/describe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace navfeat::infer {

double BearingDeg(const Pose2& robot, const Eigen::Vector2d& p_m) {
  const Eigen::Vector2d r = robot.Inverse().Apply(p_m);
  return std::atan2(r.y(), r.x()) * 180.0 / M_PI;
}

std::optional<Direction> DirectionOf(double q_deg, const DescribeOptions& o) {
  if (std::abs(q_deg) < o.front_max_deg) return Direction::kFront;
  if (q_deg > o.side_min_deg && q_deg < o.side_max_deg) return Direction::kLeft;
  if (q_deg < -o.side_min_deg && q_deg > -o.side_max_deg) return Direction::kRight;
  return std::nullopt;
}

const char* SpokenName(FeatureClass cls) {
  switch (cls) {
    case FeatureClass::kClosedRoom:
      return "closed-room";
    case FeatureClass::kOpenRoom:
      return "open-room";
    case FeatureClass::kCorridor:
      return "corridor";
  }
  return "feature";
}

std::string Phrase(FeatureClass cls, int count, const std::vector<Direction>& directions) {
  std::vector<Direction> d = directions;
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  std::string text = SpokenName(cls);
  if (count > 1) text += "s";
  if (d.empty()) return text;
  auto where = [](Direction x) {
    return x == Direction::kFront  ? "in front"
           : x == Direction::kLeft ? "on the left"
                                   : "on the right";
  };
  // Sweep order left, front, right; "on the left and right" shares its "on the".
  if (d == std::vector<Direction>{Direction::kLeft, Direction::kRight}) {
    return text + " on the left and right";
  }
  for (size_t i = 0; i < d.size(); ++i) {
    text += i == 0 ? " " : i + 1 == d.size() ? " and " : ", ";
    text += where(d[i]);
  }
  return text;
}

std::string FormatSentence(const Sentence& s, double origin_s) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "[%.2f s] ", s.time_s - origin_s);
  return stamp + s.text;
}

Describer::Describer(const DescribeOptions& options) : options_(options) {
  const DescribeOptions& o = options_;
  if (!(o.range_m > 0.0) || !(o.front_max_deg > 0.0) || !(o.side_min_deg >= o.front_max_deg) ||
      !(o.side_max_deg > o.side_min_deg) || !(o.side_max_deg <= 180.0) || o.min_frames < 1 ||
      !(o.min_class_age_s >= 0.0)) {
    throw common::Error(
        "describe: options need range_m > 0, 0 < front_max_deg <= side_min_deg < side_max_deg "
        "<= 180, min_frames >= 1 and min_class_age_s >= 0");
  }
}

bool Describer::IsStable(const TrackedFeature& f, double time_s) const {
  return f.num_frames >= options_.min_frames &&
         time_s - f.class_since_s >= options_.min_class_age_s;
}

std::vector<Sentence> Describer::Update(double time_s, const Pose2& robot,
                                        const std::vector<TrackedFeature>& features) {
  struct Group {
    std::vector<int> ids;
    std::vector<Direction> directions;
  };
  std::map<FeatureClass, Group> groups;
  for (const TrackedFeature& f : features) {
    if (!IsStable(f, time_s)) continue;
    const auto it = announced_.find(f.id);
    if (it != announced_.end() && it->second == f.cls) continue;
    if ((f.position_m - robot.translation()).norm() > options_.range_m) continue;
    const std::optional<Direction> dir = DirectionOf(BearingDeg(robot, f.position_m), options_);
    if (!dir) continue;
    announced_[f.id] = f.cls;
    Group& g = groups[f.cls];
    g.ids.push_back(f.id);
    g.directions.push_back(*dir);
  }
  std::vector<Sentence> out;
  for (auto& [cls, g] : groups) {
    Sentence s;
    s.time_s = time_s;
    s.cls = cls;
    std::sort(g.ids.begin(), g.ids.end());
    s.text = Phrase(cls, static_cast<int>(g.ids.size()), g.directions);
    s.feature_ids = g.ids;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace navfeat::infer
