#include "common/map/commands.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/map/label_check.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"

namespace navfeat::common::map {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("commands_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 10 x 10 cells of 0.1 m, all free but a wall row at iy = 5 with a gap at ix 2..8.
    MapInfo info;
    info.resolution_m = 0.1;
    OccupancyGrid g(10, 10, info, kFree);
    for (int ix = 0; ix < 10; ++ix) {
      if (ix < 2 || ix > 8) g.at(ix, 5) = kOccupied;
    }
    SaveMap(g, (dir_ / "m.yaml").string());
    MapLabels l;
    l.map = "m.yaml";
    l.whole_map = Split::kTrain;
    Feature d;
    d.id = "d1";
    d.cls = FeatureClass::kClosedRoom;
    d.door = Doorway{};
    d.door->jamb_a_m = {0.2, 0.55};
    d.door->jamb_b_m = {0.9, 0.55};
    d.position_m = {0.55, 0.55};
    l.features.push_back(d);
    labels_ = l;
    SaveLabels(l, (dir_ / "l.yaml").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `navfeat ARGS...`; returns the exit code as navfeat_main computes it.
  int Run(std::vector<std::string> args) {
    CLI::App app;
    app.require_subcommand(1);
    RegisterCommands(app);
    args.insert(args.begin(), "navfeat");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
      return e.get_exit_code();
    }
    return 0;
  }
  std::string P(const std::string& name) { return (dir_ / name).string(); }

  fs::path dir_;
  MapLabels labels_;
};

TEST_F(CommandsTest, CheckPassesWithOneOkLine) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(Run({"labels", "check", P("m.yaml"), P("l.yaml")}), 0);
  EXPECT_THAT(testing::internal::GetCapturedStdout(),
              HasSubstr("OK " + P("l.yaml") + " on " + P("m.yaml") +
                        ": 1 features (1 closed_room, 0 open_room, 0 corridor)"));
}

TEST_F(CommandsTest, CheckFailsNamingTheFeature) {
  labels_.features[0].door->jamb_b_m = {0.4, 0.55};  // 0.2 m wide
  labels_.features[0].position_m = {0.3, 0.55};
  SaveLabels(labels_, P("l.yaml"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(Run({"labels", "check", P("m.yaml"), P("l.yaml")}), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("feature 'd1' (closed_room): doorway width 0.20 m"));
  EXPECT_THAT(err, HasSubstr("labels check: 1 problem in"));
}

TEST_F(CommandsTest, CheckFailsOnAnotherMap) {
  fs::copy_file(P("m.yaml"), P("other.yaml"));
  testing::internal::CaptureStderr();
  EXPECT_EQ(Run({"labels", "check", P("other.yaml"), P("l.yaml")}), 1);
  EXPECT_THAT(testing::internal::GetCapturedStderr(), HasSubstr("key 'map': names"));
}

TEST_F(CommandsTest, StatsCountsPerSplitPerFileAndInTotal) {
  fs::create_directories(dir_ / "labels");
  SaveLabels(labels_, P("labels/a.yaml"));
  MapLabels b = labels_;
  b.whole_map.reset();
  b.regions.push_back({Split::kTest, {{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}}});
  Feature c;
  c.id = "c1";
  c.cls = FeatureClass::kCorridor;
  c.position_m = {0.5, 0.25};  // in the test region; d1 (y 0.55) is outside: no split
  b.features.push_back(c);
  SaveLabels(b, P("labels/b.yaml"));
  testing::internal::CaptureStdout();
  EXPECT_EQ(Run({"labels", "stats", P("labels")}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_THAT(out, testing::ContainsRegex("a.yaml +train +1 +0 +0 +1"));
  EXPECT_THAT(out, testing::ContainsRegex("b.yaml +train +0 +0 +0 +0\n +test +0 +0 +1 +1\n"
                                          " +none +1 +0 +0 +1"));
  EXPECT_THAT(out, testing::ContainsRegex("TOTAL \\(2 maps\\) +train +1 +0 +0 +1"));
  EXPECT_THAT(out, testing::ContainsRegex("all +2 +0 +1 +3"));
}

TEST_F(CommandsTest, RenderWritesPng) {
  EXPECT_EQ(Run({"map", "render", P("m.yaml"), "--labels", P("l.yaml"), "--out", P("r.png"),
                 "--scale", "4"}),
            0);
  EXPECT_TRUE(fs::exists(P("r.png")));
  EXPECT_NE(Run({"map", "render", P("m.yaml"), "--out", P("r.png"), "--scale", "0"}), 0);
}

}  // namespace
}  // namespace navfeat::common::map

namespace navfeat::common::map {
namespace {

using ::testing::HasSubstr;

// The documented example (docs/labels.md): a T-junction with a door, checked and counted.
TEST(CommandsExampleTest, TJunctionExampleChecksAndCounts) {
  CLI::App app;
  RegisterCommands(app);
  const std::string dir = std::string(NAVFEAT_SOURCE_DIR) + "/common/map/testdata/";
  std::vector<std::string> args = {"navfeat", "labels", "check", dir + "t_junction.yaml",
                                   dir + "t_junction_labels.yaml"};
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  EXPECT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data()));
  EXPECT_THAT(testing::internal::GetCapturedStdout(),
              HasSubstr("4 features (0 closed_room, 1 open_room, 3 corridor), 1 split regions"));
  const MapLabels l = LoadLabels(dir + "t_junction_labels.yaml");
  const LabelCounts c = CountLabels(l);
  EXPECT_EQ(c[static_cast<int>(Split::kTest)][static_cast<int>(FeatureClass::kOpenRoom)], 1);
  EXPECT_EQ(c[static_cast<int>(Split::kTrain)][static_cast<int>(FeatureClass::kCorridor)], 3);
}

}  // namespace
}  // namespace navfeat::common::map
