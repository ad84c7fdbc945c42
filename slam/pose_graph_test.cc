#include "slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/random.h"

namespace navfeat::slam {
namespace {

// A 4 x 4 m square walked twice (16 nodes 1 m apart, turning 90 degrees at corners):
// exact relative edges between consecutive nodes plus closures from lap 2 to lap 1.
std::vector<Pose2> SquareTruth() {
  std::vector<Pose2> t;
  Pose2 p;
  for (int i = 0; i < 32; ++i) {
    t.push_back(p);
    p = p * Pose2(1.0, 0.0, (i % 4 == 3) ? M_PI / 2 : 0.0);
  }
  return t;
}

Eigen::Matrix3d Info(double sxy, double syaw) {
  return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
}

PoseGraph DriftedGraph(const std::vector<Pose2>& truth) {
  PoseGraph g;
  // Initial guesses from odometry that drifts 0.05 rad per step.
  Pose2 guess = truth[0];
  g.AddNode(guess);
  for (size_t i = 1; i < truth.size(); ++i) {
    const Pose2 d = truth[i - 1].Between(truth[i]);
    guess = guess * Pose2(d.x_m, d.y_m, d.yaw_rad + 0.05);
    g.AddNode(guess);
    g.AddEdge({static_cast<int>(i - 1), static_cast<int>(i), d, Info(0.05, 0.02), false});
  }
  for (int i = 16; i < 32; i += 3) {
    g.AddEdge({i - 16, i, truth[i - 16].Between(truth[i]), Info(0.05, 0.02), true});
  }
  return g;
}

double MaxError(const PoseGraph& g, const std::vector<Pose2>& truth) {
  double e = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    e = std::max(e, (g.node(i).translation() - truth[i].translation()).norm());
    e = std::max(e, std::abs(NormalizeAngle(g.node(i).yaw_rad - truth[i].yaw_rad)));
  }
  return e;
}

TEST(PoseGraphTest, RecoversTheKnownAnswer) {
  const std::vector<Pose2> truth = SquareTruth();
  PoseGraph g = DriftedGraph(truth);
  EXPECT_GT(MaxError(g, truth), 1.0);
  OptimizeOptions o;
  o.kernel = RobustKernel::kNone;
  const OptimizeSummary s = g.Optimize(o);
  // Consistent edges: the optimum is the truth itself.
  EXPECT_LT(MaxError(g, truth), 1e-6);
  EXPECT_LT(s.final_cost, 1e-9);
  EXPECT_GT(s.initial_cost, 100.0);
}

TEST(PoseGraphTest, CauchyIgnoresOneFalseClosure) {
  const std::vector<Pose2> truth = SquareTruth();
  for (RobustKernel kernel : {RobustKernel::kCauchy, RobustKernel::kNone}) {
    PoseGraph g = DriftedGraph(truth);
    // A false closure: node 30 claimed to sit 3 m off where node 8 really is.
    const int bad = g.num_edges();
    g.AddEdge({8, 30, Pose2(3.0, 1.0, 0.5), Info(0.05, 0.02), true});
    OptimizeOptions o;
    o.kernel = kernel;
    g.Optimize(o);
    if (kernel == RobustKernel::kCauchy) {
      EXPECT_LT(MaxError(g, truth), 0.01);
      EXPECT_LT(g.edge_weight(bad), 0.01);
      EXPECT_GT(g.edge_weight(bad - 1), 0.9);
    } else {
      EXPECT_GT(MaxError(g, truth), 0.1);  // without a kernel it does wreck the map
    }
  }
}

TEST(PoseGraphTest, EdgeErrorOfExactEdgeIsZero) {
  PoseGraph g;
  g.AddNode(Pose2(1, 2, 0.3));
  g.AddNode(Pose2(2, 4, -1.0));
  GraphEdge e{0, 1, Pose2(1, 2, 0.3).Between(Pose2(2, 4, -1.0)), Info(1, 1), false};
  EXPECT_LT(g.EdgeError(e).norm(), 1e-12);
  e.measurement = Pose2(e.measurement.x_m + 0.1, e.measurement.y_m, e.measurement.yaw_rad);
  // Error in the measured frame: rotated by the measured heading.
  const Eigen::Vector3d err = g.EdgeError(e);
  EXPECT_NEAR(err.head<2>().norm(), 0.1, 1e-12);
  EXPECT_NEAR(err.z(), 0.0, 1e-12);
}

TEST(PoseGraphTest, RejectsBadEdges) {
  PoseGraph g;
  g.AddNode(Pose2());
  EXPECT_THROW(g.AddEdge({0, 0, Pose2(), Info(1, 1), false}), common::Error);
  EXPECT_THROW(g.AddEdge({0, 5, Pose2(), Info(1, 1), false}), common::Error);
}

}  // namespace
}  // namespace navfeat::slam
