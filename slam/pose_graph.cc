#include "slam/pose_graph.h"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace navfeat::slam {

namespace {

Eigen::Matrix2d Rot(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// Weight and robustified cost of an edge with squared error chi2.
void Robustify(RobustKernel kernel, double width, double chi2, double* weight, double* cost) {
  const double k2 = width * width;
  switch (kernel) {
    case RobustKernel::kNone:
      *weight = 1.0;
      *cost = chi2;
      return;
    case RobustKernel::kHuber: {
      const double r = std::sqrt(chi2);
      if (r <= width) {
        *weight = 1.0;
        *cost = chi2;
      } else {
        *weight = width / r;
        *cost = 2.0 * width * r - k2;
      }
      return;
    }
    case RobustKernel::kCauchy:
      *weight = 1.0 / (1.0 + chi2 / k2);
      *cost = k2 * std::log1p(chi2 / k2);
      return;
  }
}

// Owns a cholmod_common for the duration of one solve.
class Cholmod {
 public:
  Cholmod() {
    cholmod_start(&c_);
    c_.print = 0;
  }
  ~Cholmod() { cholmod_finish(&c_); }
  cholmod_common* get() { return &c_; }

 private:
  cholmod_common c_;
};

}  // namespace

int PoseGraph::AddNode(const Pose2& initial) {
  nodes_.push_back(initial);
  return static_cast<int>(nodes_.size()) - 1;
}

void PoseGraph::AddEdge(const GraphEdge& edge) {
  if (edge.from < 0 || edge.to < 0 || edge.from >= num_nodes() || edge.to >= num_nodes() ||
      edge.from == edge.to) {
    throw common::Error("PoseGraph: edge " + std::to_string(edge.from) + " -> " +
                        std::to_string(edge.to) + " does not join two distinct nodes");
  }
  if (!edge.information.allFinite() || !edge.measurement.vector().allFinite()) {
    throw common::Error("PoseGraph: edge with non-finite measurement or information");
  }
  edges_.push_back(edge);
}

Eigen::Vector3d PoseGraph::EdgeError(const GraphEdge& e) const {
  const Pose2& xi = nodes_[e.from];
  const Pose2& xj = nodes_[e.to];
  const Eigen::Vector2d dt = Rot(xi.yaw_rad).transpose() * (xj.translation() - xi.translation());
  Eigen::Vector3d err;
  err.head<2>() = Rot(e.measurement.yaw_rad).transpose() * (dt - e.measurement.translation());
  err.z() = NormalizeAngle(xj.yaw_rad - xi.yaw_rad - e.measurement.yaw_rad);
  return err;
}

OptimizeSummary PoseGraph::Optimize(const OptimizeOptions& options) {
  OptimizeSummary summary;
  const int n = num_nodes();
  weights_.assign(edges_.size(), 1.0);
  if (n < 2 || edges_.empty()) return summary;
  Cholmod cm;
  const size_t dim = 3 * static_cast<size_t>(n);
  auto cost_now = [&]() {
    double total = 0.0;
    for (size_t k = 0; k < edges_.size(); ++k) {
      const Eigen::Vector3d e = EdgeError(edges_[k]);
      const double chi2 = e.dot(edges_[k].information * e);
      double w = 1.0, c = chi2;
      if (edges_[k].robust) Robustify(options.kernel, options.kernel_width, chi2, &w, &c);
      total += c;
    }
    return total;
  };
  summary.initial_cost = cost_now();
  cholmod_factor* l = nullptr;
  for (int it = 0; it < options.max_iterations; ++it) {
    // Upper-triangle triplets: per edge its 3 blocks, plus the gauge prior on node 0.
    const size_t max_nz = edges_.size() * 9 * 3 + 6 * static_cast<size_t>(n) + 6;
    cholmod_triplet* t = cholmod_allocate_triplet(dim, dim, max_nz, 1, CHOLMOD_REAL, cm.get());
    auto* ti = static_cast<int*>(t->i);
    auto* tj = static_cast<int*>(t->j);
    auto* tx = static_cast<double*>(t->x);
    size_t nz = 0;
    auto put_block = [&](int bi, int bj, const Eigen::Matrix3d& m) {
      // (bi, bj) with bi <= bj: the block lands in the upper triangle.
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          if (bi == bj && r > c) continue;
          ti[nz] = 3 * bi + r;
          tj[nz] = 3 * bj + c;
          tx[nz] = m(r, c);
          ++nz;
        }
      }
    };
    cholmod_dense* b = cholmod_zeros(dim, 1, CHOLMOD_REAL, cm.get());
    auto* bx = static_cast<double*>(b->x);
    // Each node gets a tiny diagonal so nodes without edges keep the matrix definite.
    for (int i = 0; i < n; ++i)
      put_block(i, i, Eigen::Matrix3d::Identity() * (i == 0 ? 1e10 : 1e-9));
    for (size_t k = 0; k < edges_.size(); ++k) {
      const GraphEdge& e = edges_[k];
      const Pose2& xi = nodes_[e.from];
      const Pose2& xj = nodes_[e.to];
      const Eigen::Vector3d err = EdgeError(e);
      const double chi2 = err.dot(e.information * err);
      double w = 1.0, c = chi2;
      if (e.robust) Robustify(options.kernel, options.kernel_width, chi2, &w, &c);
      weights_[k] = w;
      const Eigen::Matrix2d rzt = Rot(e.measurement.yaw_rad).transpose();
      const Eigen::Matrix2d rit = Rot(xi.yaw_rad).transpose();
      const double s = std::sin(xi.yaw_rad), co = std::cos(xi.yaw_rad);
      Eigen::Matrix2d drit;  // d R(yaw_i)^T / d yaw_i
      drit << -s, co, -co, -s;
      Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), bj = Eigen::Matrix3d::Zero();
      a.topLeftCorner<2, 2>() = -rzt * rit;
      a.topRightCorner<2, 1>() = rzt * drit * (xj.translation() - xi.translation());
      a(2, 2) = -1.0;
      bj.topLeftCorner<2, 2>() = rzt * rit;
      bj(2, 2) = 1.0;
      const Eigen::Matrix3d om = w * e.information;
      const Eigen::Matrix3d hii = a.transpose() * om * a;
      const Eigen::Matrix3d hjj = bj.transpose() * om * bj;
      const Eigen::Matrix3d hij = a.transpose() * om * bj;
      const Eigen::Vector3d gi = a.transpose() * om * err;
      const Eigen::Vector3d gj = bj.transpose() * om * err;
      put_block(e.from, e.from, hii);
      put_block(e.to, e.to, hjj);
      if (e.from < e.to) {
        put_block(e.from, e.to, hij);
      } else {
        put_block(e.to, e.from, hij.transpose());
      }
      for (int r = 0; r < 3; ++r) {
        bx[3 * e.from + r] -= gi[r];
        bx[3 * e.to + r] -= gj[r];
      }
    }
    t->nnz = nz;
    cholmod_sparse* h = cholmod_triplet_to_sparse(t, nz, cm.get());
    cholmod_free_triplet(&t, cm.get());
    // The sparsity pattern is the same in every iteration: analyse (order) once.
    if (l == nullptr) l = cholmod_analyze(h, cm.get());
    cholmod_factorize(h, l, cm.get());
    const bool ok = cm.get()->status == CHOLMOD_OK;
    cholmod_dense* x = ok ? cholmod_solve(CHOLMOD_A, l, b, cm.get()) : nullptr;
    double max_t = 0.0, max_r = 0.0;
    bool finite = x != nullptr;
    if (x) {
      const auto* dx = static_cast<const double*>(x->x);
      for (size_t i = 0; i < dim; ++i) finite = finite && std::isfinite(dx[i]);
      if (finite) {
        for (int i = 1; i < n; ++i) {
          Pose2& p = nodes_[i];
          p = Pose2(p.x_m + dx[3 * i], p.y_m + dx[3 * i + 1], p.yaw_rad + dx[3 * i + 2]);
          max_t = std::max({max_t, std::abs(dx[3 * i]), std::abs(dx[3 * i + 1])});
          max_r = std::max(max_r, std::abs(dx[3 * i + 2]));
        }
      }
      cholmod_free_dense(&x, cm.get());
    }
    cholmod_free_sparse(&h, cm.get());
    cholmod_free_dense(&b, cm.get());
    if (!finite)
      throw common::Error("PoseGraph: Cholesky factorisation failed (graph not connected?)");
    summary.iterations = it + 1;
    if (max_t < options.tolerance_m && max_r < options.tolerance_rad) break;
  }
  if (l != nullptr) cholmod_free_factor(&l, cm.get());
  summary.final_cost = cost_now();
  // Weights at the solution, for callers that report rejected closures.
  for (size_t k = 0; k < edges_.size(); ++k) {
    if (!edges_[k].robust) continue;
    const Eigen::Vector3d e = EdgeError(edges_[k]);
    double c = 0.0;
    Robustify(options.kernel, options.kernel_width, e.dot(edges_[k].information * e), &weights_[k],
              &c);
  }
  return summary;
}

}  // namespace navfeat::slam
