#include "infer/eval/detect_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "infer/tracker.h"
#include "nn/network.h"
#include "nn/weights_file.h"
#include "sim/run/test_building.h"

namespace navfeat::infer::eval {
namespace {

namespace fs = std::filesystem;

// `navfeat detect ARGS...` as the executable parses it.
void Detect(std::vector<std::string> args) {
  CLI::App app("navfeat");
  app.require_subcommand(1);
  RegisterDetectCommand(app);
  args.insert(args.begin(), "detect");
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse order
  app.parse(args);
}

class DetectCommandTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("navfeat_detect_command_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    // sim/run's test building: a 22 x 8 m corridor with a room (0.1 m cells), its labels.
    map_ = sim::run::WriteTestBuilding(dir_ / "maps");
    labels_ = (dir_ / "maps/labels.yaml").string();
    nn::Network net(nn::NetworkConfig::Tiny(1));
    net.Init(5);
    nn::SaveWeights(path("map.nvw"), net, nn::ModelKind::kMap);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Read(const std::string& name) const { return common::ReadFile(path(name)); }
  // The error of a detect command, "no error" if none.
  std::string ErrorOf(const std::vector<std::string>& args) {
    try {
      Detect(args);
    } catch (const common::Error& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  std::string map_, labels_;
};

TEST_F(DetectCommandTest, WritesTheFeatureMapALabelsDraftAndThePicture) {
  // At threshold 0 every output cell detects something: features are sure to exist.
  Detect({map_, "--weights", path("map.nvw"), "--threshold", "0", "--labels", labels_, "--out",
          path("out"), "--quiet"});
  const nlohmann::json j = nlohmann::json::parse(Read("out/features.json"));
  EXPECT_EQ(j["frame"], "map");
  EXPECT_EQ(j["source"], map_);
  EXPECT_EQ(j["detector"], "network:map");
  EXPECT_FALSE(j.contains("sentences"));
  EXPECT_GT(j["stats"]["poses"].get<int>(), 20);
  EXPECT_EQ(j["stats"]["features"], j["features"].size());
  ASSERT_FALSE(j["features"].empty());
  for (const auto& f : j["features"]) {
    EXPECT_EQ(f["position_m"], f["position_world_m"]);  // the map is the world
    EXPECT_TRUE(f["final"].get<bool>());
  }
  EXPECT_EQ(j["detect"]["map_resolution_m"], 0.1);
  EXPECT_EQ(j["detect"]["gmap_resolution_m"], 0.05);
  // navfeat run's tracker defaults.
  EXPECT_EQ(j["tracker"]["track_support"], TrackSupportName(TrackerOptions().support));
  EXPECT_EQ(j["tracker"]["track_link"], TrackLinkName(TrackerOptions().link));
  EXPECT_EQ(j["thresholds"]["corridor"], 0.0);
  // The score: one closed-room label, seen from the corridor.
  const auto& closed = j["score"]["closed_room"];
  EXPECT_EQ(closed["tp"].get<int>() + closed["fn"].get<int>(), 1);
  EXPECT_TRUE(j["score"]["open_room"].contains("f1"));
  // The labels draft loads, names this map from its folder, and has a feature per track.
  const common::map::MapLabels draft = common::map::LoadLabels(path("out/labels.yaml"));
  EXPECT_EQ(draft.map, "../maps/building.yaml");
  EXPECT_EQ(draft.features.size(), j["features"].size());
  EXPECT_EQ(Read("out/labels.yaml").rfind("# A DRAFT written by `navfeat detect", 0), 0u);
  const cv::Mat png = cv::imread(path("out/map.png"));
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 440 * 2);  // the map at 0.05 m, 2 px per cell
}

TEST_F(DetectCommandTest, SameBytesWhateverTheThreads) {
  const std::vector<std::string> common = {map_,    "--weights", path("map.nvw"), "--threshold",
                                           "0.2",   "--out",     path("out"),     "--labels",
                                           labels_, "--quiet"};
  std::vector<std::string> one = common, two = common;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  Detect(one);
  const std::string json = Read("out/features.json"), yaml = Read("out/labels.yaml"),
                    png = Read("out/map.png");
  Detect(two);
  EXPECT_EQ(Read("out/features.json"), json);
  EXPECT_EQ(Read("out/labels.yaml"), yaml);
  EXPECT_EQ(Read("out/map.png"), png);
}

TEST_F(DetectCommandTest, BadMapsAreClearErrorsAndNothingIsWritten) {
  auto save = [&](const std::string& name, const common::map::OccupancyGrid& g) {
    common::map::SaveMap(g, path(name));
    return path(name);
  };
  auto run = [&](const std::string& map) {
    return ErrorOf({map, "--weights", path("map.nvw"), "--out", path("bad"), "--quiet"});
  };
  common::map::MapInfo info;
  info.resolution_m = 0.25;
  const std::string coarse = save("coarse.yaml", common::map::OccupancyGrid(40, 40, info, 0));
  EXPECT_EQ(run(coarse).rfind(coarse + ": key 'resolution': resolution 0.25 m/px is outside", 0),
            0u)
      << run(coarse);
  info.resolution_m = 0.05;
  const std::string small = save("small.yaml", common::map::OccupancyGrid(100, 200, info, 0));
  EXPECT_EQ(run(small), small + ": the map is 5 x 10 m, smaller than the detector's 8 x 8 m crop");
  const std::string walls = save("walls.yaml", common::map::OccupancyGrid(200, 200, info, 100));
  EXPECT_EQ(run(walls), walls + ": the map has no free space (no cell below free_thresh)");
  // An image that is neither PGM nor PNG.
  std::ofstream(path("odd.yaml")) << "image: odd.bmp\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                  << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(path("odd.bmp")) << "BM not really";
  EXPECT_NE(run(path("odd.yaml")).find("odd.yaml"), std::string::npos) << run(path("odd.yaml"));
  EXPECT_NE(run(path("odd.yaml")).find("unsupported image"), std::string::npos);
  // Labels of another map.
  common::map::MapLabels other = sim::run::TestBuildingLabels("../small.yaml");
  common::map::SaveLabels(other, path("maps/other.yaml"));
  const std::string e = ErrorOf({map_, "--weights", path("map.nvw"), "--labels",
                                 path("maps/other.yaml"), "--out", path("bad"), "--quiet"});
  EXPECT_EQ(e.rfind(path("maps/other.yaml") + ": key 'map': names ", 0), 0u) << e;
  EXPECT_FALSE(fs::exists(path("bad")));
}

}  // namespace
}  // namespace navfeat::infer::eval
