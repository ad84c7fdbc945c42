// LoadMap / SaveMap against OpenCV's own PGM decode / encode of the same image (the peer:
// the part of the work any loader must do). Map: 1200 x 1000 cells, trinary, rooms-like.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/map/map_io.h"

namespace navfeat::common::map {
namespace {

std::string Dir() {
  static const std::string dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("map_io_benchmark_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

OccupancyGrid MakeGrid() {
  OccupancyGrid g(1200, 1000, MapInfo{}, kFree);
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      if (ix % 80 == 0 || iy % 60 == 0) g.at(ix, iy) = kOccupied;
      if (iy > 900) g.at(ix, iy) = kUnknown;
    }
  }
  return g;
}

const std::string& SavedYaml() {
  static const std::string path = [] {
    const std::string p = Dir() + "/m.yaml";
    SaveMap(MakeGrid(), p);
    return p;
  }();
  return path;
}

void BM_LoadMap(benchmark::State& state) {
  const std::string& yaml = SavedYaml();
  for (auto _ : state) benchmark::DoNotOptimize(LoadMap(yaml));
}
BENCHMARK(BM_LoadMap)->Unit(benchmark::kMillisecond);

void BM_PeerOpenCvImread(benchmark::State& state) {
  const std::string pgm = Dir() + "/m.pgm";
  SavedYaml();
  for (auto _ : state) benchmark::DoNotOptimize(cv::imread(pgm, cv::IMREAD_UNCHANGED));
}
BENCHMARK(BM_PeerOpenCvImread)->Unit(benchmark::kMillisecond);

void BM_SaveMap(benchmark::State& state) {
  const OccupancyGrid g = MakeGrid();
  for (auto _ : state) SaveMap(g, Dir() + "/s.yaml");
}
BENCHMARK(BM_SaveMap)->Unit(benchmark::kMillisecond);

void BM_PeerOpenCvImwrite(benchmark::State& state) {
  const cv::Mat img = cv::imread(Dir() + "/m.pgm", cv::IMREAD_UNCHANGED);
  for (auto _ : state) cv::imwrite(Dir() + "/w.pgm", img);
}
BENCHMARK(BM_PeerOpenCvImwrite)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace navfeat::common::map

BENCHMARK_MAIN();
