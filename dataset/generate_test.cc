#include "dataset/generate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/map_io.h"
#include "dataset/manifest.h"
#include "dataset/shard.h"
#include "dataset/test_frames.h"
#include "sim/run/test_building.h"

namespace navfeat::dataset {
namespace {

namespace fs = std::filesystem;

// The sim/run test building (corridor x in [1, 21] m, one door at x = 10) with split
// regions: x < 11 m train, else test.
GenerateOptions SmallBuilding(const testing::TempDir& dir) {
  const fs::path maps = fs::path(dir.path()) / "maps";
  fs::create_directories(maps);
  common::map::SaveMap(sim::run::TestBuildingGrid(), (maps / "building.yaml").string());
  common::map::MapLabels labels = sim::run::TestBuildingLabels("../maps/building.yaml");
  labels.regions.push_back({Split::kTrain, {{0, 0}, {11, 0}, {11, 8}, {0, 8}}});
  labels.regions.push_back({Split::kTest, {{11, 0}, {23, 0}, {23, 8}, {11, 8}}});
  fs::create_directories(fs::path(dir.path()) / "labels");
  common::map::SaveLabels(labels, dir.path() + "/labels/building.yaml");
  GenerateOptions o;
  o.labels_dir = dir.path() + "/labels";
  o.out_dir = dir.path() + "/data";
  o.seed = 3;
  o.runs_per_map = 2;
  o.max_frames_per_run = 12;
  return o;
}

TEST(GenerateTest, RecordsFramesWithSplitsAndLabels) {
  testing::TempDir dir;
  const GenerateOptions o = SmallBuilding(dir);
  const std::vector<RunJob> jobs = ListJobs(o);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].shard, "building-run1.nvfd");
  const std::vector<Frame> frames = GenerateRun(jobs[0], o);
  ASSERT_EQ(frames.size(), 12u);
  const common::map::MapLabels labels = common::map::LoadLabels(jobs[0].labels_path);
  for (const Frame& f : frames) {
    EXPECT_EQ(f.map, "building");
    EXPECT_EQ(f.split, labels.SplitAt(f.true_pose.head<2>()));
    EXPECT_EQ(f.gmap.height_px, 320);
    EXPECT_EQ(f.scan.ranges_m.size(), 541u);
    // The one door is labelled relative to the true pose whenever it is within 8 m.
    const Eigen::Vector2d door = WorldToRobot(f.true_pose, {10.0, 3.1});
    const bool inside = std::abs(door.x()) < 8 && std::abs(door.y()) < 8;
    ASSERT_EQ(f.features.size(), inside ? 1u : 0u);
    if (inside) {
      EXPECT_LT((f.features[0].position_m - door).norm(), 1e-9);
    }
  }
  // The SLAM map has been updated: occupied cells in the last local map.
  EXPECT_GT(std::count(frames.back().gmap.cells.begin(), frames.back().gmap.cells.end(), 100), 100);
}

// The share of the scan's hits that land on an occupied GMap cell (>= 50, within one pixel):
// the local map around the estimated pose lines up with the scan taken at the true pose.
double HitsOnOccupied(const Frame& f) {
  int hits = 0, on = 0;
  const LocalMap& m = f.gmap;
  for (size_t i = 0; i < f.scan.ranges_m.size(); ++i) {
    const float r = f.scan.ranges_m[i];
    if (!std::isfinite(r) || r >= f.scan.range_max_m || r < f.scan.range_min_m) continue;
    const double th = f.scan.sensor_pose.z() + f.scan.angles_rad[i];
    const Eigen::Vector2d p = f.scan.sensor_pose.head<2>() + r * Eigen::Vector2d(cos(th), sin(th));
    const Eigen::Vector2d uv = RobotToImage(p, m.height_px, m.width_px, m.resolution_m);
    const int c = static_cast<int>(std::floor(uv.x())), row = static_cast<int>(std::floor(uv.y()));
    if (c < 1 || row < 1 || c >= m.width_px - 1 || row >= m.height_px - 1) continue;
    ++hits;
    bool occupied = false;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) occupied |= m.at(row + dr, c + dc) >= 50;
    }
    on += occupied;
  }
  return hits ? static_cast<double>(on) / hits : 0.0;
}

TEST(GenerateTest, GmapLinesUpWithTheLaser) {
  testing::TempDir dir;
  const GenerateOptions o = SmallBuilding(dir);
  const std::vector<Frame> frames = GenerateRun(ListJobs(o)[1], o);
  ASSERT_EQ(frames.size(), 12u);
  for (size_t k = 1; k < frames.size(); ++k) {
    EXPECT_GT(HitsOnOccupied(frames[k]), 0.9) << "frame " << k;
    // A mirrored or rotated map would not: the check can fail.
    Frame mirrored = frames[k];
    for (int r = 0; r < mirrored.gmap.height_px; ++r) {
      std::reverse(mirrored.gmap.cells.begin() + r * mirrored.gmap.width_px,
                   mirrored.gmap.cells.begin() + (r + 1) * mirrored.gmap.width_px);
    }
    EXPECT_LT(HitsOnOccupied(mirrored), 0.6) << "frame " << k;
  }
}

// Every file of a dataset folder, name -> bytes.
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    out[e.path().filename().string()] = common::ReadFile(e.path().string());
  }
  return out;
}

// The same file names with the same bytes (names the first differing file, not its bytes).
void ExpectSameFiles(const std::map<std::string, std::string>& a,
                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : a) names_a.push_back(name);
  for (const auto& [name, bytes] : b) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, bytes] : a) EXPECT_TRUE(bytes == b.at(name)) << name << " differs";
}

TEST(GenerateTest, SameBytesWhateverTheThreadCount) {
  testing::TempDir dir;
  GenerateOptions o = SmallBuilding(dir);
  o.runs_per_map = 3;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  o.out_dir = dir.path() + "/one";
  Generate(o);
  omp_set_num_threads(3);
  o.out_dir = dir.path() + "/three";
  Generate(o);
  omp_set_num_threads(threads);
  const auto one = Files(dir.path() + "/one"), three = Files(dir.path() + "/three");
  ASSERT_EQ(one.size(), 5u);  // 3 shards, manifest, generation record
  ExpectSameFiles(one, three);
  // The runs differ from each other (their own random streams: doors, noise).
  EXPECT_TRUE(one.at("building-run0.nvfd") != one.at("building-run1.nvfd"));
}

TEST(GenerateTest, InterruptedGenerationResumesWithTheSameBytes) {
  testing::TempDir dir;
  const GenerateOptions o = SmallBuilding(dir);
  const GenerateSummary first = Generate(o);
  EXPECT_EQ(first.runs, 2u);
  EXPECT_EQ(first.frames, 24u);
  const auto complete = Files(o.out_dir);
  // As if killed while writing run 1: its shard not renamed yet, no manifest.
  fs::remove(o.out_dir + "/building-run1.nvfd");
  fs::remove(o.out_dir + "/manifest.json");
  common::WriteFileAtomically(o.out_dir + "/building-run1.nvfd.tmp.4242", "half a shard");
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const GenerateSummary second = Generate(o);
  omp_set_num_threads(threads);
  EXPECT_EQ(second.resumed, 1u);
  EXPECT_EQ(second.frames, 24u);
  ExpectSameFiles(Files(o.out_dir), complete);  // the temporary file is gone too
  EXPECT_EQ(Dataset(o.out_dir).size(), 24u);
}

TEST(GenerateTest, ResumingWithOtherOptionsIsRefused) {
  testing::TempDir dir;
  GenerateOptions o = SmallBuilding(dir);
  o.runs_per_map = 1;
  o.max_frames_per_run = 3;
  Generate(o);
  o.seed = 4;
  try {
    Generate(o);
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("generation.json"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("seed"));
  }
  o.seed = 3;
  EXPECT_EQ(Generate(o).resumed, 1u);  // the original options still resume
}

TEST(GenerateTest, EveryFailedRunIsNamedAndTheOthersAreKept) {
  testing::TempDir dir;
  const GenerateOptions o = SmallBuilding(dir);
  // A second building that is solid wall: nowhere to drive, so both of its runs fail.
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::SaveMap(common::map::OccupancyGrid(220, 80, info, common::map::kOccupied),
                       dir.path() + "/maps/solid.yaml");
  common::map::SaveLabels(sim::run::TestBuildingLabels("../maps/solid.yaml"),
                          dir.path() + "/labels/broken.yaml");
  try {
    Generate(o);
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, ::testing::HasSubstr("2 of 4 runs failed"));
    EXPECT_THAT(what, ::testing::HasSubstr("broken-run0.nvfd"));
    EXPECT_THAT(what, ::testing::HasSubstr("broken-run1.nvfd"));
    EXPECT_THAT(what, ::testing::HasSubstr("labels/broken.yaml"));
  }
  EXPECT_TRUE(fs::exists(o.out_dir + "/building-run0.nvfd"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/building-run1.nvfd"));
  EXPECT_FALSE(fs::exists(o.out_dir + "/manifest.json"));

  // --keep-going: the manifest holds the complete runs and names the failed ones.
  GenerateOptions k = o;
  k.keep_going = true;
  const GenerateSummary s = Generate(k);
  ASSERT_EQ(s.failed.size(), 2u);
  EXPECT_EQ(s.failed[0].shard, "broken-run0.nvfd");
  EXPECT_EQ(s.failed[1].shard, "broken-run1.nvfd");
  EXPECT_EQ(s.resumed, 2u);
  const Dataset data(o.out_dir);
  EXPECT_EQ(data.num_shards(), 2u);
  EXPECT_EQ(data.size(), s.frames);
  const std::string manifest = common::ReadFile(o.out_dir + "/manifest.json");
  EXPECT_THAT(manifest, ::testing::HasSubstr("\"failed_runs\""));
  EXPECT_THAT(manifest, ::testing::HasSubstr("broken-run1.nvfd"));
}

TEST(GenerateTest, ProgressReachesTheEnd) {
  testing::TempDir dir;
  GenerateOptions o = SmallBuilding(dir);
  std::vector<GenerateProgress> seen;
  Generate(o, [&](const GenerateProgress& p) { seen.push_back(p); });
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.back().runs_done, 2u);
  EXPECT_EQ(seen.back().frames, 24u);
  EXPECT_EQ(seen.back().new_frames, 24u);
  EXPECT_DOUBLE_EQ(seen.back().work_done, 2.0);
  EXPECT_DOUBLE_EQ(seen.back().work_total, 2.0);
  for (size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k].work_done, seen[k - 1].work_done);
}

}  // namespace
}  // namespace navfeat::dataset
