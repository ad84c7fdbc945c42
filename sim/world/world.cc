#include "sim/world/world.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "common/random.h"

namespace navfeat::sim::world {
namespace {

bool IsDoorFeature(const common::map::Feature& f) {
  return f.door.has_value() && (f.cls == common::map::FeatureClass::kClosedRoom ||
                                f.cls == common::map::FeatureClass::kOpenRoom);
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

void ValidateDoorConfig(const DoorConfig& c) {
  auto bad = [](const std::string& what) { return common::Error("door config: " + what); };
  if (!(c.p_open >= 0.0 && c.p_open <= 1.0)) throw bad("p_open: expected in [0, 1]");
  if (!(c.min_open_angle_deg <= c.max_open_angle_deg))
    throw bad("min_open_angle_deg: expected <= max_open_angle_deg");
  if (!(c.thickness_m > 0.0)) throw bad("thickness_m: expected > 0");
  if (!(c.erase_half_width_m >= 0.0 && c.wall_protect_m >= 0.0))
    throw bad("erase_half_width_m, wall_protect_m: expected >= 0");
}

// A door the world cannot build names its feature.
void CheckDoorway(const common::map::Feature& f) {
  if (!(f.door->width_m() > 0.0)) {
    throw common::Error("labels: feature '" + f.id + "': door jambs coincide (zero width)");
  }
}

}  // namespace

Panel World::PlacePanel(const common::map::Doorway& door, double angle_deg, double thickness_m) {
  const double w = door.width_m();
  if (!(w > 0.0)) throw common::Error("door: the jambs coincide (zero-width doorway)");
  const bool hinge_a = door.hinge == common::map::Jamb::kA;
  const Eigen::Vector2d hinge = hinge_a ? door.jamb_a_m : door.jamb_b_m;
  const Eigen::Vector2d other = hinge_a ? door.jamb_b_m : door.jamb_a_m;
  const Eigen::Vector2d closed = (other - hinge) / w;
  // Left of a->b is counter-clockwise from a->b; seen from jamb b the closed panel points
  // the other way, so the turn towards the same side is clockwise.
  const double sign =
      (door.swing == common::map::Side::kLeft ? 1.0 : -1.0) * (hinge_a ? 1.0 : -1.0);
  Panel p;
  p.hinge_m = hinge;
  p.yaw_rad = std::atan2(closed.y(), closed.x()) + sign * angle_deg * M_PI / 180.0;
  p.length_m = w;
  p.thickness_m = thickness_m;
  return p;
}

int World::ErasePanel(const common::map::Doorway& door, const DoorConfig& config,
                      common::map::OccupancyGrid& grid) {
  if (!door.panel_in_map) return 0;
  const Panel drawn = PlacePanel(door, door.panel_angle_deg, config.thickness_m);
  const Eigen::Vector2d a = drawn.hinge_m, b = drawn.hinge_m + drawn.length_m * drawn.axis();
  const Eigen::Vector2d frame = door.jamb_b_m - door.jamb_a_m;
  const double w = frame.norm();
  const Eigen::Vector2d fu = frame / w;
  // Bounding box of the erase region in cells (corners of the box around the segment).
  const double r = config.erase_half_width_m;
  int x0 = grid.width(), y0 = grid.height(), x1 = -1, y1 = -1;
  for (double dx : {-r, r}) {
    for (double dy : {-r, r}) {
      for (const Eigen::Vector2d& e : {a, b}) {
        const Eigen::Vector2i c = grid.WorldToCell(e + Eigen::Vector2d(dx, dy));
        x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y());
        x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
      }
    }
  }
  // (A rotated grid origin needs a slightly larger box: one cell more on every side.)
  x0 = std::max(0, x0 - 1), y0 = std::max(0, y0 - 1);
  x1 = std::min(grid.width() - 1, x1 + 1), y1 = std::min(grid.height() - 1, y1 + 1);
  int erased = 0;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (!grid.IsOccupied(ix, iy)) continue;
      const Eigen::Vector2d c = grid.CellCenterWorld(ix, iy);
      if (SegmentDistance(c, a, b) > r) continue;
      const Eigen::Vector2d d = c - door.jamb_a_m;
      const double t = d.dot(fu), perp = std::abs(fu.x() * d.y() - fu.y() * d.x());
      if (perp <= config.wall_protect_m && (t <= 0.0 || t >= w)) continue;  // the wall
      grid.at(ix, iy) = common::map::kFree;
      ++erased;
    }
  }
  return erased;
}

World::World(common::map::OccupancyGrid grid, const common::map::MapLabels& labels,
             const WorldConfig& config, uint64_t seed)
    : grid_(std::move(grid)), labels_(labels) {
  const DoorConfig& dc = config.doors;
  ValidateDoorConfig(dc);
  common::Rng rng = common::Rng::ForStream(seed, 0);
  for (common::map::Feature& f : labels_.features) {
    if (!IsDoorFeature(f)) continue;
    CheckDoorway(f);
    const common::map::Doorway& door = *f.door;
    ErasePanel(door, dc, grid_);
    // Both draws for every door, so one door's state never shifts another's.
    const bool draw_open = rng.Uniform() < dc.p_open;
    const double drawn_angle = rng.Uniform(dc.min_open_angle_deg, dc.max_open_angle_deg);
    DoorState s;
    s.feature_id = f.id;
    s.open = door.room_mapped ? draw_open : f.cls == common::map::FeatureClass::kOpenRoom;
    s.angle_deg = s.open ? drawn_angle : 0.0;
    s.panel = PlacePanel(door, s.angle_deg, dc.thickness_m);
    if (door.room_mapped) {
      f.cls =
          s.open ? common::map::FeatureClass::kOpenRoom : common::map::FeatureClass::kClosedRoom;
    }
    doors_.push_back(s);
  }
  Finish(config);
}

World::World(common::map::OccupancyGrid grid, const common::map::MapLabels& labels,
             const WorldConfig& config, const std::vector<DoorState>& doors)
    : grid_(std::move(grid)), labels_(labels) {
  ValidateDoorConfig(config.doors);
  std::map<std::string, const DoorState*> by_id;
  for (const DoorState& d : doors) by_id[d.feature_id] = &d;
  for (common::map::Feature& f : labels_.features) {
    if (!IsDoorFeature(f)) continue;
    CheckDoorway(f);
    const auto it = by_id.find(f.id);
    if (it == by_id.end())
      throw common::Error("door states: feature '" + f.id + "': no recorded state for its door");
    ErasePanel(*f.door, config.doors, grid_);
    DoorState s = *it->second;
    s.panel = PlacePanel(*f.door, s.open ? s.angle_deg : 0.0, config.doors.thickness_m);
    if (f.door->room_mapped) {
      f.cls =
          s.open ? common::map::FeatureClass::kOpenRoom : common::map::FeatureClass::kClosedRoom;
    }
    doors_.push_back(s);
  }
  Finish(config);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

std::vector<Panel> World::panels() const {
  std::vector<Panel> out;
  out.reserve(doors_.size());
  for (const DoorState& d : doors_) out.push_back(d.panel);
  return out;
}

void World::Finish(const WorldConfig& config) {
  caster_ = std::make_unique<RayCaster>(grid_, config.unknown);
  caster_->SetPanels(panels());
}

}  // namespace navfeat::sim::world
