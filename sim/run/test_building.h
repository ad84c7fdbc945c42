// Test fixture shared by sim/run's tests: a tiny building at 0.1 m cells — a corridor
// x in [1, 21] m, y in [1, 3] m with a closed room above it (x in [8, 12], y in
// [3.2, 7]) behind a 1 m doorway at x in [9.5, 10.5] on the wall y in [3, 3.2] —
// and labels with that room's door (hinge at jamb a, swinging into the room).
#ifndef NAVFEAT_SIM_RUN_TEST_BUILDING_H_
#define NAVFEAT_SIM_RUN_TEST_BUILDING_H_

#include <filesystem>
#include <string>

#include "common/map/grid.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"

namespace navfeat::sim::run {

inline common::map::OccupancyGrid TestBuildingGrid() {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid grid(220, 80, info, common::map::kOccupied);
  const auto fill = [&](int x0, int y0, int x1, int y1) {
    for (int iy = y0; iy < y1; ++iy) {
      for (int ix = x0; ix < x1; ++ix) grid.at(ix, iy) = common::map::kFree;
    }
  };
  fill(10, 10, 210, 30);  // corridor
  fill(80, 32, 120, 70);  // room
  fill(95, 30, 105, 32);  // doorway
  return grid;
}

inline common::map::MapLabels TestBuildingLabels(const std::string& map_file) {
  common::map::MapLabels labels;
  labels.map = map_file;
  common::map::Feature room;
  room.id = "room1";
  room.cls = common::map::FeatureClass::kClosedRoom;
  room.position_m = {10.0, 3.1};
  common::map::Doorway door;
  door.jamb_a_m = {9.5, 3.1};
  door.jamb_b_m = {10.5, 3.1};
  door.hinge = common::map::Jamb::kA;
  door.swing = common::map::Side::kLeft;  // +y, into the room
  door.room = common::map::Side::kLeft;
  door.room_mapped = true;
  room.door = door;
  labels.features.push_back(room);
  return labels;
}

// Writes building.yaml/.pgm and labels.yaml into `dir`; returns the map YAML's path.
inline std::string WriteTestBuilding(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  common::map::SaveMap(TestBuildingGrid(), (dir / "building.yaml").string());
  common::map::SaveLabels(TestBuildingLabels("building.yaml"), (dir / "labels.yaml").string());
  return (dir / "building.yaml").string();
}

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_TEST_BUILDING_H_
