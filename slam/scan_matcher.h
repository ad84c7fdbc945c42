// Scan-to-map matching: a multi-resolution correlative search over a window around the
// seed pose (exhaustive on the coarsest max-pooled level of the grid's match field, then
// the best candidates refined level by level), followed by Levenberg–Marquardt on the
// smoothed field (bilinear, minimising sum (1 - M(T p))^2, as Hector SLAM does).
// Degeneracy (a featureless corridor lets the match slide along it) is read from the
// point-to-line Hessian sum(n n^T) of the scan's surface normals: along an eigen-direction
// with too little curvature the result keeps the seed's value instead of the match's.
//
// Poses are the robot (base) pose in the grid's frame; points are in the robot frame.
#ifndef NAVFEAT_SLAM_SCAN_MATCHER_H_
#define NAVFEAT_SLAM_SCAN_MATCHER_H_

#include <Eigen/Core>
#include <vector>

#include "slam/log_odds_grid.h"
#include "slam/pose2.h"

namespace navfeat::slam {

struct MatchOptions {
  double window_xy_m = 0.3;      // search +- this around the seed, in x and y
  double window_yaw_rad = 0.15;  // and +- this in heading
  int start_level = 3;           // coarsest pyramid level searched exhaustively
  int candidates = 4;            // best coarse candidates refined level by level
  int search_stride = 2;         // the search scores every k-th point; LM uses all
  // The angular step at level k moves a point at this range by one level-k cell.
  double angle_step_range_m = 10.0;
  int lm_iterations = 15;
  // Motion prior of the search: a candidate's mean field score loses
  // prior_weight * ((dxy / window_xy)^2 + (dyaw / window_yaw)^2). Without it a sparse
  // keyframe map pulls scans back to where its keyframes were taken (their beams hit the
  // same cells again). 0 = flat prior (loop closure, where the seed is uncertain).
  double prior_weight = 0.1;
  // Mean field value over the points below which a match counts as failed.
  double min_score = 0.25;
  // A translation direction is degenerate when its curvature is below this fraction
  // of the strongest one (straight corridors give about 0.001..0.01; rooms 0.2..1; 0.05
  // already flags cluttered real corridors that still constrain the match).
  double degenerate_ratio = 0.02;
  bool refine = true;  // run LM after the search
  // Motion prior of the LM refinement (Cartographer-style): adds
  //   N * (prior_xy_per_m2 * |t - t_seed|^2 + prior_yaw_per_rad2 * (yaw - yaw_seed)^2)
  // to the cost (N = number of points, so the balance does not depend on the beam count).
  // Wheel odometry over one scan interval is good to millimetres in translation but
  // slips in heading: a strong translation prior stops the match sliding along weakly
  // constrained directions (corridors, open space), a weak one on heading lets the scan
  // correct the odometry's rotation. 0 = none (loop closure: the seed is a guess).
  double prior_xy_per_m2 = 0.0;
  double prior_yaw_per_rad2 = 0.0;
  // The constrained pose is kept only if its mean field score is at most this much below
  // the unconstrained one (else the odometry is taken to have slipped).
  double prior_max_score_loss = 0.03;
};

struct MatchResult {
  Pose2 pose;
  double score = 0.0;                        // mean field value at `pose`, 0..~1
  double search_score = 0.0;                 // best correlative score (level 0)
  bool ok = false;                           // score >= min_score
  bool degenerate = false;                   // the seed was kept along `weak_direction`
  Eigen::Vector2d weak_direction{0.0, 0.0};  // unit, grid frame
  bool prior_used = false;                   // the motion prior's pose was kept
  double normal_ratio = 0.0;                 // smallest / largest eigenvalue of the normal Hessian
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();  // J^T J at the result (x, y in m)
};

// Mean field value of the points placed at `pose` on pyramid `level` (0 = bilinear field).
double ScorePose(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                 const Pose2& pose, int level);

// sum n n^T over the scan's surface normals (robot frame), from neighbouring points.
Eigen::Matrix2d NormalHessian(const std::vector<Eigen::Vector2d>& points);

MatchResult MatchScan(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& seed, const MatchOptions& options);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_SCAN_MATCHER_H_
