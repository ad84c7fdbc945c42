// How many times faster than real time the simulator runs (one thread): whole runs on
// the test building, and frame stepping (LiDAR 541 beams + Box2D + controller) on a
// large real map from ../shared when present. The "x_realtime" counter is simulated
// seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "common/map/map_io.h"
#include "sim/run/simulator.h"
#include "sim/run/test_building.h"
#include "sim/run/trajectory.h"

namespace navfeat::sim::run {
namespace {

void BM_FullRunTestBuilding(benchmark::State& state) {
  const common::map::OccupancyGrid grid = TestBuildingGrid();
  const common::map::MapLabels labels = TestBuildingLabels("b.yaml");
  double sim_s = 0.0;
  int64_t frames = 0;
  for (auto _ : state) {
    world::World world(grid, labels, {}, 1);
    const plan::PlannedPath path = PlanTrajectory(world, "every-edge", {0.435}, "building");
    Simulator sim(std::move(world), path.points_m, path.start_yaw_rad, SimConfig{}, 1);
    Frame f;
    do {
      f = sim.Step();
    } while (!sim.done());
    sim_s += f.time_s;
    frames += f.index + 1;
  }
  state.counters["x_realtime"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullRunTestBuilding)->Unit(benchmark::kMillisecond)->UseRealTime();

// Steps 600 frames (one simulated minute) of the every-edge route on a real office map.
void BM_StepRealMap(benchmark::State& state) {
  const std::string path =
      std::string(NAVFEAT_SHARED_DIR) + "/real-maps/tsc_office_real/tsc_1701.yaml";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/real-maps/tsc_office_real is absent");
    return;
  }
  const common::map::OccupancyGrid grid = common::map::LoadMap(path);
  const world::World world(grid, {}, {}, 1);
  const plan::PlannedPath route = PlanTrajectory(world, "every-edge", {0.435}, path);
  double sim_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Simulator sim(world::World(grid, {}, {}, 1), route.points_m, route.start_yaw_rad, SimConfig{},
                  1);
    state.ResumeTiming();
    Frame f;
    for (int i = 0; i < 600 && !sim.done(); ++i) f = sim.Step();
    sim_s += f.time_s;
  }
  state.counters["x_realtime"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepRealMap)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace navfeat::sim::run

BENCHMARK_MAIN();
