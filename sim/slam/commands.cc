#include "sim/slam/commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "sim/common/atomic_file.h"
#include "sim/common/error.h"
#include "sim/log/carmen.h"
#include "sim/map/map_io.h"
#include "sim/slam/local_map.h"
#include "sim/slam/log_input.h"
#include "sim/slam/slam.h"
#include "sim/slam/trajectory_io.h"

namespace navfeat::sim::slam {

namespace {

struct SlamArgs {
  std::string log_path;
  std::string out_dir;
  std::string relations_path;
  double update_distance_m = Options().update_distance_m;
  double update_angle_rad = Options().update_angle_rad;
  double resolution_m = Options().resolution_m;
  bool every_scan = false;
  bool no_loop_closure = false;
  bool odometry_only = false;
  std::vector<std::string> sets;
  bool quiet = false;
};

// --set NAME=VALUE: the tuning knobs of Options (see slam.h for their meaning).
void ApplySets(const std::vector<std::string>& sets, Options* o) {
  const std::vector<std::pair<std::string, double*>> knobs = {
      {"field_sigma_cells", &o->log_odds.field_sigma_cells},
      {"front_window_xy_m", &o->front_end.window_xy_m},
      {"front_window_yaw_rad", &o->front_end.window_yaw_rad},
      {"front_prior_weight", &o->front_end.prior_weight},
      {"front_min_score", &o->front_end.min_score},
      {"degenerate_ratio", &o->front_end.degenerate_ratio},
      {"loop_min_score", &o->loop_match.min_score},
      {"loop_window_xy_m", &o->loop_match.window_xy_m},
      {"loop_search_radius_m", &o->loop_search_radius_m},
      {"match_sigma_xy_m", &o->match_sigma_xy_m},
      {"match_sigma_yaw_rad", &o->match_sigma_yaw_rad},
      {"loop_sigma_xy_m", &o->loop_sigma_xy_m},
      {"loop_sigma_yaw_rad", &o->loop_sigma_yaw_rad},
      {"kernel_width", &o->optimizer.kernel_width},
      {"insert_range_m", &o->insert_range_m},
      {"match_range_m", &o->match_range_m},
      {"jump_distance_m", &o->jump_distance_m},
      {"jump_angle_rad", &o->jump_angle_rad},
  };
  const std::vector<std::pair<std::string, int*>> int_knobs = {
      {"submap_keyframes", &o->submap_keyframes},
      {"optimize_interval_keyframes", &o->optimize_interval_keyframes},
      {"loop_max_candidates", &o->loop_max_candidates},
      {"front_candidates", &o->front_end.candidates},
      {"front_search_stride", &o->front_end.search_stride},
      {"loop_search_stride", &o->loop_match.search_stride},
  };
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    const std::string name = s.substr(0, eq);
    bool found = false;
    try {
      for (const auto& [n, p] : knobs) {
        if (n == name && eq != std::string::npos) *p = std::stod(s.substr(eq + 1)), found = true;
      }
      for (const auto& [n, p] : int_knobs) {
        if (n == name && eq != std::string::npos) *p = std::stoi(s.substr(eq + 1)), found = true;
      }
    } catch (const std::exception&) {
      found = false;
    }
    if (!found) {
      std::string all;
      for (const auto& k : knobs) all += " " + k.first;
      for (const auto& k : int_knobs) all += " " + k.first;
      throw common::Error("--set " + s + ": expected NAME=NUMBER with NAME one of" + all);
    }
  }
}

// The map with the trajectory (blue) and keyframes (red) drawn on it.
cv::Mat Picture(const map::OccupancyGrid& grid, const std::vector<TrajectoryPoint>& traj) {
  cv::Mat grey = RenderMap(grid), colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  auto px = [&](const Pose2& p) {
    const Eigen::Vector2d g = grid.WorldToGrid(p.translation());
    return cv::Point(static_cast<int>(g.x()), grid.height() - 1 - static_cast<int>(g.y()));
  };
  for (size_t i = 1; i < traj.size(); ++i) {
    cv::line(colour, px(traj[i - 1].pose), px(traj[i].pose), cv::Scalar(255, 120, 0), 1,
             cv::LINE_AA);
  }
  for (const TrajectoryPoint& t : traj) {
    if (t.keyframe) cv::circle(colour, px(t.pose), 1, cv::Scalar(0, 0, 255), -1);
  }
  return colour;
}

void Run(const SlamArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const log::CarmenLog carmen = log::ReadCarmenLog(a.log_path);
  const LogScans input = ScansFromLog(carmen);
  if (input.scans.empty()) {
    throw common::FileError(a.log_path, "", "no FLASER or ROBOTLASER1 scan in the log");
  }
  Options options;
  options.resolution_m = a.resolution_m;
  options.update_distance_m = a.every_scan ? 0.0 : a.update_distance_m;
  options.update_angle_rad = a.every_scan ? 0.0 : a.update_angle_rad;
  options.loop_closure = !a.no_loop_closure;
  options.scan_matching = !a.odometry_only;
  ApplySets(a.sets, &options);
  Slam slam(options);
  const auto t1 = std::chrono::steady_clock::now();
  for (const Scan& s : input.scans) slam.AddScan(s);
  slam.Flush();
  const map::OccupancyGrid& grid = slam.Map();
  const auto t2 = std::chrono::steady_clock::now();
  const std::vector<TrajectoryPoint> traj = slam.Trajectory();

  map::SaveMap(grid, a.out_dir + "/map.yaml");
  WriteTrajectory(a.out_dir + "/trajectory.txt", traj);
  std::vector<uchar> png;
  cv::imencode(".png", Picture(grid, traj), png);
  common::WriteFileAtomically(
      a.out_dir + "/map.png",
      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));

  const SlamStats& st = slam.stats();
  std::ostringstream sum;
  sum.precision(6);
  sum << "log: " << a.log_path << "\n"
      << "laser_type: " << input.laser_type << "\n"
      << "scans: " << st.scans << "\n"
      << "keyframes: " << st.keyframes << "\n"
      << "submaps: " << st.submaps << "\n"
      << "failed_matches: " << st.failed_matches << "\n"
      << "degenerate_matches: " << st.degenerate_matches << "\n"
      << "odometry_jumps: " << st.odometry_jumps << "\n"
      << "retried_matches: " << st.retried_matches << "\n"
      << "empty_scans: " << st.empty_scans << "\n"
      << "dropped_readings: " << st.dropped_readings << "\n"
      << "loop_attempts: " << st.loop_attempts << "\n"
      << "loop_closures: " << st.loop_closures << "\n"
      << "closures_downweighted: " << st.closures_downweighted << "\n"
      << "optimizations: " << st.optimizations << "\n"
      << "map_cells: " << grid.width() << " x " << grid.height() << "\n"
      << "read_s: " << std::chrono::duration<double>(t1 - t0).count() << "\n"
      << "slam_s: " << std::chrono::duration<double>(t2 - t1).count() << "\n"
      << "slam_memory_mib: " << slam.MemoryBytes() / 1048576.0 << "\n";
  if (!a.relations_path.empty()) {
    const RelationStats r = EvaluateRelations(traj, ReadRelations(a.relations_path));
    sum << "relations: " << r.relations << "\n"
        << "relations_used: " << r.used << "\n"
        << "trans_error_m: " << r.trans_mean_m << " +- " << r.trans_std_m << "\n"
        << "rot_error_deg: " << r.rot_mean_rad * 180 / M_PI << " +- " << r.rot_std_rad * 180 / M_PI
        << "\n";
  }
  common::WriteFileAtomically(a.out_dir + "/summary.txt", sum.str());
  if (!a.quiet) {
    for (const std::string& w : slam.warnings())
      std::cerr << "navfeat slam: warning: " << w << "\n";
    if (st.failed_matches > 50) {
      std::cerr << "navfeat slam: warning: " << st.failed_matches
                << " failed matches in all (first 50 warnings shown)\n";
    }
    std::cout << sum.str();
  }
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  auto args = std::make_shared<SlamArgs>();
  CLI::App* cmd = app.add_subcommand(
      "slam", "Run our graph SLAM (the 'GMap') on a CARMEN log: ROS map, trajectory, PNG");
  cmd->footer(
      "Writes DIR/map.yaml + map.pgm (ROS map_server), DIR/trajectory.txt (time_s x_m y_m\n"
      "yaw_rad keyframe per scan; SLAM map frame = the log's odometry frame at the first scan),\n"
      "DIR/map.png (map, trajectory in blue, keyframes in red) and DIR/summary.txt (counters,\n"
      "timings, relation errors). Formats and figures: docs/slam.md.");
  cmd->add_option("log", args->log_path, "CARMEN log (FLASER or ROBOTLASER1 lines)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out_dir, "output folder (created if missing)")->required();
  cmd->add_option("--update-distance", args->update_distance_m,
                  "map update (keyframe) every this many metres (GMapping linearUpdate)")
      ->capture_default_str();
  cmd->add_option("--update-angle", args->update_angle_rad,
                  "map update (keyframe) every this many radians (GMapping angularUpdate)")
      ->capture_default_str();
  cmd->add_flag("--every-scan", args->every_scan, "every scan is a keyframe (thresholds 0)");
  cmd->add_option("--resolution", args->resolution_m, "map cell size in metres")
      ->capture_default_str();
  cmd->add_flag("--no-loop-closure", args->no_loop_closure, "front end and odometry only");
  cmd->add_flag("--odometry-only", args->odometry_only,
                "no scan matching, no loop closure: the map and trajectory of raw odometry");
  cmd->add_option("--relations", args->relations_path,
                  "Freiburg relations file (t1 t2 dx dy dz droll dpitch dyaw): adds the "
                  "Kuemmerle et al. 2009 errors to the summary")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", args->sets,
                  "NAME=VALUE tuning of the SLAM options (repeatable; sim/slam/slam.h "
                  "documents them; an unknown NAME lists the names)");
  cmd->add_flag("--quiet", args->quiet, "print nothing on success");
  cmd->callback([args]() { Run(*args); });
}

}  // namespace navfeat::sim::slam
