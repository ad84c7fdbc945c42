#include "sim/gen/writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"

namespace navfeat::sim::gen {
namespace {

namespace fs = std::filesystem;

std::string Tmp(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("gen_writer_" + name);
  fs::remove_all(p);
  return p.string();
}

TEST(WriteGeneratedTest, WritesMapAndLabelsWithARelativeMapPath) {
  GenOptions o;
  o.seed = 3;
  o.size_m = Vec2(24, 20);
  const GeneratedMap g = Generate(o);
  const std::string root = Tmp("rel");
  const WrittenFiles f = WriteGenerated(g, "m", root + "/maps", root + "/labels");
  EXPECT_EQ(f.labels_yaml, root + "/labels/m.yaml");
  const common::map::MapLabels l = common::map::LoadLabels(f.labels_yaml);
  EXPECT_EQ(l.map, "../maps/m.yaml");
  EXPECT_EQ(l.features.size(), g.labels.features.size());
  EXPECT_TRUE(common::map::LoadMap(f.map_yaml) == g.grid);
  // Without a labels folder the labels go beside the map.
  const WrittenFiles f2 = WriteGenerated(g, "m", root + "/flat", "");
  EXPECT_EQ(common::map::LoadLabels(f2.labels_yaml).map, "m.yaml");
}

TEST(DefaultMapsTest, SplitLikeThePaper) {
  int train = 0, test = 0, regions = 0;
  for (const DefaultMap& m : DefaultMaps()) {
    train += m.options.split == SplitMode::kTrain;
    test += m.options.split == SplitMode::kTest;
    regions += m.options.split == SplitMode::kRegions;
  }
  EXPECT_EQ(train, 2);
  EXPECT_EQ(test, 1);
  EXPECT_EQ(regions, 5);
}

// The committed maps/ and labels/ are exactly what scripts/make-default-maps makes.
TEST(DefaultMapsTest, CommittedFilesEqualAFreshRegeneration) {
  const fs::path src(NAVFEAT_SOURCE_DIR);
  const std::string root = Tmp("defaults");
  int counts[3] = {0, 0, 0};
  for (const DefaultMap& m : DefaultMaps()) {
    SCOPED_TRACE(m.name);
    const GeneratedMap g = Generate(m.options);
    for (const common::map::Feature& f : g.labels.features) ++counts[static_cast<int>(f.cls)];
    WriteGenerated(g, m.name, root + "/maps", root + "/labels");
    for (const std::string& rel :
         {"maps/" + m.name + ".yaml", "maps/" + m.name + ".pgm", "labels/" + m.name + ".yaml"}) {
      ASSERT_TRUE(fs::exists(src / rel)) << rel << " not committed: run scripts/make-default-maps";
      EXPECT_TRUE(common::ReadFile((src / rel).string()) == common::ReadFile(root + "/" + rel))
          << rel << " differs from a fresh regeneration: run scripts/make-default-maps";
    }
  }
  // At least the paper's 232 closed-room, 121 open-room and 95 corridor labels.
  EXPECT_GE(counts[0], 232);
  EXPECT_GE(counts[1], 121);
  EXPECT_GE(counts[2], 95);
}

}  // namespace
}  // namespace navfeat::sim::gen
