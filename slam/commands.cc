#include "slam/commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/map_io.h"
#include "slam/local_map.h"
#include "slam/log/carmen.h"
#include "slam/log_input.h"
#include "slam/sim_truth.h"
#include "slam/slam.h"
#include "slam/trajectory_io.h"
#include "slam/tuning.h"

namespace navfeat::slam {

namespace {

struct SlamArgs {
  std::string log_path;
  std::string out_dir;
  std::string relations_path;
  std::string truth_path;
  double update_distance_m = Options().update_distance_m;
  double update_angle_rad = Options().update_angle_rad;
  double resolution_m = Options().resolution_m;
  bool every_scan = false;
  bool no_loop_closure = false;
  bool odometry_only = false;
  std::vector<std::string> sets;
  bool quiet = false;
};

// The map with the trajectory (blue) and keyframes (red) drawn on it.
cv::Mat Picture(const common::map::OccupancyGrid& grid, const std::vector<TrajectoryPoint>& traj) {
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
  std::string cut_warning;
  const log::CarmenLog carmen = ReadLogTolerant(a.log_path, &cut_warning);
  if (!cut_warning.empty() && !a.quiet)
    std::cerr << "navfeat slam: warning: " << cut_warning << "\n";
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
  const common::map::OccupancyGrid& grid = slam.Map();
  const auto t2 = std::chrono::steady_clock::now();
  const std::vector<TrajectoryPoint> traj = slam.Trajectory();

  common::map::SaveMap(grid, a.out_dir + "/map.yaml");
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
      << "log_ends_mid_line: " << (cut_warning.empty() ? 0 : 1) << "\n"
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
        << "\n"
        << "trans_median_p90_max_m: " << r.trans_median_m << " " << r.trans_p90_m << " "
        << r.trans_max_m << "\n"
        << "rot_median_p90_max_deg: " << r.rot_median_rad * 180 / M_PI << " "
        << r.rot_p90_rad * 180 / M_PI << " " << r.rot_max_rad * 180 / M_PI << "\n"
        << "short_relations: " << r.short_used << " (< 1 s) " << r.short_trans_mean_m << " m "
        << r.short_rot_mean_rad * 180 / M_PI << " deg\n"
        << "long_relations: " << r.used - r.short_used << " " << r.long_trans_mean_m << " m "
        << r.long_rot_mean_rad * 180 / M_PI << " deg\n";
  }
  if (!a.truth_path.empty()) {
    // Simulated run: ATE in the world frame (the known start maps the SLAM frame into it)
    // and relations made from the true poses (sim_truth.h).
    const std::vector<TrajectoryPoint> truth = ReadRunTruth(a.truth_path);
    const AteStats ate = ComputeAte(traj, truth, slam.WorldFromMap(truth.front().pose));
    const std::vector<Relation> rel = MakeTruthRelations(truth);
    const RelationStats r = EvaluateRelations(traj, rel);
    sum << "ate_matched: " << ate.matched << "\n"
        << "ate_rms_m: " << ate.rms_m << "\n"
        << "ate_mean_median_max_m: " << ate.mean_m << " " << ate.median_m << " " << ate.max_m
        << "\n"
        << "ate_final_m: " << ate.final_m << "\n"
        << "sim_relations: " << r.used << " (" << r.short_used << " short, "
        << r.used - r.short_used << " revisits)\n"
        << "sim_trans_error_m: " << r.trans_mean_m << " +- " << r.trans_std_m << "\n"
        << "sim_rot_error_deg: " << r.rot_mean_rad * 180 / M_PI << " +- "
        << r.rot_std_rad * 180 / M_PI << "\n"
        << "sim_trans_median_p90_max_m: " << r.trans_median_m << " " << r.trans_p90_m << " "
        << r.trans_max_m << "\n"
        << "sim_short_long_trans_m: " << r.short_trans_mean_m << " " << r.long_trans_mean_m << "\n";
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
  cmd->add_option("--truth", args->truth_path,
                  "run.json of a simulated run (navfeat sim run): adds the absolute trajectory "
                  "error and relations made from the true poses to the summary")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", args->sets,
                  "NAME=VALUE tuning of the SLAM options (repeatable; slam/slam.h "
                  "documents them; an unknown NAME lists the names)");
  cmd->add_flag("--quiet", args->quiet, "print nothing on success");
  cmd->callback([args]() { Run(*args); });
}

}  // namespace navfeat::slam
