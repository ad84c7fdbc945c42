// Ray-casting throughput, one thread: navfeat's exact caster (sim/world/raycast.h) against
// range_libc's ray marching (RM), re-implemented here as the same-run peer, on
// range_libc's basement map (/work/shared/reference/maps, PNG read directly, dark =
// occupied, grey = free as range_libc has it, max range 500 px) and on a large real map
// (tsc_office_real/tsc_1701.yaml, unknown = hit in both casters, max range 20 m = 400 px).
//
// RM (range_libc RayMarching::calc_range, float math): step along the ray by the
// Euclidean distance transform at the current cell (times 0.999, at least one cell)
// until the distance is 0 (an occupied cell), then report the distance to that cell's
// corner. Not exact: ANCHORS.md counts beams more than 2 px off the exact range.
//
// Poses: 2000 random "interior" poses (in cells the map marks as surely free: white)
// and, range_libc-style, 2000 poses anywhere not occupied (mostly grey = open space).
// Random rays: 200,000 (pose, heading) pairs from the interior poses. Scans: 541 beams
// over 270°. Counters: rays/s (items) and, once per map, the RM error figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/map/map_io.h"
#include "common/random.h"
#include "sim/world/raycast.h"

namespace navfeat::sim::world {
namespace {

struct Query {
  float x, y, yaw;  // cells, radians in grid axes
};

// range_libc's RayMarching over a Euclidean distance transform (cells).
class RayMarching {
 public:
  RayMarching(const std::vector<uint8_t>& occupied, int w, int h, float max_range)
      : w_(w), h_(h), max_range_(max_range), dist_(Edt(occupied, w, h)) {}

  float CalcRange(float x, float y, float heading) const {
    const float dx = cosf(heading), dy = sinf(heading);
    float t = 0.0f;
    while (t < max_range_) {
      const int px = static_cast<int>(x + dx * t), py = static_cast<int>(y + dy * t);
      if (px >= w_ || px < 0 || py < 0 || py >= h_) return max_range_;
      const float d = dist_[size_t(py) * w_ + px];
      if (d <= 0.0f) {
        const float xd = px - x, yd = py - y;
        return sqrtf(xd * xd + yd * yd);
      }
      t += std::max(d * 0.999f, 1.0f);
    }
    return max_range_;
  }

 private:
  // Exact squared EDT (Felzenszwalb–Huttenlocher), square-rooted.
  static std::vector<float> Edt(const std::vector<uint8_t>& occ, int w, int h) {
    const double inf = 1e20;
    std::vector<double> f(size_t(w) * h);
    for (size_t i = 0; i < f.size(); ++i) f[i] = occ[i] ? 0.0 : inf;
    const int n = std::max(w, h);
    std::vector<double> in(n), out(n), z(n + 1);
    std::vector<int> v(n);
    auto pass = [&](int len) {
      int k = 0;
      v[0] = 0;
      z[0] = -inf;
      z[1] = inf;
      for (int q = 1; q < len; ++q) {
        double s =
            ((in[q] + double(q) * q) - (in[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
        while (s <= z[k]) {
          --k;
          s = ((in[q] + double(q) * q) - (in[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = inf;
      }
      k = 0;
      for (int q = 0; q < len; ++q) {
        while (z[k + 1] < q) ++k;
        out[q] = double(q - v[k]) * (q - v[k]) + in[v[k]];
      }
    };
    for (int x = 0; x < w; ++x) {
      for (int y = 0; y < h; ++y) in[y] = f[size_t(y) * w + x];
      pass(h);
      for (int y = 0; y < h; ++y) f[size_t(y) * w + x] = out[y];
    }
    std::vector<float> d(f.size());
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) in[x] = f[size_t(y) * w + x];
      pass(w);
      for (int x = 0; x < w; ++x) d[size_t(y) * w + x] = static_cast<float>(std::sqrt(out[x]));
    }
    return d;
  }

  int w_, h_;
  float max_range_;
  std::vector<float> dist_;
};

struct MapCase {
  std::string name;
  common::map::OccupancyGrid grid;
  RayCaster caster;
  RayMarching* rm = nullptr;
  double max_range_cells = 0;
  std::vector<Query> interior, anywhere, rays;
};

constexpr int kBeams = 541;
constexpr double kFov = 1.5 * M_PI;

void Sample(MapCase& m, const std::vector<uint8_t>& occupied, const std::vector<uint8_t>& white) {
  common::Rng rng(2026);
  const int w = m.grid.width(), h = m.grid.height();
  while (m.interior.size() < 2000 || m.anywhere.size() < 2000) {
    const int x = int(rng.UniformInt(uint64_t(w))), y = int(rng.UniformInt(uint64_t(h)));
    const float yaw = float(rng.Uniform(-M_PI, M_PI));
    const size_t i = size_t(y) * w + x;
    const Query q{float(x + 0.5), float(y + 0.5), yaw};
    if (white[i] && m.interior.size() < 2000) m.interior.push_back(q);
    if (!occupied[i] && m.anywhere.size() < 2000) m.anywhere.push_back(q);
  }
  for (int k = 0; k < 200000; ++k) {
    Query q = m.interior[rng.UniformInt(uint64_t(m.interior.size()))];
    q.yaw = float(rng.Uniform(-M_PI, M_PI));
    m.rays.push_back(q);
  }
}

void Finish(MapCase& m, std::vector<uint8_t> occupied, const std::vector<uint8_t>& white) {
  m.rm = new RayMarching(occupied, m.grid.width(), m.grid.height(), float(m.max_range_cells));
  Sample(m, occupied, white);
}

MapCase* Basement() {
  static MapCase* m = [] {
    const std::string path =
        std::string(NAVFEAT_SHARED_DIR) + "/reference/maps/basement_hallways_5cm.png";
    const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (img.empty()) return static_cast<MapCase*>(nullptr);
    auto* c = new MapCase;
    c->name = "basement";
    common::map::MapInfo info;
    info.resolution_m = 1.0;  // work in pixels, like range_libc
    c->grid = common::map::OccupancyGrid(img.cols, img.rows, info, common::map::kFree);
    std::vector<uint8_t> occ(size_t(img.cols) * img.rows), white(occ.size());
    for (int j = 0; j < img.rows; ++j) {
      for (int x = 0; x < img.cols; ++x) {
        const int iy = img.rows - 1 - j;  // images are stored top-down
        const uint8_t p = img.at<uint8_t>(j, x);
        const size_t i = size_t(iy) * img.cols + x;
        occ[i] = p < 128;
        white[i] = p > 250;
        if (occ[i]) c->grid.at(x, iy) = common::map::kOccupied;
      }
    }
    c->caster = RayCaster(c->grid, UnknownPolicy::kFree);  // leaving the map: max range
    c->max_range_cells = 500;
    Finish(*c, occ, white);
    return c;
  }();
  return m;
}

MapCase* Tsc() {
  static MapCase* m = [] {
    const std::string path =
        std::string(NAVFEAT_SHARED_DIR) + "/real-maps/tsc_office_real/tsc_1701.yaml";
    auto* c = new MapCase;
    try {
      c->grid = common::map::LoadMap(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skipping tsc: %s\n", e.what());
      return static_cast<MapCase*>(nullptr);
    }
    c->name = "tsc_office";
    c->grid.mutable_info().resolution_m = 1.0;  // pixels
    c->grid.mutable_info().origin = Eigen::Vector3d::Zero();
    const int w = c->grid.width(), h = c->grid.height();
    std::vector<uint8_t> occ(size_t(w) * h), white(occ.size());
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t i = size_t(y) * w + x;
        occ[i] = c->grid.IsOccupied(x, y) || c->grid.at(x, y) == common::map::kUnknown;
        white[i] = c->grid.IsFree(x, y);
      }
    }
    c->caster = RayCaster(c->grid, UnknownPolicy::kHit);
    c->max_range_cells = 400;
    Finish(*c, occ, white);
    return c;
  }();
  return m;
}

MapCase* Get(int which) { return which == 0 ? Basement() : Tsc(); }

// RM's error against the exact caster over the interior scans, printed once per map.
void ReportError(MapCase& m) {
  static bool done[2] = {false, false};
  const int k = &m == Basement() ? 0 : 1;
  if (done[k]) return;
  done[k] = true;
  long off2 = 0, total = 0, mismatch_plain = 0;
  double sum_abs = 0;
  std::vector<double> out(kBeams);
  for (const Query& q : m.interior) {
    m.caster.CastFan({q.x, q.y}, q.yaw - kFov / 2, kFov / (kBeams - 1), kBeams, m.max_range_cells,
                     out.data());
    for (int i = 0; i < kBeams; ++i) {
      const double a = q.yaw - kFov / 2 + i * (kFov / (kBeams - 1));
      const double rm = m.rm->CalcRange(q.x, q.y, float(a));
      const double plain =
          m.caster.CastGridPlain(q.x, q.y, std::cos(a), std::sin(a), m.max_range_cells);
      if (std::abs(plain - out[i]) > 1e-6) ++mismatch_plain;
      sum_abs += std::abs(rm - out[i]);
      off2 += std::abs(rm - out[i]) > 2.0;
      ++total;
    }
  }
  std::fprintf(stderr,
               "%s: RM beams > 2 px off the exact range: %.2f %% (mean |error| %.3f px); "
               "fast vs plain DDA mismatches: %ld of %ld\n",
               m.name.c_str(), 100.0 * off2 / total, sum_abs / total, mismatch_plain, total);
}

void BM_RandomRays_Exact(benchmark::State& state) {
  MapCase* m = Get(int(state.range(0)));
  if (!m) return state.SkipWithError("map absent");
  double sink = 0;
  for (auto _ : state) {
    for (const Query& q : m->rays) {
      sink += m->caster.CastGrid(q.x, q.y, std::cos(double(q.yaw)), std::sin(double(q.yaw)),
                                 m->max_range_cells);
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * m->rays.size());
  state.SetLabel(m->name);
}

void BM_RandomRays_PlainDda(benchmark::State& state) {
  MapCase* m = Get(int(state.range(0)));
  if (!m) return state.SkipWithError("map absent");
  double sink = 0;
  for (auto _ : state) {
    for (const Query& q : m->rays) {
      sink += m->caster.CastGridPlain(q.x, q.y, std::cos(double(q.yaw)), std::sin(double(q.yaw)),
                                      m->max_range_cells);
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * m->rays.size());
  state.SetLabel(m->name);
}

void BM_RandomRays_RM(benchmark::State& state) {
  MapCase* m = Get(int(state.range(0)));
  if (!m) return state.SkipWithError("map absent");
  float sink = 0;
  for (auto _ : state) {
    for (const Query& q : m->rays) sink += m->rm->CalcRange(q.x, q.y, q.yaw);
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * m->rays.size());
  state.SetLabel(m->name);
}

const std::vector<Query>& Poses(const MapCase& m, int64_t set) {
  return set == 0 ? m.interior : m.anywhere;
}

void BM_Scans_Exact(benchmark::State& state) {
  MapCase* m = Get(int(state.range(0)));
  if (!m) return state.SkipWithError("map absent");
  ReportError(*m);
  const auto& poses = Poses(*m, state.range(1));
  std::vector<double> out(kBeams);
  double sink = 0;
  for (auto _ : state) {
    for (const Query& q : poses) {
      m->caster.CastFan({q.x, q.y}, q.yaw - kFov / 2, kFov / (kBeams - 1), kBeams,
                        m->max_range_cells, out.data());
      sink += out[kBeams / 2];
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * poses.size() * kBeams);
  state.SetLabel(m->name + (state.range(1) == 0 ? " interior" : " anywhere"));
}

void BM_Scans_RM(benchmark::State& state) {
  MapCase* m = Get(int(state.range(0)));
  if (!m) return state.SkipWithError("map absent");
  const auto& poses = Poses(*m, state.range(1));
  const float inc = float(kFov / (kBeams - 1));
  float sink = 0;
  for (auto _ : state) {
    for (const Query& q : poses) {
      for (int i = 0; i < kBeams; ++i) {
        sink += m->rm->CalcRange(q.x, q.y, q.yaw - float(kFov / 2) + i * inc);
      }
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * poses.size() * kBeams);
  state.SetLabel(m->name + (state.range(1) == 0 ? " interior" : " anywhere"));
}

// Args: {map: 0 basement, 1 tsc}, {poses: 0 interior, 1 anywhere}.
BENCHMARK(BM_RandomRays_Exact)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomRays_PlainDda)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomRays_RM)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scans_Exact)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scans_RM)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace navfeat::sim::world

BENCHMARK_MAIN();
