#include "sim/run/drive.h"

#include <utility>

#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "sim/run/trajectory.h"

namespace navfeat::sim::run {

plan::PlanOptions EffectivePlanOptions(const RunOptions& options) {
  plan::PlanOptions p = options.plan;
  // The footprint's circumradius plus a margin: the box can turn on the spot anywhere.
  if (p.footprint_radius_m <= 0.0) p.footprint_radius_m = options.sim.robot.circumradius_m() + 0.05;
  if (p.passage_radius_m < 0.0) p.passage_radius_m = 0.5 * options.sim.robot.width_m + 0.1;
  return p;
}

Drive StartDrive(const RunOptions& options) {
  options.sim.Validate();
  const common::map::OccupancyGrid grid = common::map::LoadMap(options.map_path);
  common::map::MapLabels labels;
  if (!options.labels_path.empty()) labels = common::map::LoadLabels(options.labels_path);
  world::World world(grid, labels, options.world, options.seed);
  Drive drive;
  drive.path = PlanTrajectory(world, options.trajectory, EffectivePlanOptions(options),
                              options.map_path, options.enter_rooms);
  drive.simulator = std::make_unique<Simulator>(
      std::move(world), drive.path.points_m, drive.path.start_yaw_rad, options.sim, options.seed);
  return drive;
}

}  // namespace navfeat::sim::run
