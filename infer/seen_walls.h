// The wall surface a simulated run saw: which cells of the true map's walls were in the
// detector's field of view and in sight at some detector frame. It is the denominator of
// "closed rooms on plain walls" (infer/eval/wall_score.h, docs/benchmarks.md).
//
// Wall surface: the obstacle cells of the run's world grid (sim/world: drawn door panels
// erased) with a free 4-neighbour. An obstacle is what stops the simulated laser
// (sim/world/raycast.h): an occupied cell, and an unknown one under UnknownPolicy::kHit (the
// default). In the real maps most walls are unknown space bounding the free space: Willow
// Garage has 270 m of surface from occupied cells alone, 2,596 m with unknown ones. Furniture
// and clutter in the map are surface too.
//
// Length: each surface cell stands for resolution / max(|cos φ|, |sin φ|) of wall, φ the
// wall's direction at the cell, the principal axis of the surface cells in its 5 x 5 window.
// Why: a straight digital wall at angle φ from the nearest grid axis has one surface cell
// per column (row), one per resolution / cos φ of wall; so this is exact for straight walls
// at any angle, where count x resolution is 29 % short at 45° (the G4S map is drawn at about
// 40°). A corner or a lone cell gets between 1 and √2 x resolution. A 1-cell-thick wall's
// two faces are one cell: counted once.
//
// Seen at a frame (true robot pose): the cell's centre is in InFieldOfView (infer/tracker.h:
// the robot-centred 8 x 8 m square and the laser fan), the sensor lies beyond the line of one
// of the cell's exposed faces (the face towards a free 4-neighbour: the back of a wall is not
// seen through it), and the ray from the sensor to the centre reaches it to within
// sight_tolerance_m through the true walls and door panels (InSight, infer/pipeline.h, the
// test of the labels with a smaller tolerance: a label sits in a door frame, a wall cell is
// the obstacle itself). The tolerance of 0.1 m lets a wall be seen at incidence down to
// asin(resolution / 2 / 0.1) from the wall (14.5° at 0.05 m/px); the robot passes most walls
// nearly face-on at some frame, so this loses little.
//
// Cost: per frame only the surface cells in the bounding box of the view's disc are visited
// (rows of a row-major list), a cell once seen is not tested again, and the face test comes
// before the ray.
//
// Coordinates: world metres, the map frame of common/map/grid.h; cells are that grid's.
#ifndef NAVFEAT_INFER_SEEN_WALLS_H_
#define NAVFEAT_INFER_SEEN_WALLS_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/map/grid.h"
#include "infer/tracker.h"
#include "sim/world/world.h"
#include "slam/pose2.h"

namespace navfeat::infer {

struct WallSample {
  Eigen::Vector2d position_m{0, 0};  // the cell's centre, world frame
  double length_m = 0.0;             // the length of wall it stands for
  bool operator==(const WallSample&) const = default;
};

inline constexpr double kWallSightToleranceM = 0.1;

// The wall surface of `grid` with each cell's length, in storage order (rows from the
// bottom, common/map/grid.h); `unknown` as the world's laser treats unknown cells.
std::vector<WallSample> WallSurface(
    const common::map::OccupancyGrid& grid,
    sim::world::UnknownPolicy unknown = sim::world::UnknownPolicy::kHit);

// Marks the surface of world.grid() seen over a run's frames; `unknown`: the world's
// WorldConfig::unknown. Keeps a reference to `world`.
class SeenWalls {
 public:
  SeenWalls(const sim::world::World& world, sim::world::UnknownPolicy unknown,
            const FieldOfView& view, double sight_tolerance_m = kWallSightToleranceM);
  // One detector frame: the true robot pose and the sensor's (both world frame).
  void Mark(const Pose2& robot, const Pose2& sensor);
  // The surface cells seen at some frame so far, in WallSurface's order.
  std::vector<WallSample> Seen() const;
  size_t surface_cells() const { return samples_.size(); }

 private:
  const sim::world::World& world_;
  FieldOfView view_;
  double sight_tolerance_m_;
  std::vector<WallSample> samples_;  // WallSurface(world.grid())
  std::vector<Eigen::Vector2i> cells_;
  std::vector<uint8_t> faces_;     // exposed faces: 1 +x, 2 -x, 4 +y, 8 -y
  std::vector<size_t> row_begin_;  // samples of row iy: [row_begin_[iy], row_begin_[iy + 1])
  std::vector<bool> seen_;
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_SEEN_WALLS_H_
