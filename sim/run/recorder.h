// Recording a run (`navfeat sim run`): plan the trajectory, drive the Simulator to the
// end of it and write the run folder:
//   run.clf          CARMEN log: FLASER per frame, noisy odometry in both pose triples
//                    (what GMapping reads), PARAMs giving the 270° fan (slam/log)
//   run.json         the sidecar (format in docs/sim.md): configuration, seed, door
//                    states, collisions, and per frame time, true pose, odometry pose,
//                    velocities, gyro yaw rate — the ground truth the log lacks
//   labels.yaml      the run's labels: door classes follow this run's door states
//   trajectory.yaml  the planned path as a waypoint file (reproduces the run's path)
// Same options and seed => the same bytes in every file. Paths written into the files
// are relative to the run folder.
#ifndef NAVFEAT_SIM_RUN_RECORDER_H_
#define NAVFEAT_SIM_RUN_RECORDER_H_

#include <cstdint>
#include <string>

#include "sim/plan/planner.h"
#include "sim/run/coverage.h"
#include "sim/run/simulator.h"
#include "sim/world/world.h"

namespace navfeat::sim::run {

inline constexpr char kLogFile[] = "run.clf";
inline constexpr char kSidecarFile[] = "run.json";
inline constexpr char kRunLabelsFile[] = "labels.yaml";
inline constexpr char kTrajectoryFile[] = "trajectory.yaml";

// PlanOptions whose robot-dependent radii EffectivePlanOptions() fills in: footprint
// radius 0 and passage radius -1 (see there).
inline plan::PlanOptions AutoPlanOptions() {
  plan::PlanOptions p;
  p.footprint_radius_m = 0.0;
  p.passage_radius_m = -1.0;
  return p;
}

struct RunOptions {
  std::string map_path;             // map_server YAML
  std::string labels_path;          // "" = no labels, so no doors
  std::string trajectory = "auto";  // auto | every-edge | coverage | waypoint file
  uint64_t seed = 0;
  bool enter_rooms = false;  // plan through labelled doorways too
  SimConfig sim;
  world::WorldConfig world;
  plan::PlanOptions plan = AutoPlanOptions();
};

struct RunSummary {
  int frames = 0;
  double duration_s = 0.0;     // simulated
  double path_length_m = 0.0;  // planned
  double distance_m = 0.0;     // driven (true)
  int collisions = 0;
  int recoveries = 0;  // backing off after a contact (SimConfig::recovery_after_s)
  double final_odom_error_m = 0.0;
  double final_odom_yaw_error_rad = 0.0;
  int doors = 0;
  int open_doors = 0;
  int graph_nodes = 0;  // automatic routes only
  int graph_edges = 0;
  double unrouted_share = 0.0;  // see plan::PlannedPath
  LabelCoverage labels;         // of the run's labels, within 4 m of the true trajectory
};

// Plans and records a whole run into `out_dir` (created if missing).
RunSummary RecordRun(const RunOptions& options, const std::string& out_dir);

// The planning options a run uses: footprint_radius_m <= 0 becomes the footprint's
// circumradius + 0.05 m (the box turns on the spot anywhere on its path), a negative
// passage_radius_m its half-width + 0.1 m (it drives a narrow passage lengthwise with
// 0.1 m to spare on each side; 0.435 m for the Husky).
plan::PlanOptions EffectivePlanOptions(const RunOptions& options);

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_RECORDER_H_
