// Drawing the details of a planned building onto its canvas: walls (every non-free cell
// within the exterior wall thickness of free space, found with an exact Euclidean
// grown shapes), pillars in halls, furniture clutter in rooms (filled blobs or,
// as a SLAM map sees them, outlines with unknown inside) and the door panels.
//
// Building frame, metres (geometry.h); the canvas is in the map frame (canvas.h).
#ifndef NAVFEAT_SIM_GEN_DETAILS_H_
#define NAVFEAT_SIM_GEN_DETAILS_H_

#include <vector>

#include "sim/common/random.h"
#include "sim/gen/canvas.h"
#include "sim/gen/plan.h"

namespace navfeat::sim::gen {

// Walls around every free space of the plan: unknown cells within thickness_m of a space
// become occupied, measured per shape with boxes grown as boxes (square corners).
void DrawWalls(const Plan& plan, double thickness_m, Canvas* canvas);

// Pillars in halls, clear of the keep-clear points (label positions) by 1.5 m.
void DrawPillars(const std::vector<Vec2>& keep_clear, Plan* plan, Canvas* canvas, common::Rng& rng);

// Furniture in rooms; density 0 = empty rooms, 1 = a typical office.
void DrawClutter(double density, const Plan& plan, Canvas* canvas, common::Rng& rng);

// Door panels as thick segments: at least 4-connected, so no ray slips through.
void DrawPanels(const Plan& plan, Canvas* canvas);

// The half thickness of a drawn panel.
double PanelHalfThickness(double resolution_m);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_DETAILS_H_
