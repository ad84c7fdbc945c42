#include "sim/run/recorder.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "sim/plan/waypoints.h"
#include "sim/run/trajectory.h"
#include "slam/log/carmen.h"

namespace navfeat::sim::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json Pose(const Eigen::Vector3d& p) { return ordered_json::array({p.x(), p.y(), p.z()}); }
ordered_json Point(const Eigen::Vector2d& p) { return ordered_json::array({p.x(), p.y()}); }

std::string RelativeTo(const std::string& path, const std::string& dir) {
  return fs::relative(fs::absolute(path), fs::absolute(dir)).generic_string();
}

ordered_json ConfigJson(const RunOptions& o, const plan::PlanOptions& plan) {
  const SimConfig& s = o.sim;
  ordered_json j;
  j["rate_hz"] = s.rate_hz;
  j["max_time_s"] = s.max_time_s;
  j["stall_timeout_s"] = s.stall_timeout_s;
  j["recovery"] = {{"after_s", s.recovery_after_s},
                   {"duration_s", s.recovery_s},
                   {"speed_mps", s.recovery_speed_mps},
                   {"turn_radps", s.recovery_turn_radps}};
  j["robot"] = {{"length_m", s.robot.length_m},
                {"width_m", s.robot.width_m},
                {"max_linear_speed_mps", s.robot.max_linear_speed_mps},
                {"max_angular_speed_radps", s.robot.max_angular_speed_radps},
                {"max_linear_accel_mps2", s.robot.max_linear_accel_mps2},
                {"max_angular_accel_radps2", s.robot.max_angular_accel_radps2},
                {"physics_dt_s", s.robot.physics_dt_s},
                {"unknown_is_solid", s.robot.unknown_is_solid}};
  j["odometry"] = {{"trans_per_m", s.odometry.trans_per_m},
                   {"trans_per_rad", s.odometry.trans_per_rad},
                   {"rot_per_rad", s.odometry.rot_per_rad},
                   {"rot_per_m", s.odometry.rot_per_m},
                   {"scale_error", s.odometry.scale_error}};
  j["gyro"] = {{"enabled", s.gyro.enabled},
               {"noise_radps", s.gyro.noise_radps},
               {"bias_radps", s.gyro.bias_radps}};
  const robot::ControllerConfig& c = s.controller;
  j["controller"] = {{"max_speed_mps", c.max_speed_mps},
                     {"min_speed_mps", c.min_speed_mps},
                     {"max_angular_speed_radps", c.max_angular_speed_radps},
                     {"lookahead_m", c.lookahead_m},
                     {"slow_gain", c.slow_gain},
                     {"turn_in_place_rad", c.turn_in_place_rad},
                     {"goal_tolerance_m", c.goal_tolerance_m},
                     {"cusp_angle_rad", c.cusp_angle_rad},
                     {"decel_mps2", c.decel_mps2}};
  const world::LidarConfig& l = s.lidar;
  j["lidar"] = {{"fov_rad", l.fov_rad},
                {"num_beams", l.num_beams},
                {"max_range_m", l.max_range_m},
                {"range_noise_stddev_m", l.range_noise_stddev_m},
                {"dropout_prob", l.dropout_prob},
                {"mount_offset", Pose(l.mount_offset)},
                {"angle_min_rad", l.angle_min_rad()},
                {"angle_increment_rad", l.angle_increment_rad()}};
  const world::DoorConfig& d = o.world.doors;
  j["doors"] = {{"p_open", d.p_open},
                {"min_open_angle_deg", d.min_open_angle_deg},
                {"max_open_angle_deg", d.max_open_angle_deg},
                {"thickness_m", d.thickness_m}};
  j["laser_unknown"] = o.world.unknown == world::UnknownPolicy::kHit ? "hit" : "free";
  j["plan"] = {{"footprint_radius_m", plan.footprint_radius_m},
               {"min_spur_m", plan.min_spur_m},
               {"wall_penalty", plan.wall_penalty},
               {"comfort_clearance_m", plan.comfort_clearance_m},
               {"max_excursion_m", plan.max_excursion_m},
               {"passage_radius_m", plan.passage_radius_m},
               {"min_bridged_part_m", plan.min_bridged_part_m}};
  return j;
}

ordered_json CoverageJson(const LabelCoverage& c) {
  ordered_json j = {{"radius_m", c.radius_m}, {"total", c.labels}, {"seen", c.seen}};
  for (common::map::Split s :
       {common::map::Split::kTrain, common::map::Split::kVal, common::map::Split::kTest}) {
    const int k = static_cast<int>(s);
    j[common::map::ToString(s)] = {{"total", c.split_labels[k]}, {"seen", c.split_seen[k]}};
  }
  return j;
}

}  // namespace

RunSummary RecordRun(const RunOptions& options, const std::string& out_dir) {
  Drive drive = StartDrive(options);
  const plan::PlannedPath& path = drive.path;
  Simulator& sim = *drive.simulator;
  const world::World& world = sim.world();
  fs::create_directories(out_dir);

  // What the world decided.
  common::map::MapLabels run_labels = world.labels();
  run_labels.map = RelativeTo(options.map_path, out_dir);
  ordered_json doors = ordered_json::array();
  RunSummary summary;
  for (const world::DoorState& d : world.doors()) {
    doors.push_back({{"feature_id", d.feature_id},
                     {"open", d.open},
                     {"angle_deg", d.angle_deg},
                     {"panel",
                      {{"hinge_m", Point(d.panel.hinge_m)},
                       {"yaw_rad", d.panel.yaw_rad},
                       {"length_m", d.panel.length_m},
                       {"thickness_m", d.panel.thickness_m}}}});
    ++summary.doors;
    summary.open_doors += d.open;
  }

  slam::log::CarmenWriter carmen;
  carmen.Comment("navfeat sim run: map " + run_labels.map + ", seed " +
                 std::to_string(options.seed) + ", trajectory " + options.trajectory);
  carmen.Comment("FLASER poses are the noisy odometry; true poses are in " +
                 std::string(kSidecarFile));
  ordered_json frames = ordered_json::array();
  std::vector<Eigen::Vector2d> driven;
  Frame f;
  do {
    f = sim.Step();
    driven.push_back(f.true_pose.head<2>());
    carmen.AddFlaser(f.scan.ranges_m, f.scan.angle_min_rad, f.scan.angle_increment_rad,
                     f.scan.max_range_m, f.odom_pose, f.time_s);
    frames.push_back({{"t", f.time_s},
                      {"true", Pose(f.true_pose)},
                      {"odom", Pose(f.odom_pose)},
                      {"v", f.v_mps},
                      {"w", f.w_radps},
                      {"gyro", f.gyro_yaw_rate_radps},
                      {"collisions", f.num_collisions}});
  } while (!sim.done());

  summary.frames = f.index + 1;
  summary.duration_s = f.time_s;
  summary.path_length_m = path.length_m;
  summary.distance_m = sim.distance_m();
  summary.collisions = static_cast<int>(sim.collisions().size());
  summary.recoveries = sim.num_recoveries();
  summary.final_odom_error_m = (f.odom_pose.head<2>() - f.true_pose.head<2>()).norm();
  summary.final_odom_yaw_error_rad = std::abs(robot::AngleDiff(f.odom_pose.z(), f.true_pose.z()));
  summary.graph_nodes = path.graph_nodes;
  summary.graph_edges = path.graph_edges;
  summary.unrouted_share = path.unrouted_share;
  summary.labels = LabelsNearTrajectory(run_labels, driven, 4.0);

  ordered_json collisions = ordered_json::array();
  for (const robot::Collision& c : sim.collisions()) {
    collisions.push_back(
        {{"t", c.time_s},
         {"pose", Pose(c.pose)},
         {"point_m", Point(c.point_m)},
         {"door", c.panel >= 0 ? ordered_json(sim.world().doors()[c.panel].feature_id)
                               : ordered_json(nullptr)}});
  }
  ordered_json j;
  j["format"] = "navfeat-run";
  j["version"] = 1;
  j["map"] = run_labels.map;
  j["source_labels"] = options.labels_path.empty()
                           ? ordered_json(nullptr)
                           : ordered_json(RelativeTo(options.labels_path, out_dir));
  j["labels"] = kRunLabelsFile;
  j["log"] = kLogFile;
  j["trajectory_file"] = kTrajectoryFile;
  j["trajectory"] = options.trajectory;
  j["seed"] = options.seed;
  j["enter_rooms"] = options.enter_rooms;
  j["config"] = ConfigJson(options, EffectivePlanOptions(options));
  j["summary"] = {{"frames", summary.frames},
                  {"duration_s", summary.duration_s},
                  {"path_length_m", summary.path_length_m},
                  {"distance_m", summary.distance_m},
                  {"collisions", summary.collisions},
                  {"recoveries", summary.recoveries},
                  {"final_odom_error_m", summary.final_odom_error_m},
                  {"final_odom_yaw_error_rad", summary.final_odom_yaw_error_rad},
                  {"graph_nodes", summary.graph_nodes},
                  {"graph_edges", summary.graph_edges},
                  {"graph_components", path.graph_components},
                  {"bridges", path.bridges},
                  {"unrouted_share", summary.unrouted_share},
                  {"labels", CoverageJson(summary.labels)}};
  j["doors"] = doors;
  j["collisions"] = collisions;
  // One frame per line keeps the sidecar readable and diffable.
  std::string text = j.dump(1);
  text.resize(text.size() - 2);  // "\n}"
  text += ",\n \"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) text += (i ? ",\n  " : "\n  ") + frames[i].dump();
  text += "\n ]\n}\n";

  const fs::path dir(out_dir);
  carmen.Write((dir / kLogFile).string());
  common::WriteFileAtomically((dir / kSidecarFile).string(), text);
  common::map::SaveLabels(run_labels, (dir / kRunLabelsFile).string());
  plan::SaveWaypoints(plan::ToWaypoints(path, 0.5), (dir / kTrajectoryFile).string());
  return summary;
}

}  // namespace navfeat::sim::run
