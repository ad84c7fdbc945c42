#include "dataset/presets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/labels.h"
#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

namespace fs = std::filesystem;

TEST(PresetsTest, PresetOptions) {
  GenerateOptions base;
  base.out_dir = "/tmp/x";
  base.seed = 9;
  base.runs_per_map = 77;  // a preset sets its own
  const GenerateOptions demo = PresetOptions("demo", base);
  EXPECT_EQ(demo.labels_dir, "labels");
  EXPECT_EQ(demo.runs_per_map, 1);
  EXPECT_EQ(demo.max_frames_per_run, 20);
  EXPECT_EQ(demo.val_maps, 0);
  EXPECT_EQ(demo.out_dir, "/tmp/x");
  EXPECT_EQ(demo.seed, 9u);
  const GenerateOptions paper = PresetOptions("paper", base);
  EXPECT_EQ(paper.runs_per_map, kPaperRuns);
  EXPECT_EQ(paper.max_frames_per_run, 0);  // whole trajectories
  const GenerateOptions val = PresetOptions("paper-val", base);
  EXPECT_EQ(val.val_maps, kPaperValMaps);
  EXPECT_TRUE(val.labels_dir.empty());
  EXPECT_EQ(LabelsDir(val), "/tmp/x/val-maps/labels");
  EXPECT_EQ(PresetOptions("demo-val", base).val_map_size, "36x30");
  EXPECT_THROW(PresetOptions("huge", base), common::Error);
  EXPECT_EQ(PresetNames().size(), 4u);
}

TEST(PresetsTest, ParseSize) {
  EXPECT_EQ(ParseSize("50x40"), (std::pair<double, double>{50, 40}));
  EXPECT_EQ(ParseSize("36.5x30"), (std::pair<double, double>{36.5, 30}));
  EXPECT_THROW(ParseSize("50"), common::Error);
  EXPECT_THROW(ParseSize("50x40x3"), common::Error);
  EXPECT_THROW(ParseSize("-5x40"), common::Error);
}

TEST(PresetsTest, ValidationMapsAreWhollyValAndReproducible) {
  testing::TempDir dir;
  GenerateOptions o;
  o.out_dir = dir.path();
  o.val_maps = 1;
  o.val_map_seed = 4321;
  o.val_map_size = "30x24";
  const std::string labels_dir = WriteValidationMaps(o);
  EXPECT_EQ(labels_dir, dir.path() + "/val-maps/labels");
  const std::string labels_file = labels_dir + "/val_4321.yaml";
  const common::map::MapLabels labels = common::map::LoadLabels(labels_file);
  EXPECT_EQ(labels.whole_map, Split::kVal);
  EXPECT_TRUE(labels.regions.empty());
  EXPECT_GT(labels.features.size(), 3u);
  EXPECT_TRUE(fs::exists(dir.path() + "/val-maps/maps/val_4321.pgm"));
  const std::string bytes = common::ReadFile(labels_file);
  const std::string pgm = common::ReadFile(dir.path() + "/val-maps/maps/val_4321.pgm");
  WriteValidationMaps(o);
  EXPECT_TRUE(common::ReadFile(labels_file) == bytes);
  EXPECT_TRUE(common::ReadFile(dir.path() + "/val-maps/maps/val_4321.pgm") == pgm);
  // Its frames are validation frames.
  o.max_frames_per_run = 3;
  const std::vector<RunJob> jobs = ListJobs(o);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].name, "val_4321");
  const std::vector<Frame> frames = GenerateRun(jobs[0], o);
  ASSERT_EQ(frames.size(), 3u);
  for (const Frame& f : frames) EXPECT_EQ(f.split, Split::kVal);
}

}  // namespace
}  // namespace navfeat::dataset
