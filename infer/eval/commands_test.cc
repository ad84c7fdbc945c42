#include "infer/eval/commands.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/map/map_io.h"
#include "dataset/manifest.h"
#include "dataset/shard.h"
#include "nn/network.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {
namespace {

namespace fs = std::filesystem;
using common::map::FeatureClass;
using common::map::kNumClasses;

// `navfeat eval ARGS...` as the executable parses it.
void Eval(std::vector<std::string> args) {
  CLI::App app("navfeat");
  app.require_subcommand(1);
  RegisterCommands(app);
  args.insert(args.begin(), "eval");
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse order
  app.parse(args);
}

class EvalCommandsTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("navfeat_eval_commands_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data");
    // Four frames of an empty 8 x 8 m local map with one label of each class in view.
    std::vector<dataset::Frame> frames(4);
    for (size_t k = 0; k < frames.size(); ++k) {
      dataset::Frame& f = frames[k];
      f.map = "m";
      f.step = static_cast<uint32_t>(k);
      f.gmap.height_px = f.gmap.width_px = 160;
      f.gmap.resolution_m = 0.05;
      f.gmap.cells.assign(160 * 160, 0);
      for (int c = 0; c < kNumClasses; ++c) {
        dataset::FrameFeature l;
        l.cls = static_cast<FeatureClass>(c);
        l.position_m = {-1.6 + 1.6 * c, 0.4 * static_cast<double>(k)};
        f.features.push_back(l);
      }
    }
    dataset::WriteShard((dir_ / "data/s.nvfd").string(), frames);
    dataset::WriteManifest((dir_ / "data").string(), {{"s.nvfd", 4}});
    nn::Network net(nn::NetworkConfig::Tiny(1));
    net.Init(5);
    nn::SaveWeights(path("map.nvw"), net, nn::ModelKind::kMap);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(EvalCommandsTest, ThresholdsAreChosenWrittenAndThenUsed) {
  EXPECT_EQ(nn::ReadWeightsThresholds(path("map.nvw")), std::nullopt);
  Eval({"thresholds", "--data", path("data"), "--weights", path("map.nvw"), "--out",
        path("calibrated.nvw")});
  // Frames mode writes the frame thresholds; the tracked ones stay as the file had them.
  const auto t = nn::ReadWeightsFrameThresholds(path("calibrated.nvw"));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(nn::ReadWeightsThresholds(path("calibrated.nvw")), std::nullopt);
  for (float v : *t) EXPECT_TRUE(v == 0.5f || (v >= 0.05f - 1e-6f && v <= 0.95f + 1e-6f)) << v;
  // The same network and kind, the input file untouched.
  EXPECT_EQ(nn::ReadWeightsModel(path("calibrated.nvw")), nn::ModelKind::kMap);
  EXPECT_EQ(nn::ReadWeightsThresholds(path("map.nvw")), std::nullopt);
  nn::Network a(nn::NetworkConfig::Tiny(1)), b(nn::NetworkConfig::Tiny(1));
  nn::LoadWeights(path("map.nvw"), a);
  nn::LoadWeights(path("calibrated.nvw"), b);
  EXPECT_EQ(a.Parameters()[0]->value[3], b.Parameters()[0]->value[3]);

  // eval frames reports at the file's thresholds (known ones here, none of them 0.5), or
  // at --threshold for every class.
  const nn::ClassThresholds known = {0.25f, 0.375f, 0.625f};
  nn::SaveWeights(path("known.nvw"), a, nn::ModelKind::kMap, known);
  Eval({"frames", "--data", path("data"), "--split", "all", "--weights", path("known.nvw"), "--out",
        path("frames")});
  nlohmann::json j = nlohmann::json::parse(std::ifstream(path("frames/frames.json")));
  EXPECT_EQ(j["threshold"]["closed_room"].get<float>(), known[0]);
  EXPECT_EQ(j["threshold"]["open_room"].get<float>(), known[1]);
  EXPECT_EQ(j["threshold"]["corridor"].get<float>(), known[2]);
  EXPECT_EQ(j["classes"]["corridor"]["threshold"].get<float>(), known[2]);
  // The observable-labels score beside it: the Map model's GMap rule at the network's input
  // size; the free 8 x 8 m local map makes every label observable.
  EXPECT_EQ(j["observable"]["observed_in"], "gmap");
  EXPECT_EQ(j["observable"]["input_size_px"], nn::NetworkConfig::Tiny(1).input_size);
  for (const char* c : {"closed_room", "open_room", "corridor"}) {
    EXPECT_EQ(j["observable"]["classes"][c]["unobservable_labels"], 0) << c;
    EXPECT_EQ(j["observable"]["classes"][c]["labels"], j["classes"][c]["labels"]) << c;
    EXPECT_EQ(j["observable"]["classes"][c]["tp"], j["classes"][c]["tp"]) << c;
  }
  Eval({"frames", "--data", path("data"), "--split", "all", "--weights", path("calibrated.nvw"),
        "--threshold", "0.25", "--out", path("frames")});
  j = nlohmann::json::parse(std::ifstream(path("frames/frames.json")));
  EXPECT_EQ(j["classes"]["corridor"]["threshold"].get<float>(), 0.25f);
  // Frame thresholds, where the file has them, come before the tracked ones.
  const nn::ClassThresholds frame = {0.125f, 0.25f, 0.375f};
  nn::SaveWeights(path("both.nvw"), a, nn::ModelKind::kMap, known, "", frame);
  Eval({"frames", "--data", path("data"), "--split", "all", "--weights", path("both.nvw"), "--out",
        path("frames")});
  j = nlohmann::json::parse(std::ifstream(path("frames/frames.json")));
  EXPECT_EQ(j["threshold"]["closed_room"].get<float>(), frame[0]);
  EXPECT_EQ(j["threshold"]["corridor"].get<float>(), frame[2]);
}

// Tracked mode: a short simulated run of a shipped map, one tracker per grid threshold.
TEST_F(EvalCommandsTest, TrackedThresholdsComeFromTheGrid) {
  nn::Network net(nn::NetworkConfig::Tiny(2));
  net.Init(5);
  nn::SaveWeights(path("combined.nvw"), net, nn::ModelKind::kCombined);
  Eval({"thresholds", "--labels", std::string(NAVFEAT_SOURCE_DIR) + "/labels/gen_office_c.yaml",
        "--weights", path("combined.nvw"), "--runs", "1", "--max-time-s", "8", "--grid", "0.0,0.3",
        "--out", path("tracked.nvw")});
  const auto t = nn::ReadWeightsThresholds(path("tracked.nvw"));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(nn::ReadWeightsFrameThresholds(path("tracked.nvw")), std::nullopt);
  for (float v : *t) EXPECT_TRUE(v == 0.0f || v == 0.3f || v == 0.5f) << v;
  auto error_of = [](const std::vector<std::string>& args) {
    try {
      Eval(args);
    } catch (const common::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of({"thresholds", "--labels", "x.yaml", "--data", path("data"), "--weights",
                      path("combined.nvw"), "--out", path("y.nvw")})
                .find("give --data (validation frames) or --labels"),
            std::string::npos);  // one mode at a time
  EXPECT_NE(error_of({"thresholds", "--labels", "x.yaml", "--grid", "0.2,2", "--weights",
                      path("combined.nvw"), "--out", path("y.nvw")})
                .find("\"2\" is not a probability in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of({"thresholds", "--labels", "x.yaml", "--grid", "0.2,", "--weights",
                      path("combined.nvw"), "--out", path("y.nvw")})
                .find("--grid 0.2,: thresholds expected"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path("y.nvw")));
}

// eval map with two --track-support rules: one run feeds a lane per rule, written to
// OUT/<rule>/; each lane equals a run with that rule alone.
TEST_F(EvalCommandsTest, MapRunsEveryTrackSupportRuleOnTheSameRuns) {
  const std::string labels = std::string(NAVFEAT_SOURCE_DIR) + "/labels/gen_office_c.yaml";
  const std::vector<std::string> common = {
      "map",     "--labels",  labels,          "--runs",      "1",    "--max-time-s",
      "8",       "--weights", path("map.nvw"), "--threshold", "0.05", "--no-explored",
      "--split", "all"};
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    Eval(args);
  };
  auto read = [&](const std::string& file) {
    return nlohmann::json::parse(std::ifstream(path(file)));
  };
  run({"--track-support", "paper,frames=3", "--out", path("both")});
  run({"--track-support", "paper", "--out", path("paper")});
  run({"--out", path("default")});
  const nlohmann::json both_paper = read("both/paper/map.json");
  const nlohmann::json both_default = read("both/frames=3/map.json");
  EXPECT_EQ(both_paper["track_support"], "paper");
  EXPECT_EQ(both_paper["min_frames"], 1);
  EXPECT_EQ(both_default["track_support"], "frames=3");
  EXPECT_EQ(both_default["min_frames"], 3);
  EXPECT_EQ(both_paper["unexplored"], read("paper/map.json")["unexplored"]);
  EXPECT_EQ(both_default["unexplored"], read("default/map.json")["unexplored"]);
  try {
    run({"--track-support", "frames=1,paper", "--out", path("dup")});
    FAIL() << "a rule given twice";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--track-support: paper given twice"), std::string::npos);
  }
}

// eval map runs at the file's tracked thresholds (the runtime's), not its frame thresholds:
// alone and as lanes of several support rules, and says so in map.json.
TEST_F(EvalCommandsTest, MapUsesTheTrackedThresholdsNotTheFrameOnes) {
  nn::Network net(nn::NetworkConfig::Tiny(1));
  nn::LoadWeights(path("map.nvw"), net);
  const nn::ClassThresholds tracked = {0.0625f, 0.0625f, 0.0625f};
  const nn::ClassThresholds frame = {0.9375f, 0.9375f, 0.9375f};
  nn::SaveWeights(path("two.nvw"), net, nn::ModelKind::kMap, tracked, "", frame);
  const std::string labels = std::string(NAVFEAT_SOURCE_DIR) + "/labels/gen_office_c.yaml";
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "map", "--labels",  labels,          "--runs",        "1",       "--max-time-s",
        "8",   "--weights", path("two.nvw"), "--no-explored", "--split", "all"};
    args.insert(args.end(), extra.begin(), extra.end());
    Eval(args);
  };
  auto read = [&](const std::string& file) {
    return nlohmann::json::parse(std::ifstream(path(file)));
  };
  run({"--out", path("alone")});
  run({"--track-support", "paper,frames=3", "--out", path("lanes")});
  run({"--threshold", "0.0625", "--out", path("explicit")});
  for (const char* f : {"alone/map.json", "lanes/frames=3/map.json"}) {
    EXPECT_EQ(read(f)["thresholds"]["corridor"].get<float>(), tracked[2]) << f;
  }
  EXPECT_EQ(read("lanes/frames=3/map.json")["unexplored"], read("alone/map.json")["unexplored"]);
  EXPECT_EQ(read("explicit/map.json")["unexplored"], read("alone/map.json")["unexplored"]);
}

TEST_F(EvalCommandsTest, ThresholdsRefusesWhatItCannotDo) {
  try {
    Eval({"thresholds", "--data", path("data"), "--weights", path("missing.nvw"), "--out",
          path("x.nvw")});
    FAIL() << "a missing weights file";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.nvw"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("x.nvw")));
  EXPECT_THROW(Eval({"thresholds", "--data", path("data"), "--weights", path("map.nvw"), "--split",
                     "test", "--out", path("x.nvw")}),
               common::Error);  // no test frames
  EXPECT_FALSE(fs::exists(path("x.nvw")));
}

// eval diagnose end to end on the fixture's four frames and an empty 8 x 8 m map "m".
TEST_F(EvalCommandsTest, DiagnoseWritesTablesJsonAndGallery) {
  fs::create_directories(dir_ / "maps");
  common::map::MapInfo info;
  info.origin = {-4.0, -4.0, 0.0};
  common::map::SaveMap(common::map::OccupancyGrid(160, 160, info, common::map::kFree),
                       path("maps/m.yaml"));
  Eval({"diagnose", "--data", path("data"), "--split", "all", "--weights", path("map.nvw"),
        "--threshold", "0.0", "--maps", path("maps"), "--gallery", "2", "--out", path("diag")});
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path("diag/diagnose.json")));
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["observed_in"], "gmap");
  int64_t fp = 0, fn = 0, labels = 0;
  for (const char* c : {"closed_room", "open_room", "corridor"}) {
    const nlohmann::json& k = j["classes"][c];
    int64_t fp_cat = 0, fn_cat = 0;
    for (const auto& [name, n] : k["fp_categories"].items()) fp_cat += n.get<int64_t>();
    for (const auto& [name, n] : k["fn_categories"].items()) fn_cat += n.get<int64_t>();
    EXPECT_EQ(fp_cat, k["fp"].get<int64_t>()) << c;
    EXPECT_EQ(fn_cat, k["fn"].get<int64_t>()) << c;
    fp += fp_cat;
    fn += fn_cat;
    labels += k["tp"].get<int64_t>() + k["fn"].get<int64_t>();
  }
  EXPECT_EQ(labels, 12);  // one label of each class in each frame's view
  // At threshold 0 every output cell of a frame detects something (the tiny network: 2 x 2).
  EXPECT_EQ(fp + (labels - fn), 4 * 4);
  EXPECT_EQ(j["cases"].size(), static_cast<size_t>(fp + fn));
  EXPECT_LE(j["gallery"].size(), 4u);
  EXPECT_TRUE(fs::file_size(dir_ / "diag/gallery.png") > 1000);
  std::ifstream md(path("diag/diagnose.md"));
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| label \\ detection | closed_room | open_room | corridor | nothing |"),
            std::string::npos);
}

}  // namespace
}  // namespace navfeat::infer::eval
