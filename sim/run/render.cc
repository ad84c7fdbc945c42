#include "sim/run/render.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "common/map/render.h"
#include "sim/plan/waypoints.h"
#include "sim/run/recorder.h"
#include "sim/world/lidar.h"
#include "slam/log/carmen.h"

namespace navfeat::sim::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Eigen::Vector3d PoseOf(const json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

}  // namespace

cv::Mat RenderRun(const std::string& run_dir, const RenderRunOptions& opt) {
  const fs::path dir(run_dir);
  const std::string sidecar_path = (dir / kSidecarFile).string();
  json j;
  try {
    j = json::parse(common::ReadFile(sidecar_path));
  } catch (const json::exception& e) {
    throw common::FileError(sidecar_path, "", std::string("not valid JSON: ") + e.what());
  }
  std::vector<Eigen::Vector3d> truth, odom;
  std::optional<common::map::MapLabels> labels;
  common::map::OccupancyGrid grid;
  try {
    if (j.at("format") != "navfeat-run")
      throw common::FileError(sidecar_path, "key 'format'", "expected navfeat-run");
    grid = common::map::LoadMap((dir / j.at("map").get<std::string>()).string());
    for (const json& f : j.at("frames")) {
      truth.push_back(PoseOf(f.at("true")));
      odom.push_back(PoseOf(f.at("odom")));
    }
  } catch (const json::exception& e) {
    throw common::FileError(sidecar_path, "", std::string("unexpected content: ") + e.what());
  }
  if (truth.empty())
    throw common::FileError(sidecar_path, "key 'frames'", "expected at least one frame");
  const fs::path labels_path = dir / kRunLabelsFile;
  if (fs::exists(labels_path)) labels = common::map::LoadLabels(labels_path.string());
  // The planned path, when the run folder has it: what the robot was asked to drive.
  std::vector<Eigen::Vector3d> planned;
  const fs::path plan_path = dir / kTrajectoryFile;
  if (fs::exists(plan_path)) {
    for (const Eigen::Vector2d& p : plan::LoadWaypoints(plan_path.string()).points_m) {
      planned.emplace_back(p.x(), p.y(), 0.0);
    }
  }
  const slam::log::CarmenLog carmen = slam::log::ReadCarmenLog((dir / kLogFile).string());
  const std::vector<const slam::log::LaserRecord*> lasers = carmen.Lasers("FLASER");

  // View: the trajectories' box plus margin, in grid units, clipped to the map.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto* poses : {&truth, &odom, &planned}) {
    for (const Eigen::Vector3d& p : *poses) {
      const Eigen::Vector2d g = grid.WorldToGrid(p.head<2>());
      x0 = std::min(x0, g.x()), y0 = std::min(y0, g.y());
      x1 = std::max(x1, g.x()), y1 = std::max(y1, g.y());
    }
  }
  const double margin = opt.margin_m / grid.resolution_m();
  x0 = std::max(0.0, std::floor(x0 - margin)), y0 = std::max(0.0, std::floor(y0 - margin));
  x1 = std::min<double>(grid.width(), std::ceil(x1 + margin));
  y1 = std::min<double>(grid.height(), std::ceil(y1 + margin));
  x1 = std::max(x1, x0 + 1), y1 = std::max(y1, y0 + 1);
  const double ppm = opt.pixels_per_m > 0
                         ? opt.pixels_per_m
                         : opt.max_side_px / (std::max(x1 - x0, y1 - y0) * grid.resolution_m());
  const double s = ppm * grid.resolution_m();  // pixels per cell
  const int w = std::max(1, static_cast<int>(std::lround((x1 - x0) * s)));
  const int h = std::max(1, static_cast<int>(std::lround((y1 - y0) * s)));
  if (static_cast<double>(w) * h > 1e8)
    throw common::Error("sim render: image too large; lower --pixels-per-m");
  const auto px = [&](const Eigen::Vector2d& world_m) {
    const Eigen::Vector2d g = grid.WorldToGrid(world_m);
    return cv::Point2d((g.x() - x0) * s, (y1 - g.y()) * s);
  };
  // Map: sample the cell under each pixel (nearest), so any scale works.
  cv::Mat img(h, w, CV_8UC3);
  for (int r = 0; r < h; ++r) {
    const int iy = std::min(grid.height() - 1, static_cast<int>(y1 - (r + 0.5) / s));
    for (int c = 0; c < w; ++c) {
      const int ix = std::min(grid.width() - 1, static_cast<int>(x0 + (c + 0.5) / s));
      const uint8_t v = grid.IsOccupied(ix, iy) ? 0 : grid.IsFree(ix, iy) ? 255 : 190;
      img.at<cv::Vec3b>(r, c) = cv::Vec3b(v, v, v);
    }
  }
  const int thick = std::max(2, static_cast<int>(std::lround(ppm * 0.06)));
  const int shift = 4;  // sub-pixel drawing
  const auto fix = [&](const cv::Point2d& p) {
    return cv::Point(std::lround(p.x * 16), std::lround(p.y * 16));
  };
  for (const json& d : j.value("doors", json::array())) {
    const json& p = d.at("panel");
    const Eigen::Vector2d hinge(p.at("hinge_m")[0].get<double>(), p.at("hinge_m")[1].get<double>());
    const double yaw = p.at("yaw_rad").get<double>(), len = p.at("length_m").get<double>();
    const Eigen::Vector2d tip = hinge + len * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    const cv::Scalar color =
        d.at("open").get<bool>() ? cv::Scalar(0, 140, 255) : cv::Scalar(0, 0, 220);
    cv::line(img, fix(px(hinge)), fix(px(tip)), color, std::max(2, thick), cv::LINE_AA, shift);
  }
  if (labels) {
    const int r = std::max(3, static_cast<int>(std::lround(ppm * 0.25)));
    for (const common::map::Feature& f : labels->features) {
      const cv::Point c = fix(px(f.position_m));
      if (f.cls == common::map::FeatureClass::kClosedRoom) {
        cv::circle(img, c, r * 16, common::map::kClosedRoomColor, cv::FILLED, cv::LINE_AA, shift);
      } else if (f.cls == common::map::FeatureClass::kOpenRoom) {
        cv::circle(img, c, r * 16, common::map::kOpenRoomColor, cv::FILLED, cv::LINE_AA, shift);
      } else {
        cv::rectangle(img, c - cv::Point(r * 16, r * 16), c + cv::Point(r * 16, r * 16),
                      common::map::kCorridorColor, cv::FILLED, cv::LINE_AA, shift);
      }
    }
  }
  // Scans from the true pose, evenly spread.
  const int n_scans =
      std::min<int>(opt.num_scans, static_cast<int>(std::min(lasers.size(), truth.size())));
  const double length_m = j.at("config").at("robot").at("length_m").get<double>();
  const double width_m = j.at("config").at("robot").at("width_m").get<double>();
  const json& lidar = j.at("config").at("lidar");
  const Eigen::Vector3d mount = PoseOf(lidar.at("mount_offset"));
  const double max_range = lidar.at("max_range_m").get<double>();
  for (int k = 0; k < n_scans; ++k) {
    const size_t i =
        n_scans == 1 ? 0 : static_cast<size_t>(k) * (lasers.size() - 1) / (n_scans - 1);
    const Eigen::Vector3d sensor = world::ComposePose(truth[i], mount);
    const slam::log::LaserRecord& l = *lasers[i];
    for (size_t b = 0; b < l.ranges_m.size(); ++b) {
      if (l.ranges_m[b] >= max_range - 1e-6) continue;
      const double a = sensor.z() + l.angle_min_rad + b * l.angle_increment_rad;
      const Eigen::Vector2d e =
          sensor.head<2>() + l.ranges_m[b] * Eigen::Vector2d(std::cos(a), std::sin(a));
      cv::circle(img, fix(px(e)), std::max(1, thick / 2) * 16, cv::Scalar(40, 40, 230), cv::FILLED,
                 cv::LINE_AA, shift);
    }
    const double c = std::cos(truth[i].z()), sn = std::sin(truth[i].z());
    std::vector<cv::Point> box;
    for (const auto& [u, v] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const Eigen::Vector2d q =
          truth[i].head<2>() + Eigen::Vector2d(c * u * length_m / 2 - sn * v * width_m / 2,
                                               sn * u * length_m / 2 + c * v * width_m / 2);
      box.push_back(fix(px(q)));
    }
    cv::polylines(img, box, true, cv::Scalar(40, 40, 230), std::max(1, thick / 2), cv::LINE_AA,
                  shift);
  }
  const auto draw_path = [&](const std::vector<Eigen::Vector3d>& poses, const cv::Scalar& color) {
    std::vector<cv::Point> pts;
    for (const auto& p : poses) pts.push_back(fix(px(p.head<2>())));
    cv::polylines(img, pts, false, color, thick, cv::LINE_AA, shift);
  };
  if (!planned.empty()) {  // thin, under the trajectories: uncovered parts stand out
    std::vector<cv::Point> pts;
    for (const auto& p : planned) pts.push_back(fix(px(p.head<2>())));
    cv::polylines(img, pts, false, cv::Scalar(0, 200, 240), std::max(1, thick / 2), cv::LINE_AA,
                  shift);
  }
  draw_path(odom, cv::Scalar(200, 80, 0));
  draw_path(truth, cv::Scalar(0, 170, 0));
  for (const json& c : j.value("collisions", json::array())) {
    const cv::Point p = fix(px(PoseOf(c.at("pose")).head<2>()));
    const int r = std::max(4, static_cast<int>(ppm * 0.3)) * 16;
    cv::line(img, p - cv::Point(r, r), p + cv::Point(r, r), cv::Scalar(200, 0, 200), 2, cv::LINE_AA,
             shift);
    cv::line(img, p - cv::Point(r, -r), p + cv::Point(r, -r), cv::Scalar(200, 0, 200), 2,
             cv::LINE_AA, shift);
  }
  cv::circle(img, fix(px(truth.front().head<2>())), std::max(4, thick * 2) * 16,
             cv::Scalar(0, 120, 0), 2, cv::LINE_AA, shift);
  // Legend strip on top.
  cv::Mat canvas(h + 28, std::max(w, 640), CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(canvas(cv::Rect(0, 28, w, h)));
  const json& sum = j.at("summary");
  char text[256];
  std::snprintf(text, sizeof text,
                "planned (yellow)  true (green)  odometry (blue)  scans (red)   %d frames, %.0f s, "
                "%.0f m, %d collisions",
                sum.value("frames", 0), sum.value("duration_s", 0.0), sum.value("distance_m", 0.0),
                sum.value("collisions", 0));
  cv::putText(canvas, text, cv::Point(6, 19), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  return canvas;
}

}  // namespace navfeat::sim::run
