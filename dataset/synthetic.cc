#include "dataset/synthetic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/map/grid.h"

namespace navfeat::dataset {
namespace {

using common::map::Feature;

void AddWall(SyntheticWorld& w, double x0, double y0, double x1, double y1) {
  w.walls.push_back({{x0, y0}, {x1, y1}});
}

// A horizontal wall at height y from x0 to x1 with the gaps [g0, g1) left open.
void AddWallWithGaps(SyntheticWorld& w, double y, double x0, double x1,
                     std::vector<std::pair<double, double>> gaps) {
  std::sort(gaps.begin(), gaps.end());
  double x = x0;
  for (const auto& [g0, g1] : gaps) {
    if (g0 > x) AddWall(w, x, y, g0, y);
    x = std::max(x, g1);
  }
  if (x < x1) AddWall(w, x, y, x1, y);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d d = s.b_m - s.a_m;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a_m).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (s.a_m + t * d)).norm();
}

}  // namespace

SyntheticWorld MakeCorridorWorld(common::Rng& rng, double length_m, double step_m) {
  SyntheticWorld w;
  const double xc = std::round(length_m / 2.0);  // crossing corridor x in [xc-1, xc+1]
  std::vector<std::pair<double, double>> gaps_top{{xc - 1, xc + 1}}, gaps_bottom{{xc - 1, xc + 1}};
  w.free.push_back({{0, -1}, {length_m, 1}});
  w.free.push_back({{xc - 1, -8}, {xc + 1, 8}});
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    for (double a = 0; a + 4 <= length_m; a += 4) {
      if (a < xc + 1 && a + 4 > xc - 1) continue;  // the crossing corridor is there
      const double door0 = a + 0.6 + 2.4 * rng.Uniform();
      const double door1 = door0 + 0.9;
      const bool open = rng.Bernoulli(0.5);
      (side == 0 ? gaps_top : gaps_bottom).push_back({door0, door1});
      const double y_far = sign * 5.0;
      AddWall(w, a, sign * 1.0, a, y_far);
      AddWall(w, a + 4, sign * 1.0, a + 4, y_far);
      AddWall(w, a, y_far, a + 4, y_far);
      Feature f;
      f.id = (open ? "open_" : "closed_") + std::to_string(w.labels.features.size());
      f.cls = open ? FeatureClass::kOpenRoom : FeatureClass::kClosedRoom;
      f.position_m = {(door0 + door1) / 2.0, sign * 1.0};
      common::map::Doorway d;
      d.jamb_a_m = {door0, sign * 1.0};
      d.jamb_b_m = {door1, sign * 1.0};
      f.door = d;
      w.labels.features.push_back(f);
      if (open) {
        w.free.push_back({{a, std::min(sign, y_far)}, {a + 4, std::max(sign, y_far)}});
      } else {
        AddWall(w, door0, sign * 1.0, door1, sign * 1.0);  // the closed panel
      }
    }
  }
  AddWallWithGaps(w, 1.0, 0, length_m, gaps_top);
  AddWallWithGaps(w, -1.0, 0, length_m, gaps_bottom);
  AddWall(w, 0, -1, 0, 1);
  AddWall(w, length_m, -1, length_m, 1);
  for (double sign : {1.0, -1.0}) {
    AddWall(w, xc - 1, sign * 1.0, xc - 1, sign * 8.0);
    AddWall(w, xc + 1, sign * 1.0, xc + 1, sign * 8.0);
    AddWall(w, xc - 1, sign * 8.0, xc + 1, sign * 8.0);
  }
  const Eigen::Vector2d mouths[4] = {{xc - 1, 0}, {xc + 1, 0}, {xc, 1}, {xc, -1}};
  for (const Eigen::Vector2d& m : mouths) {
    Feature f;
    f.id = "corridor_" + std::to_string(w.labels.features.size());
    f.cls = FeatureClass::kCorridor;
    f.position_m = m;
    f.intersection = "x0";
    w.labels.features.push_back(f);
  }
  const double big = 1e3;
  auto region = [&](Split s, double x0, double x1) {
    w.labels.regions.push_back({s, {{x0, -big}, {x1, -big}, {x1, big}, {x0, big}}});
  };
  region(Split::kTrain, -big, 0.6 * length_m);
  region(Split::kVal, 0.6 * length_m, 0.8 * length_m);
  region(Split::kTest, 0.8 * length_m, big);
  for (double x = 1.0; x <= length_m - 1.0; x += step_m) w.trajectory.push_back({x, 0.0, 0.0});
  for (double x = length_m - 1.0; x >= 1.0; x -= step_m) w.trajectory.push_back({x, 0.0, M_PI});
  for (double y = -7.0; y <= 7.0; y += step_m) w.trajectory.push_back({xc, y, M_PI / 2});
  return w;
}

LaserScan CastScan(const std::vector<Segment>& walls, const Eigen::Vector3d& pose,
                   const SyntheticOptions& o) {
  LaserScan scan;
  scan.range_max_m = static_cast<float>(o.range_max_m);
  scan.sensor_pose = o.sensor_pose;
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d origin =
      pose.head<2>() + Eigen::Vector2d(c * o.sensor_pose.x() - s * o.sensor_pose.y(),
                                       s * o.sensor_pose.x() + c * o.sensor_pose.y());
  for (int i = 0; i < o.beams; ++i) {
    const double a = -o.fov_rad / 2 + o.fov_rad * i / std::max(1, o.beams - 1);
    const double th = pose.z() + o.sensor_pose.z() + a;
    const Eigen::Vector2d d(std::cos(th), std::sin(th));
    double best = o.range_max_m;
    for (const Segment& w : walls) {
      // Solve origin + t d = a + u (b - a), t >= 0, u in [0, 1].
      const Eigen::Vector2d e = w.b_m - w.a_m, q = w.a_m - origin;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (q.x() * e.y() - q.y() * e.x()) / den;
      const double u = (q.x() * d.y() - q.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1 && t < best) best = t;
    }
    scan.ranges_m.push_back(static_cast<float>(best));
    scan.angles_rad.push_back(static_cast<float>(a));
  }
  return scan;
}

Frame MakeSyntheticFrame(const SyntheticWorld& world, const Eigen::Vector3d& pose,
                         const SyntheticOptions& o) {
  Frame f;
  f.map = world.name;
  f.true_pose = f.estimated_pose = pose;
  f.split = FrameSplit(world.labels, pose);
  f.scan = CastScan(world.walls, pose, o);
  LocalMap& m = f.gmap;
  m.height_px = m.width_px = o.local_map_px;
  m.resolution_m = o.resolution_m;
  m.cells.assign(static_cast<size_t>(m.height_px) * m.width_px, common::map::kUnknown);
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const double extent_m = o.local_map_px * o.resolution_m;
  // Only walls near the robot matter: cull once per frame.
  std::vector<Segment> near;
  for (const Segment& w : world.walls) {
    if (DistanceToSegment(pose.head<2>(), w) < extent_m) near.push_back(w);
  }
  for (int r = 0; r < m.height_px; ++r) {
    for (int col = 0; col < m.width_px; ++col) {
      const Eigen::Vector2d p_r =
          ImageToRobot({col + 0.5, r + 0.5}, m.height_px, m.width_px, m.resolution_m);
      const Eigen::Vector2d p_w =
          pose.head<2>() + Eigen::Vector2d(c * p_r.x() - s * p_r.y(), s * p_r.x() + c * p_r.y());
      int8_t v = common::map::kUnknown;
      for (const Box& b : world.free) {
        if (b.Contains(p_w)) v = common::map::kFree;
      }
      for (const Segment& w : near) {
        if (DistanceToSegment(p_w, w) <= o.wall_half_thickness_m) v = common::map::kOccupied;
      }
      m.at(r, col) = v;
    }
  }
  f.features = FeaturesAround(world.labels, pose, extent_m);
  return f;
}

}  // namespace navfeat::dataset
