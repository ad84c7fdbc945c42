#include "sim/robot/robot.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "common/error.h"

namespace navfeat::sim::robot {
namespace {

constexpr uintptr_t kWallTag = 1;
constexpr uintptr_t kPanelTagBase = 2;  // panel k has tag kPanelTagBase + k
constexpr uintptr_t kRobotTag = 0;      // Box2D's default user data

double Approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

// Records the beginning of every contact between the robot and anything static.
class Robot::Listener : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
    const uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
    if ((a == kRobotTag) == (b == kRobotTag)) return;
    b2WorldManifold m;
    contact->GetWorldManifold(&m);
    Event e;
    e.tag = a == kRobotTag ? b : a;
    e.point = contact->GetManifold()->pointCount > 0 ? m.points[0] : b2Vec2(0, 0);
    began.push_back(e);
  }
  struct Event {
    uintptr_t tag;
    b2Vec2 point;
  };
  std::vector<Event> began;
};

double RobotConfig::circumradius_m() const { return 0.5 * std::hypot(length_m, width_m); }

void RobotConfig::Validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw common::Error(std::string("robot config: ") + name + " must be positive, got " +
                          std::to_string(v));
    }
  };
  positive(length_m, "length_m");
  positive(width_m, "width_m");
  positive(max_linear_speed_mps, "max_linear_speed_mps");
  positive(max_angular_speed_radps, "max_angular_speed_radps");
  positive(max_linear_accel_mps2, "max_linear_accel_mps2");
  positive(max_angular_accel_radps2, "max_angular_accel_radps2");
  positive(physics_dt_s, "physics_dt_s");
}

std::vector<CellRect> MergeSolidCells(const common::map::OccupancyGrid& grid,
                                      bool unknown_is_solid) {
  const auto solid = [&](int ix, int iy) {
    return grid.IsOccupied(ix, iy) ||
           (unknown_is_solid && grid.at(ix, iy) == common::map::kUnknown);
  };
  std::vector<CellRect> done;
  std::map<std::pair<int, int>, int> open;  // run (x0, x1) -> index of its growing rect
  for (int iy = 0; iy < grid.height(); ++iy) {
    std::map<std::pair<int, int>, int> next;
    for (int ix = 0; ix < grid.width();) {
      if (!solid(ix, iy)) {
        ++ix;
        continue;
      }
      const int x0 = ix;
      while (ix < grid.width() && solid(ix, iy)) ++ix;
      const auto key = std::make_pair(x0, ix);
      const auto it = open.find(key);
      if (it != open.end()) {
        done[it->second].y1 = iy + 1;
        next[key] = it->second;
      } else {
        next[key] = static_cast<int>(done.size());
        done.push_back({x0, iy, ix, iy + 1});
      }
    }
    open = std::move(next);
  }
  return done;
}

Robot::Robot(const common::map::OccupancyGrid& grid, const std::vector<world::Panel>& panels,
             const RobotConfig& config, const Eigen::Vector3d& start_pose)
    : config_(config), offset_m_(grid.info().origin.head<2>()) {
  config_.Validate();
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  listener_ = std::make_unique<Listener>();
  world_->SetContactListener(listener_.get());
  const double res = grid.resolution_m();
  const float yaw = static_cast<float>(grid.info().origin.z());
  const auto local = [&](const Eigen::Vector2d& p) {
    return b2Vec2(static_cast<float>(p.x() - offset_m_.x()),
                  static_cast<float>(p.y() - offset_m_.y()));
  };

  b2BodyDef walls_def;
  b2Body* walls = world_->CreateBody(&walls_def);
  const auto add_box = [&](b2Body* body, const Eigen::Vector2d& centre_m, double hx, double hy,
                           float angle, uintptr_t tag) {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(hx), static_cast<float>(hy), local(centre_m), angle);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.userData.pointer = tag;
    body->CreateFixture(&fd);
  };
  std::vector<CellRect> rects = MergeSolidCells(grid, config_.unknown_is_solid);
  if (config_.unknown_is_solid) {  // a frame of cells around the grid stands for "outside"
    const int w = grid.width(), h = grid.height();
    rects.push_back({-1, -1, w + 1, 0});
    rects.push_back({-1, h, w + 1, h + 1});
    rects.push_back({-1, 0, 0, h});
    rects.push_back({w, 0, w + 1, h});
  }
  for (const CellRect& r : rects) {
    const Eigen::Vector2d centre = grid.GridToWorld({0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)});
    add_box(walls, centre, 0.5 * (r.x1 - r.x0) * res, 0.5 * (r.y1 - r.y0) * res, yaw, kWallTag);
  }
  num_wall_fixtures_ = static_cast<int>(rects.size());
  for (size_t k = 0; k < panels.size(); ++k) {
    const world::Panel& p = panels[k];
    add_box(walls, p.center_m(), 0.5 * p.length_m, 0.5 * p.thickness_m,
            static_cast<float>(p.yaw_rad), kPanelTagBase + k);
  }

  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = local(start_pose.head<2>());
  def.angle = static_cast<float>(start_pose.z());
  def.bullet = true;
  body_ = world_->CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * config_.length_m),
                 static_cast<float>(0.5 * config_.width_m));
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.userData.pointer = kRobotTag;
  body_->CreateFixture(&fd);
}

Robot::~Robot() = default;

Eigen::Vector3d Robot::pose() const {
  const b2Vec2 p = body_->GetPosition();
  return {p.x + offset_m_.x(), p.y + offset_m_.y(),
          std::remainder(double{body_->GetAngle()}, 2.0 * M_PI)};
}

bool Robot::in_contact() const {
  for (const b2ContactEdge* ce = body_->GetContactList(); ce != nullptr; ce = ce->next) {
    if (ce->contact->IsTouching()) return true;
  }
  return false;
}

void Robot::Step(double linear_cmd_mps, double angular_cmd_radps) {
  const double dt = config_.physics_dt_s;
  const double v_target =
      std::clamp(linear_cmd_mps, -config_.max_linear_speed_mps, config_.max_linear_speed_mps);
  const double w_target = std::clamp(angular_cmd_radps, -config_.max_angular_speed_radps,
                                     config_.max_angular_speed_radps);
  v_mps_ = Approach(v_mps_, v_target, config_.max_linear_accel_mps2 * dt);
  w_radps_ = Approach(w_radps_, w_target, config_.max_angular_accel_radps2 * dt);
  const float angle = body_->GetAngle();
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(v_mps_ * std::cos(angle)),
                                  static_cast<float>(v_mps_ * std::sin(angle))));
  body_->SetAngularVelocity(static_cast<float>(w_radps_));
  listener_->began.clear();
  world_->Step(static_cast<float>(dt), 8, 3);
  time_s_ += dt;
  if (!listener_->began.empty()) {
    for (const Listener::Event& e : listener_->began) {
      Collision c;
      c.time_s = time_s_;
      c.pose = pose();
      c.point_m = {e.point.x + offset_m_.x(), e.point.y + offset_m_.y()};
      c.panel = e.tag >= kPanelTagBase ? static_cast<int>(e.tag - kPanelTagBase) : -1;
      collisions_.push_back(c);
    }
    // Stop: the body keeps no momentum into the obstacle, and the commands start over.
    v_mps_ = w_radps_ = 0.0;
    body_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    body_->SetAngularVelocity(0.0f);
  }
}

}  // namespace navfeat::sim::robot
