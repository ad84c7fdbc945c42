// PoseGraph: SE(2) pose-graph optimisation by Gauss–Newton, each normal-equation system
// solved by sparse Cholesky (CHOLMOD). Edge error (g2o's SE2 form):
//   e = [ R(yaw_z)^T (R(yaw_i)^T (t_j - t_i) - t_z) ; wrap(yaw_j - yaw_i - yaw_z) ]
// where z = (t_z, yaw_z) is the measured pose of node j in node i's frame. Edges marked
// robust (loop closures) are down-weighted by iteratively reweighted least squares with
// a Huber or Cauchy kernel on chi2 = e^T Omega e, so a single false closure pulls with a
// bounded (Huber) or vanishing (Cauchy) force instead of wrecking the map.
// Node 0 is held fixed (the gauge). Poses are in the SLAM map frame (see pose2.h).
#ifndef NAVFEAT_SLAM_POSE_GRAPH_H_
#define NAVFEAT_SLAM_POSE_GRAPH_H_

#include <Eigen/Core>
#include <vector>

#include "slam/pose2.h"

namespace navfeat::slam {

enum class RobustKernel { kNone, kHuber, kCauchy };

struct GraphEdge {
  int from = 0;
  int to = 0;
  Pose2 measurement;  // pose of `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool robust = false;  // apply the robust kernel (loop closures)
};

struct OptimizeOptions {
  int max_iterations = 20;
  // Stop when the largest update is below these.
  double tolerance_m = 1e-4;
  double tolerance_rad = 1e-5;
  RobustKernel kernel = RobustKernel::kCauchy;
  // Kernel width in sqrt(chi2) units: a closure whose error is this many standard
  // deviations keeps half its weight (Cauchy) or starts its linear tail (Huber).
  double kernel_width = 3.0;
};

struct OptimizeSummary {
  int iterations = 0;
  double initial_cost = 0.0;  // robustified, at the start
  double final_cost = 0.0;
};

class PoseGraph {
 public:
  int AddNode(const Pose2& initial);
  void AddEdge(const GraphEdge& edge);
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const Pose2& node(int i) const { return nodes_[i]; }
  void set_node(int i, const Pose2& p) { nodes_[i] = p; }
  const std::vector<Pose2>& nodes() const { return nodes_; }
  const GraphEdge& edge(int i) const { return edges_[i]; }
  // The robust weight of each edge after the last Optimize (1 for non-robust edges).
  double edge_weight(int i) const {
    return i < static_cast<int>(weights_.size()) ? weights_[i] : 1.0;
  }

  OptimizeSummary Optimize(const OptimizeOptions& options);

  // Error of an edge at the current node estimates.
  Eigen::Vector3d EdgeError(const GraphEdge& e) const;

 private:
  std::vector<Pose2> nodes_;
  std::vector<GraphEdge> edges_;
  std::vector<double> weights_;
};

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_POSE_GRAPH_H_
