#include "dataset/generate.h"

#include <gtest/gtest.h>

#include "dataset/manifest.h"
#include "dataset/shard.h"
#include "dataset/test_frames.h"
#include "sim/common/atomic_file.h"
#include "sim/map/map_io.h"
#include "sim/run/test_building.h"

namespace navfeat::dataset {
namespace {

namespace fs = std::filesystem;

// The sim/run test building (corridor x in [1, 21] m, one door at x = 10) with split
// regions: x < 11 m train, else test.
GenerateOptions SmallBuilding(const testing::TempDir& dir) {
  const fs::path maps = fs::path(dir.path()) / "maps";
  fs::create_directories(maps);
  sim::map::SaveMap(sim::run::TestBuildingGrid(), (maps / "building.yaml").string());
  sim::map::MapLabels labels = sim::run::TestBuildingLabels("../maps/building.yaml");
  labels.regions.push_back({Split::kTrain, {{0, 0}, {11, 0}, {11, 8}, {0, 8}}});
  labels.regions.push_back({Split::kTest, {{11, 0}, {23, 0}, {23, 8}, {11, 8}}});
  fs::create_directories(fs::path(dir.path()) / "labels");
  sim::map::SaveLabels(labels, dir.path() + "/labels/building.yaml");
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
  const sim::map::MapLabels labels = sim::map::LoadLabels(jobs[0].labels_path);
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

TEST(GenerateTest, ResumeGivesTheSameBytes) {
  testing::TempDir dir;
  const GenerateOptions o = SmallBuilding(dir);
  const GenerateSummary first = Generate(o);
  EXPECT_EQ(first.runs, 2u);
  EXPECT_EQ(first.frames, 24u);
  const std::string run1 = sim::common::ReadFile(o.out_dir + "/building-run1.nvfd");
  const std::string manifest = sim::common::ReadFile(o.out_dir + "/manifest.json");
  fs::remove(o.out_dir + "/building-run1.nvfd");  // as if interrupted during run 1
  fs::remove(o.out_dir + "/manifest.json");
  const GenerateSummary second = Generate(o);
  EXPECT_EQ(second.resumed, 1u);
  EXPECT_EQ(sim::common::ReadFile(o.out_dir + "/building-run1.nvfd"), run1);
  EXPECT_EQ(sim::common::ReadFile(o.out_dir + "/manifest.json"), manifest);
  EXPECT_EQ(Dataset(o.out_dir).size(), 24u);
}

}  // namespace
}  // namespace navfeat::dataset
