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

#include "sim/run/coverage.h"
#include "sim/run/drive.h"

namespace navfeat::sim::run {

inline constexpr char kLogFile[] = "run.clf";
inline constexpr char kSidecarFile[] = "run.json";
inline constexpr char kRunLabelsFile[] = "labels.yaml";
inline constexpr char kTrajectoryFile[] = "trajectory.yaml";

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

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_RECORDER_H_
