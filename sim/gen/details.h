// Drawing the details of a planned building onto its canvas: walls (every non-free cell
// within the exterior wall thickness of free space, found with an exact Euclidean
// grown shapes), pillars and furniture groups in halls, furniture clutter in rooms (filled blobs
// or, as a SLAM map sees them, outlines with unknown inside) and the door panels.
//
// Building frame, metres (geometry.h); the canvas is in the map frame (canvas.h).
#ifndef NAVFEAT_SIM_GEN_DETAILS_H_
#define NAVFEAT_SIM_GEN_DETAILS_H_

#include <vector>

#include "common/random.h"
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

// Furniture groups in halls and rooms, as real building maps draw the open areas a robot
// drives past and the rooms it sees through doorways (session 11: in Willow Garage and TSC
// most false open rooms sat in such areas): tables with chairs and desk rows seen at laser
// height as their legs (one- or two-cell dots) or outlines, and fields of chair legs. Every
// cell of a group is at least 1 m inside its hall part (a free band for the robot all
// round) or 0.3 m inside its room, 1.5 m from every keep-clear point (labels) and 2 m from
// every doorway. About one group per 12 m^2 of hall and 10 m^2 of room at density 1. density 0
// draws nothing and draws no random number (the maps of GenOptions::furniture_groups = 0 keep their
// bytes). Returns the groups drawn.
int DrawFurnitureGroups(double density, const std::vector<Vec2>& keep_clear, const Plan& plan,
                        Canvas* canvas, common::Rng& rng);

// Door panels as thick segments: at least 4-connected, so no ray slips through.
void DrawPanels(const Plan& plan, Canvas* canvas);

// The half thickness of a drawn panel.
double PanelHalfThickness(double resolution_m);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_DETAILS_H_
