// Scoring a SLAM trajectory on a simulated run (`navfeat sim run`), whose sidecar
// run.json holds the true robot pose of every frame (docs/sim.md):
//  - absolute trajectory error (ATE): the position error of every scan after mapping
//    the SLAM map frame into the world with the known start (Slam::WorldFromMap: the
//    first SLAM pose is the first odometry pose, the first true pose is known), no
//    fitted alignment, so a rotated or shifted map counts as error;
//  - relations in the manner of Kümmerle et al. 2009, made from the true poses: each
//    scan with the first scan at least short_dt_s later (the local, front-end part), and
//    for every k-th scan the first scan at least loop_min_dt_s later whose true position
//    is within loop_max_dist_m (revisits: the loop-closure part). Scored with
//    EvaluateRelations (trajectory_io.h) like the real logs' relations.
// Poses: world frame of the simulated map (common/map/grid.h), Pose2 conventions.
#ifndef NAVFEAT_SLAM_SIM_TRUTH_H_
#define NAVFEAT_SLAM_SIM_TRUTH_H_

#include <string>
#include <vector>

#include "slam/slam.h"
#include "slam/trajectory_io.h"

namespace navfeat::slam {

// The frames of a run.json: time "t" and true pose "true" (keyframe = false). Errors
// name the file and the key or frame index.
std::vector<TrajectoryPoint> ReadRunTruth(const std::string& run_json_path);
std::vector<TrajectoryPoint> ParseRunTruth(const std::string& text, const std::string& name);

struct AteStats {
  int matched = 0;  // estimated poses with a true pose at the same time (within 5 ms)
  double rms_m = 0, mean_m = 0, median_m = 0, max_m = 0;
  double final_m = 0;  // at the last matched scan
};
// `estimate` in the SLAM map frame, mapped into the world by world_from_map.
AteStats ComputeAte(const std::vector<TrajectoryPoint>& estimate,
                    const std::vector<TrajectoryPoint>& truth, const Pose2& world_from_map);

struct TruthRelationOptions {
  double short_dt_s = 0.4;
  double loop_min_dt_s = 30.0;
  double loop_max_dist_m = 1.0;
  int loop_stride = 10;
};
std::vector<Relation> MakeTruthRelations(const std::vector<TrajectoryPoint>& truth,
                                         const TruthRelationOptions& options = {});

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_SIM_TRUTH_H_
