#include "sim/gen/noise.h"

#include <algorithm>
#include <cmath>

namespace navfeat::sim::gen {
namespace {

using common::map::kFree;
using common::map::kOccupied;
using common::map::kUnknown;

class Noiser {
 public:
  Noiser(const std::vector<Vec2>& protect, double protect_m, common::map::OccupancyGrid* g,
         common::Rng& rng)
      : g_(*g), rng_(rng), guard_(static_cast<size_t>(g->width()) * g->height(), 0) {
    const int r = static_cast<int>(std::ceil(protect_m / g_.resolution_m()));
    for (const Vec2& p : protect) {
      const Eigen::Vector2i c = g_.WorldToCell(p);
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy <= r * r && g_.Contains(c.x() + dx, c.y() + dy)) {
            guard_[Index(c.x() + dx, c.y() + dy)] = 1;
          }
        }
      }
    }
  }

  void Run(double level) {
    Ragged(0.10 * level);
    for (int k = Count(level * rng_.Uniform(2, 8)); k > 0; --k) Doubled();
    for (int k = Count(level * rng_.Uniform(3, 12)); k > 0; --k) Gap();
    for (int k = Count(level * rng_.Uniform(2, 8)); k > 0; --k) UnknownPatch();
    for (int k = Count(level * rng_.Uniform(3, 12)); k > 0; --k) BeamFan();
    Speckle(0.0008 * level);
  }

 private:
  size_t Index(int ix, int iy) const { return static_cast<size_t>(iy) * g_.width() + ix; }
  bool Guarded(int ix, int iy) const { return guard_[Index(ix, iy)] != 0; }
  int Count(double x) { return static_cast<int>(std::floor(x + rng_.Uniform())); }
  int8_t V(int ix, int iy) const { return g_.ValueOr(ix, iy, kUnknown); }
  bool NextTo(int ix, int iy, int8_t v) const {
    return V(ix + 1, iy) == v || V(ix - 1, iy) == v || V(ix, iy + 1) == v || V(ix, iy - 1) == v;
  }
  // A random cell that is occupied and touches free space (a wall face), if found.
  bool RandomFace(int* fx, int* fy) {
    for (int tries = 0; tries < 5000; ++tries) {
      const int ix = static_cast<int>(rng_.UniformInt(g_.width()));
      const int iy = static_cast<int>(rng_.UniformInt(g_.height()));
      if (g_.at(ix, iy) == kOccupied && NextTo(ix, iy, kFree) && !Guarded(ix, iy)) {
        *fx = ix;
        *fy = iy;
        return true;
      }
    }
    return false;
  }

  void Ragged(double p) {
    const common::map::OccupancyGrid src = g_;
    for (int iy = 1; iy + 1 < g_.height(); ++iy) {
      for (int ix = 1; ix + 1 < g_.width(); ++ix) {
        if (Guarded(ix, iy) || !rng_.Bernoulli(p)) continue;
        const int8_t v = src.at(ix, iy);
        int occ = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) occ += src.at(ix + dx, iy + dy) == kOccupied;
        }
        // A bump on a face, or a bite out of a face backed by enough wall.
        const bool by_free = src.at(ix + 1, iy) == kFree || src.at(ix - 1, iy) == kFree ||
                             src.at(ix, iy + 1) == kFree || src.at(ix, iy - 1) == kFree;
        const bool by_occ = src.at(ix + 1, iy) == kOccupied || src.at(ix - 1, iy) == kOccupied ||
                            src.at(ix, iy + 1) == kOccupied || src.at(ix, iy - 1) == kOccupied;
        if (v == kFree && by_occ && occ >= 2) g_.at(ix, iy) = kOccupied;
        if (v == kOccupied && by_free && occ >= 5 && occ <= 6) g_.at(ix, iy) = kFree;
      }
    }
  }

  void Doubled() {
    int cx, cy;
    if (!RandomFace(&cx, &cy)) return;
    const int half = static_cast<int>(rng_.UniformInt(15, 50));
    int dx = 0, dy = 0;
    while (dx == 0 && dy == 0) {
      dx = static_cast<int>(rng_.UniformInt(-3, 3));
      dy = static_cast<int>(rng_.UniformInt(-3, 3));
    }
    const common::map::OccupancyGrid src = g_;
    for (int y = cy - half; y <= cy + half; ++y) {
      for (int x = cx - half; x <= cx + half; ++x) {
        if (!src.Contains(x, y) || src.at(x, y) != kOccupied) continue;
        const int tx = x + dx, ty = y + dy;
        if (g_.Contains(tx, ty) && g_.at(tx, ty) == kFree && !Guarded(tx, ty)) {
          g_.at(tx, ty) = kOccupied;
        }
      }
    }
  }

  void Gap() {
    int cx, cy;
    if (!RandomFace(&cx, &cy)) return;
    const int r = static_cast<int>(rng_.UniformInt(1, 2));
    for (int y = cy - r; y <= cy + r; ++y) {
      for (int x = cx - r; x <= cx + r; ++x) {
        if (g_.Contains(x, y) && g_.at(x, y) == kOccupied && !Guarded(x, y)) g_.at(x, y) = kUnknown;
      }
    }
  }

  void UnknownPatch() {
    for (int tries = 0; tries < 2000; ++tries) {
      const int cx = static_cast<int>(rng_.UniformInt(g_.width()));
      const int cy = static_cast<int>(rng_.UniformInt(g_.height()));
      if (g_.at(cx, cy) != kFree) continue;
      const double r = rng_.Uniform(0.2, 0.7) / g_.resolution_m();
      const int ri = static_cast<int>(r);
      for (int y = cy - ri; y <= cy + ri; ++y) {
        for (int x = cx - ri; x <= cx + ri; ++x) {
          const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
          if (d2 <= r * r && g_.Contains(x, y) && g_.at(x, y) == kFree && !Guarded(x, y)) {
            g_.at(x, y) = kUnknown;
          }
        }
      }
      return;
    }
  }

  // A fan of free rays from just outside an outer wall face into the unknown outside.
  void BeamFan() {
    for (int tries = 0; tries < 20000; ++tries) {
      const int cx = static_cast<int>(rng_.UniformInt(g_.width()));
      const int cy = static_cast<int>(rng_.UniformInt(g_.height()));
      if (g_.at(cx, cy) != kUnknown || !NextTo(cx, cy, kOccupied)) continue;
      // Outward = away from the free space seen in a small window.
      Vec2 toward_free(0, 0);
      int unknown = 0;
      for (int y = cy - 8; y <= cy + 8; ++y) {
        for (int x = cx - 8; x <= cx + 8; ++x) {
          if (V(x, y) == kFree) toward_free += Vec2(x - cx, y - cy);
          unknown += V(x, y) == kUnknown;
        }
      }
      // Outside the building most of the window is unknown (not so in furniture).
      if (toward_free.norm() < 1e-9 || unknown < 100) continue;
      const Vec2 out = -toward_free.normalized();
      const double base = std::atan2(out.y(), out.x());
      const double spread = rng_.Uniform(10, 60) * M_PI / 180;
      const int rays = static_cast<int>(rng_.UniformInt(5, 25));
      for (int k = 0; k < rays; ++k) {
        const double a = base + rng_.Uniform(-spread / 2, spread / 2);
        const double len = rng_.Uniform(1, 8) / g_.resolution_m();
        int lx = cx, ly = cy;
        for (double s = 0; s < len; s += 0.5) {
          const int x = static_cast<int>(std::floor(cx + 0.5 + s * std::cos(a)));
          const int y = static_cast<int>(std::floor(cy + 0.5 + s * std::sin(a)));
          if (!g_.Contains(x, y) || g_.at(x, y) == kOccupied) break;
          if (g_.at(x, y) == kUnknown) g_.at(x, y) = kFree;
          lx = x;
          ly = y;
        }
        if (rng_.Bernoulli(0.4)) g_.at(lx, ly) = kOccupied;
      }
      return;
    }
  }

  void Speckle(double density) {
    const int n = static_cast<int>(density * g_.width() * g_.height() * 0.3);
    for (int k = 0; k < n; ++k) {
      const int x = static_cast<int>(rng_.UniformInt(g_.width()));
      const int y = static_cast<int>(rng_.UniformInt(g_.height()));
      if (g_.at(x, y) == kFree && !Guarded(x, y)) g_.at(x, y) = kOccupied;
    }
  }

  common::map::OccupancyGrid& g_;
  common::Rng& rng_;
  std::vector<uint8_t> guard_;
};

}  // namespace

void AddImperfections(double level, const std::vector<Vec2>& protect_world_m, double protect_m,
                      common::map::OccupancyGrid* grid, common::Rng& rng) {
  if (level <= 0) return;
  Noiser(protect_world_m, protect_m, grid, rng).Run(level);
}

}  // namespace navfeat::sim::gen
