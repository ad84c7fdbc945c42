// Room placement: claims the skeleton's corridors and halls on the canvas, then sweeps
// every "frontage" (each side of each corridor edge, each side of each hall part) and
// lines it with rooms of varied widths and depths, one wall thickness apart, each with
// one or two doorways onto the frontage (and sometimes one into the neighbouring room),
// plus alcoves (niches open to the corridor) and shallow wall recesses — hard
// negatives that look door-like but are not doors.
//
// Building frame, metres (geometry.h); ownership on the Canvas (canvas.h).
#ifndef NAVFEAT_SIM_GEN_ROOMS_H_
#define NAVFEAT_SIM_GEN_ROOMS_H_

#include "common/random.h"
#include "sim/gen/canvas.h"
#include "sim/gen/plan.h"

namespace navfeat::sim::gen {

struct RoomParams {
  double min_depth_m = 2.8, max_depth_m = 6.5;
  double large_room_prob = 0.08;  // open-plan rooms 7..12 m wide
  double gap_prob = 0.06;         // plain wall stretches between rooms
  double closed_prob = 0.65;      // door states: closed, open with panel, no panel drawn
  double open_panel_prob = 0.25;
  double connect_prob = 0.3;  // a door between neighbouring rooms
  double alcove_prob = 0.35;  // where a room does not fit
  double recesses_per_m = 0.06;
};

// Claims corridors and halls (one owner id per edge and per hall, in skeleton order).
// Returns the ids: edges first, then halls.
std::vector<int> ClaimSkeleton(Plan* plan, Canvas* canvas);

void PlaceRooms(const RoomParams& params, Plan* plan, Canvas* canvas, common::Rng& rng);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_ROOMS_H_
