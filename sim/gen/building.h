// The procedural building generator: office-like floors at 0.05 m per cell with their
// exact labels. Pipeline (all from one seed, sub-streams per stage, so the same options
// give the same bytes): corridor skeleton (skeleton.h) -> rooms, doorways, alcoves,
// recesses (rooms.h) -> walls, pillars, clutter, door panels (details.h) -> SLAM-like
// imperfections (noise.h) -> crop -> labels (doors, corridor mouths) and split regions.
//
// The building is drawn in its own frame and placed in the map frame by a rotation
// (buildings at any angle, like real maps); labels are in the map frame (metres) of
// common/map/grid.h, positions as defined in common/map/labels.h.
#ifndef NAVFEAT_SIM_GEN_BUILDING_H_
#define NAVFEAT_SIM_GEN_BUILDING_H_

#include <cstdint>
#include <optional>
#include <string>

#include "common/map/grid.h"
#include "common/map/labels.h"
#include "sim/gen/geometry.h"
#include "sim/gen/skeleton.h"

namespace navfeat::sim::gen {

enum class SplitMode { kNone, kTrain, kTest, kRegions };

struct GenOptions {
  uint64_t seed = 1;
  std::string style = "mixed";    // office | hall | campus | mixed (one of the three per seed)
  Vec2 size_m{50, 40};            // the building's bounding canvas, before rotation
  double noise = -1;              // imperfections 0..1; < 0: drawn from the seed
  double clutter = -1;            // furniture density 0..1; < 0: drawn from the seed
  std::optional<double> yaw_deg;  // building rotation; unset: drawn from the seed
  double resolution_m = 0.05;
  // Door-wide shallow notches in corridor walls that are not doors, per metre of frontage:
  // real building maps show <= 0.01 (docs/generator.md); the shipped maps were drawn at 0.06.
  double recesses_per_m = 0.01;
  // Furniture groups in halls and rooms (details.h DrawFurnitureGroups), density 0..2: 0
  // (the default) draws none, so maps generated before it keep their bytes.
  double furniture_groups = 0.0;
  SplitMode split = SplitMode::kNone;
};

struct GenStats {
  Style style = Style::kOffice;
  double noise = 0, clutter = 0, yaw_deg = 0;
  int l_junctions = 0, t_junctions = 0, x_junctions = 0, other_junctions = 0;
  int hall_junctions = 0;  // halls two or more corridors open into (not labelled)
  int halls = 0, dead_ends = 0;
  int rooms = 0, alcoves = 0, recesses = 0, pillars = 0, furniture_groups = 0;
  int closed_doors = 0, open_doors = 0, open_doors_without_panel = 0, corridor_labels = 0;
};

struct GeneratedMap {
  common::map::OccupancyGrid grid;
  common::map::MapLabels labels;  // `map` left empty: the writer knows where the map goes
  GenStats stats;
  // Wall thickness of interior walls (doors are cut through these).
  double wall_t_m = 0.2;
};

// Throws common::Error on invalid options (unknown style, size out of range ...).
GeneratedMap Generate(const GenOptions& options);

// "office" ... -> Style; throws on anything else ("mixed" is resolved by Generate).
std::optional<Style> StyleFromString(const std::string& s);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_BUILDING_H_
