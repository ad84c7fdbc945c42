#include "infer/eval/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.h"

namespace navfeat::infer::eval {
namespace {

const std::string kSource = NAVFEAT_SOURCE_DIR;

TEST(ExperimentTest, MapOfLabelsAndSplitFilter) {
  const std::string office_c = kSource + "/labels/gen_office_c.yaml";
  EXPECT_TRUE(std::filesystem::exists(MapOfLabels(office_c))) << MapOfLabels(office_c);
  EXPECT_EQ(std::filesystem::path(MapOfLabels(office_c)).filename(), "gen_office_c.yaml");
  std::vector<std::string> all;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/labels")) {
    if (e.path().extension() == ".yaml") all.push_back(e.path().string());
  }
  std::sort(all.begin(), all.end());
  MapScoreOptions test;
  test.split = common::map::Split::kTest;
  // The shipped set (docs/generator.md): 2 train-only maps, 1 test-only, 5 with both.
  EXPECT_EQ(MapsWithSplit(all, test).size(), 6u);
  EXPECT_EQ(MapsWithSplit(all, {}).size(), all.size());
  EXPECT_THROW(MapOfLabels(kSource + "/labels/no_such.yaml"), std::exception);
}

TEST(ExperimentTest, ScoreRunBothPasses) {
  RunResult run;
  run.source = "hand-made";
  EXPECT_THROW(
      {
        MapRunRecord r;
        ScoreRun(run, {}, r);
      },
      std::exception);
  common::map::MapLabels l;
  common::map::Feature f;
  f.cls = FeatureClass::kOpenRoom;
  f.position_m = {5, 5};
  l.features = {f};
  run.labels = l;
  run.label_in_view = {true};
  run.world_from_map = Pose2(5, 0, 0);  // map (0, 5) is world (5, 5)
  // One scan, whose SLAM and true poses agree with world_from_map (no drift).
  run.trajectory = {{0.0, Pose2(), true}};
  run.true_trajectory = {{5, 0, 0}};
  TrackedFeature t;
  t.cls = FeatureClass::kOpenRoom;
  t.class_probability = {0, 0.8, 0};
  t.position_m = {0.2, 5};
  run.features = {t};
  t.position_m = {3, 3};
  run.explored_features = {t};
  // A closed room on a plain wall of 0.3 m (the cell at 0.5 m from the label is near it).
  t.cls = FeatureClass::kClosedRoom;
  t.class_probability = {0.7, 0, 0};
  t.position_m = {0, 8};  // world (5, 8)
  run.explored_features.push_back(t);
  run.seen_wall = {{{5, 8}, 0.1}, {{5.1, 8}, 0.2}, {{5, 5.5}, 0.4}};
  run.explored_pass = true;
  MapRunRecord r;
  ScoreRun(run, {}, r);
  EXPECT_EQ(r.unexplored[1], (Counts{1, 0, 0}));
  EXPECT_EQ(r.explored[1], (Counts{0, 1, 1}));
  EXPECT_EQ(r.unexplored_walls.closed_rooms, 0);
  EXPECT_NEAR(r.unexplored_walls.plain_wall_m, 0.3, 1e-12);
  EXPECT_EQ(r.explored_walls.closed_rooms, 1);
  EXPECT_NEAR(r.explored_walls.plain_wall_m, 0.3, 1e-12);
  // An explored pass without a single feature misses the label (recall 0, not undefined).
  run.explored_features.clear();
  MapRunRecord empty;
  ScoreRun(run, {}, empty);
  EXPECT_EQ(empty.explored[1], (Counts{0, 0, 1}));
  // No explored pass: nothing is counted for it.
  run.explored_pass = false;
  MapRunRecord none;
  ScoreRun(run, {}, none);
  EXPECT_EQ(none.explored[1], (Counts{0, 0, 0}));
}

// A SLAM map that drifted 1 m in +y where the door is: the feature sits on the door in the
// map, 1 m from its label in the world. Local alignment scores it a hit, global a miss.
TEST(ExperimentTest, ScoreRunLocalAlignmentForgivesSlamDrift) {
  RunResult run;
  run.source = "hand-made";
  common::map::MapLabels l;
  common::map::Feature f;
  f.cls = FeatureClass::kClosedRoom;
  f.position_m = {10, 1};
  l.features = {f};
  run.labels = l;
  run.label_in_view = {true};
  run.world_from_map = Pose2();
  run.trajectory = {{0.0, Pose2(0, 0, 0), true}, {20.0, Pose2(10, 1, 0), true}};
  run.true_trajectory = {{0, 0, 0}, {10, 0, 0}};
  TrackedFeature t;
  t.cls = FeatureClass::kClosedRoom;
  t.class_probability = {0.9, 0, 0};
  t.position_m = {10, 2};
  run.features = {t};
  MapRunRecord local, global;
  ScoreRun(run, {}, local);
  EXPECT_EQ(local.unexplored[0], (Counts{1, 0, 0}));
  MapScoreOptions o;
  o.alignment = Alignment::kGlobal;
  ScoreRun(run, o, global);
  EXPECT_EQ(global.unexplored[0], (Counts{0, 1, 1}));
}

// A detector that sees one feature of class `cls` at `ahead_m` ahead of the robot in every
// frame.
class AheadDetector : public FeatureDetector {
 public:
  explicit AheadDetector(FeatureClass cls = FeatureClass::kCorridor, double ahead_m = 1.0)
      : cls_(cls), ahead_m_(ahead_m) {}
  std::vector<Detection> Detect(const DetectorInput& in) override {
    dataset::Detection d;
    d.cls = cls_;
    d.probability = 0.9f;
    d.class_probability[static_cast<int>(cls_)] = 0.9f;
    d.position_m = {ahead_m_, 0.0};
    return PlaceDetections({d}, in.robot_pose);
  }
  std::string Name() const override {
    return cls_ == FeatureClass::kCorridor && ahead_m_ == 1.0 ? "ahead" : "other";
  }

 private:
  FeatureClass cls_;
  double ahead_m_;
};

// The JSON without the timings (wall / CPU time, workers, detectors sharing the runs).
nlohmann::json WithoutTimings(nlohmann::json j) {
  for (const char* k : {"wall_s", "cpu_s", "workers", "shared_with"}) j.erase(k);
  for (nlohmann::json& r : j["per_run"]) {
    for (const char* k : {"wall_s", "cpu_s", "detect_wall_s", "seen_wall_wall_s"}) r.erase(k);
  }
  return j;
}

TEST(ExperimentTest, ShortSimulatedRunsAreScoredPerSeed) {
  MapExperimentOptions o;
  o.runs = 2;
  o.pipeline.max_time_s = 15.0;  // plumbing only: a few metres of the test map
  o.score.split.reset();         // the start of the run may lie outside the test region
  AheadDetector det;
  int calls = 0;
  const MapExperimentResult r = RunMapExperiment({kSource + "/labels/gen_office_c.yaml"}, det, o,
                                                 [&](int done, int total, const MapRunRecord&) {
                                                   ++calls;
                                                   EXPECT_EQ(total, 2);
                                                   EXPECT_LE(done, total);
                                                 });
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[1].sim_seed, 2000u);
  ASSERT_EQ(r.unexplored.size(), 2u);
  // A feature trail along the path: some corridor features, and every count is an integer
  // sum of the two passes' records.
  int64_t fp = 0;
  for (const MapRunRecord& x : r.runs) fp += x.unexplored[2].tp + x.unexplored[2].fp;
  EXPECT_GT(fp, 0);
  EXPECT_EQ(r.unexplored_summary[2].total.tp + r.unexplored_summary[2].total.fp, fp);
  // Every run saw some wall; the sums are the runs'.
  double wall_m = 0;
  for (const MapRunRecord& x : r.runs) {
    EXPECT_GT(x.unexplored_walls.plain_wall_m, 0.0);
    wall_m += x.unexplored_walls.plain_wall_m;
  }
  EXPECT_DOUBLE_EQ(r.unexplored_walls.plain_wall_m, wall_m);
  const nlohmann::json j = ExperimentJson(r, o, det.Name());
  EXPECT_EQ(j["per_run"].size(), 2u);
  EXPECT_EQ(j["split"], "all");
  EXPECT_EQ(j["plain_wall_margin_m"], 1.0);
  EXPECT_DOUBLE_EQ(j["unexplored_plain_walls"]["plain_wall_m"].get<double>(), wall_m);
  EXPECT_EQ(j["per_run"][0]["unexplored_plain_walls"]["closed_rooms"], 0);  // corridors only
  EXPECT_TRUE(j["per_run"][0]["explored_plain_walls"].is_object());
}

// Two detectors sharing each run, on two workers, give each the result of its own
// sequential experiment, byte for byte (timings aside).
TEST(ExperimentTest, SharedRunsOnTwoWorkersEqualSeparateExperiments) {
  MapExperimentOptions o;
  o.runs = 2;
  o.pipeline.max_time_s = 12.0;
  o.score.split.reset();
  const std::vector<std::string> maps = {kSource + "/labels/gen_office_c.yaml",
                                         kSource + "/labels/gen_hall_a.yaml"};
  AheadDetector a1, a2, b1(FeatureClass::kOpenRoom, 2.0), b2(FeatureClass::kOpenRoom, 2.0);
  int calls = 0;
  const std::vector<MapExperimentResult> both = RunMapExperiments(
      maps, {{&a1, &b1}, {&a2, &b2}}, o, [&](int, int total, const MapRunRecord&) {
        ++calls;
        EXPECT_EQ(total, 4);
      });
  EXPECT_EQ(calls, 4);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].workers, 2);
  EXPECT_EQ(both[1].shared_with, (std::vector<std::string>{"ahead", "other"}));
  AheadDetector a, b(FeatureClass::kOpenRoom, 2.0);
  const MapExperimentResult ra = RunMapExperiment(maps, a, o), rb = RunMapExperiment(maps, b, o);
  ASSERT_EQ(both[0].runs.size(), 4u);
  // Job order, whatever the schedule: seed 1 maps 0, 1, then seed 2.
  EXPECT_EQ(both[0].runs[1].sim_seed, 1001u);
  EXPECT_EQ(both[0].runs[2].sim_seed, 2000u);
  const std::string ja = WithoutTimings(ExperimentJson(both[0], o, "a")).dump();
  const std::string jb = WithoutTimings(ExperimentJson(both[1], o, "b")).dump();
  EXPECT_EQ(ja, WithoutTimings(ExperimentJson(ra, o, "a")).dump());
  EXPECT_EQ(jb, WithoutTimings(ExperimentJson(rb, o, "b")).dump());
  EXPECT_NE(ja, jb);
  EXPECT_GT(both[0].cpu_s, 0.0);
  EXPECT_THROW(RunMapExperiments(maps, {{&a1, &b1}, {&a2}}, o), common::Error);
  EXPECT_THROW(RunMapExperiments(maps, {}, o), common::Error);
}

}  // namespace
}  // namespace navfeat::infer::eval
