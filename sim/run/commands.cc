// `navfeat sim run` (record a run) and `navfeat sim render` (picture of a run).
#include "sim/run/commands.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "common/cli_util.h"
#include "common/error.h"
#include "common/map/render.h"
#include "sim/run/recorder.h"
#include "sim/run/render.h"

namespace navfeat::sim::run {
namespace {

struct RunArgs {
  RunOptions options;
  std::string out;
  std::vector<double> footprint;
  double fov_deg = 270.0;
  bool no_gyro = false;
  std::string laser_unknown = "hit";
};

void DoRun(RunArgs& a) {
  RunOptions& o = a.options;
  if (!a.footprint.empty()) {
    if (a.footprint.size() != 2)
      throw common::Error("sim run: --footprint expects LENGTH,WIDTH in metres");
    o.sim.robot.length_m = a.footprint[0];
    o.sim.robot.width_m = a.footprint[1];
  }
  o.sim.lidar.fov_rad = a.fov_deg * M_PI / 180.0;
  o.sim.gyro.enabled = !a.no_gyro;
  if (a.laser_unknown != "hit" && a.laser_unknown != "free") {
    throw common::Error("sim run: --laser-unknown expects hit or free");
  }
  o.world.unknown =
      a.laser_unknown == "hit" ? world::UnknownPolicy::kHit : world::UnknownPolicy::kFree;
  const auto start = std::chrono::steady_clock::now();
  const RunSummary s = RecordRun(o, a.out);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %d frames, %.1f s simulated in %.2f s wall (%.0fx real time); path %.1f m, driven "
      "%.1f m, %d collisions, %d doors (%d open); final odometry error %.2f m / %.3f rad\n",
      a.out.c_str(), s.frames, s.duration_s, wall_s, s.duration_s / std::max(wall_s, 1e-9),
      s.path_length_m, s.distance_m, s.collisions, s.doors, s.open_doors, s.final_odom_error_m,
      s.final_odom_yaw_error_rad);
  if (s.labels.labels > 0) {
    const LabelCoverage& c = s.labels;
    std::printf(
        "%s: %d of %d labels within %.0f m of the driven trajectory; train %d/%d, val "
        "%d/%d, test %d/%d\n",
        a.out.c_str(), c.seen, c.labels, c.radius_m, c.split_seen[0], c.split_labels[0],
        c.split_seen[1], c.split_labels[1], c.split_seen[2], c.split_labels[2]);
  }
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  CLI::App* sim =
      common::GetOrAddGroup(app, "sim", "Simulate robot runs: LiDAR, odometry, ground truth");

  auto run_args = std::make_shared<RunArgs>();
  RunOptions& o = run_args->options;
  CLI::App* run = sim->add_subcommand(
      "run",
      "Drive the simulated robot (Box2D Husky, 270-degree LiDAR) along a planned trajectory\n"
      "and record the run: RUN/run.clf (CARMEN, noisy odometry), RUN/run.json (true poses,\n"
      "door states, config), RUN/labels.yaml (this run's labels), RUN/trajectory.yaml.\n"
      "Same options and seed give the same bytes. Formats: docs/sim.md.");
  run->add_option("--map", o.map_path, "Map YAML (map_server format)")->required();
  run->add_option("--labels", o.labels_path, "Labels YAML of the map (doors, features); optional");
  run->add_option("--trajectory", o.trajectory,
                  "auto | every-edge (each corridor twice) | coverage (whole map, few repeats) | "
                  "a waypoint YAML file")
      ->capture_default_str();
  run->add_option("--seed", o.seed, "Seed of doors, odometry, gyro and laser noise")
      ->capture_default_str();
  run->add_option("--out", run_args->out, "Run folder to write")->required();
  run->add_flag("--enter-rooms", o.enter_rooms,
                "Plan through labelled doorways into rooms (default: corridors only)");
  run->add_option("--rate-hz", o.sim.rate_hz, "Frames (scans) per second")->capture_default_str();
  run->add_option("--max-speed", o.sim.controller.max_speed_mps, "Controller top speed, m/s")
      ->capture_default_str();
  run->add_option("--min-speed", o.sim.controller.min_speed_mps,
                  "Controller speed in sharp turns, m/s")
      ->capture_default_str();
  run->add_option("--footprint", run_args->footprint,
                  "Robot box LENGTH,WIDTH in m (default 0.99,0.67)")
      ->delimiter(',');
  run->add_option(
      "--clearance", o.plan.footprint_radius_m,
      "Planning clearance from walls in m (default: the footprint's circumradius + 0.05,\n"
      "0.65 for the Husky, so it can turn on the spot anywhere on its path)");
  run->add_option("--beams", o.sim.lidar.num_beams, "LiDAR beams")->capture_default_str();
  run->add_option("--fov-deg", run_args->fov_deg, "LiDAR field of view, degrees")
      ->capture_default_str();
  run->add_option("--max-range", o.sim.lidar.max_range_m, "LiDAR max range, m")
      ->capture_default_str();
  run->add_option("--range-noise", o.sim.lidar.range_noise_stddev_m, "LiDAR range noise std dev, m")
      ->capture_default_str();
  run->add_option("--dropout", o.sim.lidar.dropout_prob, "LiDAR dropout probability per beam")
      ->capture_default_str();
  run->add_option("--laser-unknown", run_args->laser_unknown,
                  "What beams make of unknown cells: hit | free")
      ->capture_default_str();
  run->add_option("--odom-trans-noise", o.sim.odometry.trans_per_m,
                  "Odometry translation error, m per sqrt(m)")
      ->capture_default_str();
  run->add_option("--odom-rot-noise", o.sim.odometry.rot_per_rad,
                  "Odometry rotation error, rad per sqrt(rad)")
      ->capture_default_str();
  run->add_option("--odom-rot-per-m", o.sim.odometry.rot_per_m,
                  "Odometry heading drift, rad per sqrt(m)")
      ->capture_default_str();
  run->add_option("--odom-scale-error", o.sim.odometry.scale_error,
                  "Odometry systematic distance error (relative)")
      ->capture_default_str();
  run->add_option("--gyro-noise", o.sim.gyro.noise_radps, "Gyro yaw-rate noise std dev, rad/s")
      ->capture_default_str();
  run->add_flag("--no-gyro", run_args->no_gyro, "Record no gyro yaw rate");
  run->add_option("--p-open", o.world.doors.p_open, "Probability a door (of a mapped room) is open")
      ->capture_default_str();
  run->add_option("--max-time", o.sim.max_time_s,
                  "Fail if the run takes longer (s; 0 = from the path length)")
      ->capture_default_str();
  run->callback([run_args] { DoRun(*run_args); });

  auto render_args = std::make_shared<std::pair<std::string, std::string>>();
  auto render_opt = std::make_shared<RenderRunOptions>();
  CLI::App* render = sim->add_subcommand(
      "render",
      "Draw a recorded run as PNG: map, door panels, labels, true (green) and odometry (blue)\n"
      "trajectories, a few scans from the true pose (red), collisions (magenta).");
  render->add_option("run", render_args->first, "Run folder written by `navfeat sim run`")
      ->required();
  render->add_option("--out", render_args->second, "PNG to write")->required();
  render->add_option("--pixels-per-m", render_opt->pixels_per_m, "Scale (0: fit --max-side)")
      ->capture_default_str();
  render->add_option("--max-side", render_opt->max_side_px, "Longer image side when fitting, px")
      ->capture_default_str();
  render->add_option("--scans", render_opt->num_scans, "Number of scans drawn")
      ->capture_default_str();
  render->callback([render_args, render_opt] {
    common::map::WritePng(RenderRun(render_args->first, *render_opt), render_args->second);
  });
}

}  // namespace navfeat::sim::run
