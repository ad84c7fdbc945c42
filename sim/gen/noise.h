// SLAM-like imperfections added to a clean generated map: ragged wall faces, doubled
// walls (a patch of the map copied with a small shift, as when a scan is misaligned),
// small gaps in walls, speckle, unknown patches in free space, and beams leaking out
// through the outer walls (fans of free rays in the unknown outside, as glass or open
// windows give). Nothing changes within a protected radius of the given points (the
// label positions), so every label stays true.
//
// Operates on map cells; protected points are in the map (world) frame, metres.
#ifndef NAVFEAT_SIM_GEN_NOISE_H_
#define NAVFEAT_SIM_GEN_NOISE_H_

#include <vector>

#include "common/map/grid.h"
#include "common/random.h"
#include "sim/gen/geometry.h"

namespace navfeat::sim::gen {

// level 0 = clean, 1 = a rough SLAM map.
void AddImperfections(double level, const std::vector<Vec2>& protect_world_m, double protect_m,
                      common::map::OccupancyGrid* grid, common::Rng& rng);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_NOISE_H_
