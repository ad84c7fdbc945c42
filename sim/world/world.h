// World: the simulator's static environment for one run — an occupancy grid with the
// door panels drawn in the map erased, plus one rigid door panel per labelled doorway,
// each placed open or closed for the run (the paper's door synthesis).
//
// Door synthesis (issue 3 §1): every panel annotated in the map (Doorway.panel_in_map)
// is erased from the grid; then each run places every door again from a seed: open,
// with the frame–panel angle uniform in [min_open_angle_deg, max_open_angle_deg] and
// swinging to the labelled side, or closed in its frame. Where the room behind a door
// exists in the map (Doorway.room_mapped) the state is drawn (open with probability
// p_open) and the run's label follows it (closed -> closed_room, open -> open_room);
// otherwise the door keeps the state of its label (open_room -> open at a drawn angle).
//
// Coordinates: world metres in the map frame (common/map/grid.h). A panel is a thin
// rectangle: one short edge lies on the hinge jamb, its long axis points from the hinge
// along `yaw_rad`, it is `length_m` long and `thickness_m` thick, centred on that axis.
// A closed panel's axis runs from the hinge jamb to the other jamb (angle 0); an open
// one is turned by angle_deg towards Doorway.swing.
#ifndef NAVFEAT_SIM_WORLD_WORLD_H_
#define NAVFEAT_SIM_WORLD_WORLD_H_

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/map/labels.h"
#include "sim/world/raycast.h"

namespace navfeat::sim::world {

struct DoorConfig {
  double p_open = 0.5;  // probability a mapped-room door is open in a run
  double min_open_angle_deg = 30.0;
  double max_open_angle_deg = 100.0;
  double thickness_m = 0.04;
  // Erasing drawn panels: cells whose centre lies within this distance of the drawn
  // panel's axis segment are set free...
  double erase_half_width_m = 0.15;
  // ...except wall cells: within this distance of the jamb line and outside the opening.
  double wall_protect_m = 0.15;
};

struct WorldConfig {
  DoorConfig doors;
  UnknownPolicy unknown = UnknownPolicy::kHit;  // what the laser makes of unknown cells
};

// The state of one door in one run.
struct DoorState {
  std::string feature_id;  // id of the labelled feature the door belongs to
  bool open = false;
  double angle_deg = 0.0;  // frame–panel angle; 0 when closed
  Panel panel;             // where it stands in this run
};

class World {
 public:
  // Erases the panels drawn in `grid` (see DoorConfig) and places every labelled door
  // with Rng::ForStream(seed, 0). `labels` are the map's labels (the same map frame).
  World(common::map::OccupancyGrid grid, const common::map::MapLabels& labels,
        const WorldConfig& config, uint64_t seed);
  // Rebuilds a recorded run: the given door states instead of drawn ones (matched to
  // the labels by feature_id; every labelled door must be present).
  World(common::map::OccupancyGrid grid, const common::map::MapLabels& labels,
        const WorldConfig& config, const std::vector<DoorState>& doors);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // The grid with drawn panels erased (panels are NOT rasterised into it).
  const common::map::OccupancyGrid& grid() const { return grid_; }
  const std::vector<DoorState>& doors() const { return doors_; }
  // All door panels of this run (one per door, open or closed) for collisions.
  std::vector<Panel> panels() const;
  // The run's labels: door features' classes follow the door states (see top).
  const common::map::MapLabels& labels() const { return labels_; }
  // Exact caster over grid() and panels() (WorldConfig::unknown decides unknown cells).
  const RayCaster& caster() const { return *caster_; }

  // Where a door stands in its frame (closed) or open by angle_deg, per its Doorway.
  static Panel PlacePanel(const common::map::Doorway& door, double angle_deg, double thickness_m);
  // Sets free the cells of a panel drawn in the map (see DoorConfig). Returns how many.
  static int ErasePanel(const common::map::Doorway& door, const DoorConfig& config,
                        common::map::OccupancyGrid& grid);

 private:
  void Finish(const WorldConfig& config);

  common::map::OccupancyGrid grid_;
  common::map::MapLabels labels_;
  std::vector<DoorState> doors_;
  std::unique_ptr<RayCaster> caster_;
};

}  // namespace navfeat::sim::world

#endif  // NAVFEAT_SIM_WORLD_WORLD_H_
