// Plan: everything the building generator decides before drawing details — the
// corridor skeleton, rooms, doorways (with their door panels), alcoves, recesses — in
// the building frame (metres, see geometry.h), and the owner ids they hold on the Canvas.
#ifndef NAVFEAT_SIM_GEN_PLAN_H_
#define NAVFEAT_SIM_GEN_PLAN_H_

#include <vector>

#include "sim/gen/geometry.h"
#include "sim/gen/skeleton.h"

namespace navfeat::sim::gen {

enum class SpaceKind { kNone, kCorridor, kHall, kRoom, kDoorway, kAlcove, kRecess };

struct DoorPlan {
  Vec2 jamb_a{0, 0}, jamb_b{0, 0};  // on the wall centreline, inner faces of the wall ends
  Vec2 room_normal{0, 1};           // unit, from the wall towards the room behind the door
  double wall_t_m = 0.2;
  bool hinge_a = true;
  bool swing_into_room = true;
  bool panel = true;       // a panel is drawn
  double angle_deg = 0.0;  // 0 = closed
  int room = 0;            // owner id of the room behind
  bool Closed() const { return panel && angle_deg == 0.0; }
  // The panel as a segment (hinge, free end) at the swing-side face of the wall.
  void PanelSegment(Vec2* hinge, Vec2* end) const;
};

struct RoomPlan {
  int id = 0;
  Shape box;
  std::vector<int> doors;
};

struct Plan {
  Skeleton skeleton;
  double wall_t_m = 0.2;      // interior walls
  double exterior_t_m = 0.4;  // walls facing the outside
  std::vector<RoomPlan> rooms;
  std::vector<DoorPlan> doors;
  std::vector<Shape> doorways, alcoves, recesses, pillars;
  std::vector<SpaceKind> kind_of_id = {SpaceKind::kNone};  // indexed by owner id

  int NewId(SpaceKind k) {
    kind_of_id.push_back(k);
    return static_cast<int>(kind_of_id.size()) - 1;
  }
  SpaceKind KindOf(int id) const { return kind_of_id[id]; }
};

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_PLAN_H_
