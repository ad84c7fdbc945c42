// The start of every simulated drive — `navfeat sim run` (sim/run/recorder.h), dataset
// generation (dataset/generate.h) and `navfeat run` with Experiments Two and Three
// (infer/pipeline.h): the map and labels loaded, the world made from the seed (door states
// and panels), the route planned through it, and the simulator built on them. One
// definition, so that the same options and seed give the same run in all three.
//
// Poses and paths in world metres, the map frame (common/map/grid.h).
#ifndef NAVFEAT_SIM_RUN_DRIVE_H_
#define NAVFEAT_SIM_RUN_DRIVE_H_

#include <cstdint>
#include <memory>
#include <string>

#include "sim/plan/planner.h"
#include "sim/run/simulator.h"
#include "sim/world/world.h"

namespace navfeat::sim::run {

// PlanOptions whose robot-dependent radii EffectivePlanOptions() fills in: footprint
// radius 0 and passage radius -1 (see there).
inline plan::PlanOptions AutoPlanOptions() {
  plan::PlanOptions p;
  p.footprint_radius_m = 0.0;
  p.passage_radius_m = -1.0;
  return p;
}

struct RunOptions {
  std::string map_path;             // map_server YAML
  std::string labels_path;          // "" = no labels, so no doors
  std::string trajectory = "auto";  // auto | every-edge | coverage | waypoint file
  uint64_t seed = 0;                // the world's (doors) and the simulator's (noise)
  bool enter_rooms = false;         // plan through labelled doorways too
  SimConfig sim;
  world::WorldConfig world;
  plan::PlanOptions plan = AutoPlanOptions();
};

// The planning options a run uses: footprint_radius_m <= 0 becomes the footprint's
// circumradius + 0.05 m (the box turns on the spot anywhere on its path), a negative
// passage_radius_m its half-width + 0.1 m (it drives a narrow passage lengthwise with
// 0.1 m to spare on each side; 0.435 m for the Husky).
plan::PlanOptions EffectivePlanOptions(const RunOptions& options);

// A planned route and the simulator that drives it. The simulator owns the world:
// simulator->world().labels() are the run's labels (door classes follow its doors) and
// simulator->world().doors() its door states.
struct Drive {
  plan::PlannedPath path;
  std::unique_ptr<Simulator> simulator;
};

// Validates options.sim, loads the map (and labels, if named), makes the world, plans the
// route (warnings on stderr, sim/run/trajectory.h) and builds the simulator. Throws
// common::Error naming the file for a bad map, labels or waypoint file.
Drive StartDrive(const RunOptions& options);

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_DRIVE_H_
