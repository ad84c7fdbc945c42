// LogOddsGrid: a growing log-odds occupancy grid updated along laser beams (hit in the
// end cell, miss in every cell the beam crosses before it, Amanatides–Woo traversal;
// each cell changes at most once per scan, hits first), optionally with the smoothed
// "match field" the scan matcher reads: the occupied probability blurred by a Gaussian
// (kept up to date incrementally, the blur is linear) plus a max-pooled pyramid for the
// coarse correlative search.
//
// Coordinates: the grid is axis-aligned with its frame (the SLAM map frame, or a
// submap's frame); cell (ix, iy) covers [ox + ix*res, ox + (ix+1)*res) x [oy + iy*res, ...),
// rows from the bottom, exactly as common::map::OccupancyGrid with origin yaw 0. The grid grows
// (by whole cells, so the lattice never moves) when a scan reaches outside it.
#ifndef NAVFEAT_SLAM_LOG_ODDS_GRID_H_
#define NAVFEAT_SLAM_LOG_ODDS_GRID_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/map/grid.h"

namespace navfeat::slam {

struct LogOddsOptions {
  double resolution_m = 0.05;
  // GMapping-like evidence: about 3 hits make a cell certain, misses erode it slowly,
  // so a wall needs several sightings before it shows (the lag the paper describes).
  float hit = 0.85f;   // log-odds added by a beam ending in the cell (p = 0.7)
  float miss = -0.4f;  // log-odds added by a beam crossing the cell (p = 0.4)
  float min = -2.0f;   // clamps keep the map able to change (dynamic obstacles)
  float max = 3.5f;
  bool with_field = false;  // maintain the matcher's smoothed field and pyramid
  double field_sigma_cells = 1.0;
  int pyramid_levels = 4;  // level k pools 2^k x 2^k cells (0.8 m at 5 cm, k = 4)
};

// One beam: where it ended and whether it hit something there (false = no return
// or clipped: free space along it, no obstacle).
struct Beam {
  Eigen::Vector2d end_m;
  bool hit;
};

class LogOddsGrid {
 public:
  explicit LogOddsGrid(const LogOddsOptions& options);

  // Updates the cells along every beam from `sensor_m` (frame coordinates).
  void InsertScan(const Eigen::Vector2d& sensor_m, const std::vector<Beam>& beams);

  // A trinary nav_msgs grid (origin = lower-left corner of cell (0, 0), yaw 0): 100 where
  // p >= occupied_prob, 0 where p <= free_prob, -1 where unobserved or undecided.
  common::map::OccupancyGrid ToOccupancyGrid(double occupied_prob = 0.65,
                                             double free_prob = 0.35) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return options_.resolution_m; }
  Eigen::Vector2d origin_m() const { return origin_m_; }
  bool empty() const { return width_ == 0; }
  // Log-odds of a cell (0 = unknown; outside the grid too).
  float LogOdds(int ix, int iy) const;
  bool Observed(int ix, int iy) const;

  // --- match field (only with options.with_field) ---
  // Field value at a continuous grid position g = (p - origin) / res, bilinear, with its
  // gradient in cell units. Outside the grid: 0.
  float FieldAt(const Eigen::Vector2d& g, Eigen::Vector2f* gradient) const;
  // Max-pooled field at level k (k = 0 is the field itself), nearest cell.
  float PooledAt(int level, int ix, int iy) const {
    const Level& l = levels_[level];
    ix >>= level;
    iy >>= level;
    if (ix < 0 || iy < 0 || ix >= l.width || iy >= l.height) return 0.0f;
    return l.cells[static_cast<size_t>(iy) * l.width + ix];
  }
  int pyramid_levels() const { return static_cast<int>(levels_.size()); }
  // Drops what only insertion needs (log-odds, stamps) and crops the field and pyramid
  // to where the field is non-zero (aligned to the coarsest pooling block, so every
  // lookup returns what it did before), to save memory once a submap is finished; the
  // field stays usable for matching. The origin moves by whole blocks.
  void FreezeField();
  size_t MemoryBytes() const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> cells;
  };
  void EnsureCovers(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m);
  void Update(size_t index, float delta, uint32_t stamp);
  void RebuildField();
  void AddKernel(int ix, int iy, float amount);
  void RefreshPyramid();
  static float Occupied(float l);

  LogOddsOptions options_;
  int width_ = 0, height_ = 0;
  Eigen::Vector2d origin_m_{0.0, 0.0};
  std::vector<float> log_odds_;
  std::vector<uint32_t> stamp_;  // last scan that changed the cell
  uint32_t scan_count_ = 0;
  std::vector<float> kernel_;  // (2r+1)^2 Gaussian weights
  int kernel_radius_ = 0;
  std::vector<Level> levels_;
  std::vector<int> changed_;  // field cells changed since the pyramid was refreshed
  bool frozen_ = false;
};

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_LOG_ODDS_GRID_H_
