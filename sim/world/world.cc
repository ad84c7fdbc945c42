#include "sim/world/world.h"

#include "sim/common/error.h"

namespace navfeat::sim::world {

World::World(map::OccupancyGrid grid, const map::MapLabels& labels, const WorldConfig& config,
             uint64_t)
    : grid_(std::move(grid)), labels_(labels) {
  Finish(config);
}
World::World(map::OccupancyGrid grid, const map::MapLabels& labels, const WorldConfig& config,
             const std::vector<DoorState>& doors)
    : grid_(std::move(grid)), labels_(labels), doors_(doors) {
  Finish(config);
}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
std::vector<Panel> World::panels() const {
  std::vector<Panel> out;
  for (const DoorState& d : doors_) out.push_back(d.panel);
  return out;
}
Panel World::PlacePanel(const map::Doorway&, double, double) {
  throw common::Error("not implemented");
}
int World::ErasePanel(const map::Doorway&, const DoorConfig&, map::OccupancyGrid&) { return 0; }
void World::Finish(const WorldConfig& config) {
  caster_ = std::make_unique<RayCaster>(grid_, config.unknown);
  caster_->SetPanels(panels());
}

}  // namespace navfeat::sim::world
