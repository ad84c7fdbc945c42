#include "dataset/frame.h"

#include <cmath>

namespace navfeat::dataset {

std::optional<Split> FrameSplit(const common::map::MapLabels& labels,
                                const Eigen::Vector3d& true_pose) {
  return labels.SplitAt(true_pose.head<2>());
}

Eigen::Vector2d WorldToRobot(const Eigen::Vector3d& pose, const Eigen::Vector2d& p_world_m) {
  const Eigen::Vector2d d = p_world_m - pose.head<2>();
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

std::vector<FrameFeature> FeaturesAround(const common::map::MapLabels& labels,
                                         const Eigen::Vector3d& pose, double extent_m,
                                         const std::vector<float>& panel_angle_deg) {
  std::vector<FrameFeature> out;
  const double half = extent_m / 2.0;
  for (size_t i = 0; i < labels.features.size(); ++i) {
    const common::map::Feature& f = labels.features[i];
    const Eigen::Vector2d p = WorldToRobot(pose, f.position_m);
    // Half-open like the image's pixels (which hold their top and left edges: x = +half
    // and y = +half are inside, -half outside), so a feature has exactly one pixel.
    if (p.x() <= -half || p.x() > half || p.y() <= -half || p.y() > half) continue;
    FrameFeature ff;
    ff.cls = f.cls;
    ff.position_m = p;
    ff.label_index = static_cast<int32_t>(i);
    if (f.door) {
      FrameDoor d;
      d.jamb_a_m = WorldToRobot(pose, f.door->jamb_a_m);
      d.jamb_b_m = WorldToRobot(pose, f.door->jamb_b_m);
      d.panel_angle_deg = i < panel_angle_deg.size() ? panel_angle_deg[i] : 0.0f;
      ff.door = d;
    }
    out.push_back(ff);
  }
  return out;
}

}  // namespace navfeat::dataset
