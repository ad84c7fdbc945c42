// The estimated-trajectory text format written by `navfeat slam` and the Freiburg
// relations files (Kümmerle et al. 2009) it is scored with.
//
// Trajectory ("trajectory.txt"): '#' comment lines, then one scan per line:
//   time_s x_m y_m yaw_rad keyframe
// time_s = the scan's ipc timestamp from the log, the pose = robot pose in the SLAM map
// frame (the frame of map.yaml), keyframe = 1 if the scan was inserted into the map.
//
// Relations: one per line "t1 t2 dx dy dz droll dpitch dyaw": the pose of the scan at t2
// in the frame of the scan at t1 (z, roll, pitch ignored). Error of a relation
// (Kümmerle et al.): e = true^-1 * estimated; translational |e.xy|, rotational |e.yaw|.
#ifndef NAVFEAT_SLAM_TRAJECTORY_IO_H_
#define NAVFEAT_SLAM_TRAJECTORY_IO_H_

#include <string>
#include <vector>

#include "slam/pose2.h"
#include "slam/slam.h"

namespace navfeat::slam {

std::string FormatTrajectory(const std::vector<TrajectoryPoint>& trajectory);
void WriteTrajectory(const std::string& path, const std::vector<TrajectoryPoint>& trajectory);
// Errors name the file and line.
std::vector<TrajectoryPoint> ReadTrajectory(const std::string& path);
std::vector<TrajectoryPoint> ParseTrajectory(const std::string& text, const std::string& name);

struct Relation {
  double t1_s, t2_s;
  Pose2 delta;
};
std::vector<Relation> ParseRelations(const std::string& text, const std::string& name);
std::vector<Relation> ReadRelations(const std::string& path);

struct RelationStats {
  int relations = 0;  // in the file
  int used = 0;       // both ends found in the trajectory
  double trans_mean_m = 0, trans_std_m = 0;
  double rot_mean_rad = 0, rot_std_rad = 0;
  // The spread beyond mean +- std (the errors are far from Gaussian: a few long
  // relations dominate the std): median and 90th percentile (nearest rank), maximum.
  double trans_median_m = 0, trans_p90_m = 0, trans_max_m = 0;
  double rot_median_rad = 0, rot_p90_rad = 0, rot_max_rad = 0;
  // Relations spanning less than long_relation_s (neighbouring scans: the front end)
  // and the others (their ends lie minutes apart: loop closures and drift).
  int short_used = 0;
  double short_trans_mean_m = 0, short_rot_mean_rad = 0;
  double long_trans_mean_m = 0, long_rot_mean_rad = 0;
};
// Matches relation times to trajectory times within max_time_gap_s (nearest).
RelationStats EvaluateRelations(const std::vector<TrajectoryPoint>& trajectory,
                                const std::vector<Relation>& relations,
                                double max_time_gap_s = 0.005, double long_relation_s = 1.0);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_TRAJECTORY_IO_H_
