#include "infer/pipeline.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "common/error.h"
#include "common/map/map_io.h"
#include "common/random.h"
#include "dataset/generate.h"
#include "infer/feature_map.h"
#include "infer/test_detectors.h"
#include "nn/network.h"
#include "nn/weights_file.h"
#include "sim/run/recorder.h"
#include "sim/run/test_building.h"
#include "slam/log/carmen.h"

namespace navfeat::infer {
namespace {

// A corridor 1 m ahead in every frame: a detector that differs from the oracle; with
// `only_call` k, at its k-th frame only (a one-frame false detection).
class AheadDetectorForTest : public FeatureDetector {
 public:
  explicit AheadDetectorForTest(int only_call = 0) : only_call_(only_call) {}
  std::vector<Detection> Detect(const DetectorInput& in) override {
    ++calls;
    if (only_call_ > 0 && calls != only_call_) return {};
    dataset::Detection d;
    d.cls = FeatureClass::kCorridor;
    d.probability = 0.9f;
    d.class_probability = {0, 0, 0.9f};
    d.position_m = {1.0, 0.0};
    return PlaceDetections({d}, in.robot_pose);
  }
  std::string Name() const override { return only_call_ > 0 ? "once" : "ahead"; }
  int calls = 0;

 private:
  int only_call_;
};

// The labels of the run (door classes follow the doors the world draws from the seed).
common::map::MapLabels RunLabels(const SimSource& src) {
  return sim::world::World(common::map::LoadMap(src.map_yaml),
                           common::map::LoadLabels(src.labels_path), src.world, src.seed)
      .labels();
}

std::string TestDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/pipeline_test_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

SimSource Source(const std::string& dir) {
  SimSource src;
  src.map_yaml = sim::run::WriteTestBuilding(dir);
  src.labels_path = dir + "/labels.yaml";
  src.trajectory = "every-edge";
  src.seed = 3;
  return src;
}

// A shipped generated office (maps/, labels/), the first 60 s of its route, with an oracle
// detector: every tracked feature lies at a labelled feature of its class, every sentence
// names tracked features in range, and the explored pass finds them again.
SimSource Office() {
  SimSource src;
  src.map_yaml = std::string(NAVFEAT_SOURCE_DIR) + "/maps/gen_office_c.yaml";
  src.labels_path = std::string(NAVFEAT_SOURCE_DIR) + "/labels/gen_office_c.yaml";
  src.seed = 2;
  return src;
}

double NearestLabel(const RunResult& run, const TrackedFeature& f) {
  double best = INFINITY;
  const Eigen::Vector2d p = run.world_from_map->Apply(f.position_m);
  for (const common::map::Feature& l : run.labels->features) {
    if (l.cls == f.cls) best = std::min(best, (l.position_m - p).norm());
  }
  return best;
}

TEST(Pipeline, OracleOnAShippedOffice) {
  const SimSource src = Office();
  OracleDetector oracle(RunLabels(src));
  PipelineOptions o;
  o.explored = true;
  o.max_time_s = 60.0;
  int callbacks = 0;
  const RunResult run = RunSimulation(src, oracle, o, [&](const PipelineFrame&) { ++callbacks; });
  EXPECT_EQ(callbacks, run.stats.detector_frames);
  EXPECT_EQ(oracle.calls, 2 * run.stats.detector_frames);  // the explored pass again
  // Detection at least every 0.5 s.
  EXPECT_GE(run.stats.detector_frames, 115);
  EXPECT_NEAR(run.stats.duration_s, 60.0, 0.11);
  ASSERT_TRUE(run.labels.has_value());
  ASSERT_GE(run.features.size(), 3u);
  for (const TrackedFeature& f : run.features) {
    // Clusters of labels within 1 m sit between them: 0.6 m of slack.
    EXPECT_LT(NearestLabel(run, f), 0.6) << "feature " << f.id;
  }
  ASSERT_FALSE(run.sentences.empty());
  for (const Sentence& s : run.sentences) {
    for (int id : s.feature_ids) {
      bool known = false;
      for (const TrackedFeature& f : run.features) known |= f.id == id;
      EXPECT_TRUE(known) << s.text;
    }
  }
  ASSERT_FALSE(run.explored_features.empty());
  for (const TrackedFeature& f : run.explored_features) EXPECT_LT(NearestLabel(run, f), 0.6);
  // Scored: the labels in view were found.
  const std::vector<LabelPoint> labels = LabelsInMapFrame(run);
  const FeatureMatch m = MatchFeatures(run.features, labels);
  EXPECT_GE(m.total_tp(), 3);
  EXPECT_LE(m.total_fp(), m.total_tp() / 4);
  EXPECT_GT(run.slam_map.width(), 0);
  EXPECT_EQ(run.trajectory.size(), static_cast<size_t>(run.stats.scans));
  EXPECT_EQ(run.true_trajectory.size(), static_cast<size_t>(run.stats.scans));
}

// Mean distance from each feature to the nearest label of its class, labels in the SLAM map
// frame by the local (per place) alignment.
double MeanLabelDistance(const RunResult& run, const std::vector<TrackedFeature>& features) {
  const std::vector<LabelPoint> labels = LabelsInMapFrame(run, Alignment::kLocal);
  double sum = 0;
  for (const TrackedFeature& f : features) {
    double best = INFINITY;
    for (const LabelPoint& l : labels) {
      if (l.cls == f.cls) best = std::min(best, (l.position_m - f.position_m).norm());
    }
    sum += best;
  }
  return sum / std::max<size_t>(1, features.size());
}

// Loop closures move earlier poses by other amounts than the latest frame's: the run's
// feature map is every frame's detections re-tracked at the final SLAM poses (exactly a
// fresh tracker fed them), and with perfect robot-frame detections it lies closer to the
// labels than the online tracker's rigidly corrected map. Anchor::kOnline reports the
// online map.
TEST(Pipeline, FeatureMapIsReanchoredAtTheFinalPoses) {
  const SimSource src = Office();
  PipelineOptions o;
  o.max_time_s = 240.0;
  OracleDetector first(RunLabels(src));
  const RunResult truth = RunSimulation(src, first, o);
  std::map<double, Pose2> true_pose;
  for (const PipelineFrame& f : truth.frames) true_pose.emplace(f.time_s, *f.true_pose);
  OracleDetector perfect(*truth.labels, true_pose);
  const RunResult run = RunSimulation(src, perfect, o);
  ASSERT_GT(run.stats.corrections, 0) << "no loop closure in this run: the test shows nothing";
  EXPECT_EQ(run.anchor, Anchor::kFinal);

  Tracker fresh(run.tracker);
  for (const PipelineFrame& f : run.frames) {
    fresh.Update(f.time_s, run.trajectory[f.scan_index].pose, ToDatasetDetections(f.detections));
  }
  const std::vector<TrackedFeature> expected = fresh.Map();
  ASSERT_EQ(run.features.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(run.features[i].id, expected[i].id);
    EXPECT_EQ(run.features[i].cls, expected[i].cls);
    EXPECT_EQ(run.features[i].position_m, expected[i].position_m);
  }
  const double final_m = MeanLabelDistance(run, run.features);
  const double online_m = MeanLabelDistance(run, run.online_features);
  EXPECT_LT(final_m, 0.25) << "online " << online_m;
  EXPECT_LT(final_m, online_m);

  PipelineOptions online = o;
  online.anchor = Anchor::kOnline;
  OracleDetector again(*truth.labels, true_pose);
  const RunResult old = RunSimulation(src, again, online);
  EXPECT_EQ(old.anchor, Anchor::kOnline);
  ASSERT_EQ(old.features.size(), run.online_features.size());
  for (size_t i = 0; i < old.features.size(); ++i) {
    EXPECT_EQ(old.features[i].position_m, run.online_features[i].position_m);
  }
  std::printf(
      "re-anchored: %zu features, %.3f m from the labels; online %zu, %.3f m; %d corrections\n",
      run.features.size(), final_m, run.online_features.size(), online_m, run.stats.corrections);
}

TEST(Pipeline, AnchorNames) {
  EXPECT_EQ(ParseAnchor("final"), Anchor::kFinal);
  EXPECT_EQ(ParseAnchor("online"), Anchor::kOnline);
  EXPECT_STREQ(AnchorName(Anchor::kOnline), "online");
  try {
    ParseAnchor("late");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected final or online"), std::string::npos);
  }
}

// A 4 x 2 m room of 0.1 m cells with a wall at x = 2 m: what the sensor at (1, 1) sees.
TEST(Pipeline, LabelsBehindAWallAreNotSeen) {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid grid(40, 20, info, common::map::kFree);
  for (int row = 0; row < 20; ++row) grid.at(20, row) = common::map::kOccupied;
  const sim::world::World world(grid, {}, {}, 1);
  const Pose2 sensor(1.0, 1.0, 0.0);
  EXPECT_TRUE(LabelInSight(world, sensor, {1.5, 1.5}));   // free line
  EXPECT_TRUE(LabelInSight(world, sensor, {2.05, 1.0}));  // on the wall: within 0.3 m
  EXPECT_TRUE(LabelInSight(world, sensor, {2.25, 1.0}));  // 0.25 m behind its face
  EXPECT_FALSE(LabelInSight(world, sensor, {2.4, 1.0}));  // 0.4 m behind it
  EXPECT_FALSE(LabelInSight(world, sensor, {3.5, 0.5}));  // the next room
  EXPECT_TRUE(LabelInSight(world, sensor, {1.1, 1.0}));   // closer than the tolerance
}

TEST(Pipeline, SameSeedSameRun) {
  const SimSource src = Source(TestDir("repeat"));
  OracleDetector a(RunLabels(src)), b(RunLabels(src));
  PipelineOptions o;
  o.max_time_s = 20.0;
  const RunResult r1 = RunSimulation(src, a, o), r2 = RunSimulation(src, b, o);
  ASSERT_EQ(r1.frames.size(), r2.frames.size());
  for (size_t i = 0; i < r1.frames.size(); ++i) {
    EXPECT_EQ(r1.frames[i].slam_pose.vector(), r2.frames[i].slam_pose.vector());
  }
  EXPECT_LE(r1.stats.duration_s, 20.0);
  const std::string j1 = FeatureMapJson(r1, nullptr, nullptr);
  EXPECT_NE(j1.find("\"features\""), std::string::npos);
}

// Map updates only: fewer frames than with the 0.5 s interval, all of them map updates.
// Keeps every detector input it is given, by scan time; detects nothing.
class RecordingDetector : public FeatureDetector {
 public:
  std::vector<Detection> Detect(const DetectorInput& in) override {
    inputs[in.time_s] = in;
    return {};
  }
  std::string Name() const override { return "recording"; }
  std::map<double, DetectorInput> inputs;
};

// One input path (dataset/frame_input.h): the frames the dataset generator records of a
// drive and the detector inputs the runtime builds on the same drive (same world and
// simulator seed) hold the same scan and GMap at the same scan times, byte for byte: what
// the network learns from is what it sees at run time.
TEST(Pipeline, DetectorInputsAreTheDatasetFramesOfTheSameDrive) {
  dataset::GenerateOptions g;
  g.seed = 5;
  g.max_frames_per_run = 40;
  dataset::RunJob job;
  job.map_yaml = Office().map_yaml;
  job.labels_path = Office().labels_path;
  job.name = "gen_office_c";
  const std::vector<dataset::Frame> frames = dataset::GenerateRun(job, g, {});
  ASSERT_EQ(frames.size(), 40u);
  SimSource src = Office();
  src.seed = common::Rng::ForStream(g.seed, job.run_id).NextU64();  // GenerateRun's
  src.trajectory = g.trajectory;
  RecordingDetector rec;
  PipelineOptions o;
  o.max_time_s = frames.back().time_s;
  RunSimulation(src, rec, o);
  int compared = 0;
  for (const dataset::Frame& f : frames) {
    const auto it = rec.inputs.find(f.time_s);
    if (it == rec.inputs.end()) continue;
    EXPECT_EQ(it->second.scan, f.scan) << "t = " << f.time_s;
    EXPECT_EQ(it->second.gmap, f.gmap) << "t = " << f.time_s;
    ++compared;
  }
  EXPECT_GE(compared, 30);  // the frames at SLAM map updates, at least
}

TEST(Pipeline, DetectionAtMapUpdatesOnly) {
  const SimSource src = Office();
  OracleDetector oracle(RunLabels(src));
  PipelineOptions o;
  o.max_time_s = 40.0;
  o.detect_interval_s = 0.0;
  const RunResult run = RunSimulation(src, oracle, o);
  ASSERT_GT(run.frames.size(), 10u);
  for (const PipelineFrame& f : run.frames) EXPECT_TRUE(f.map_update);
  EXPECT_LT(run.stats.detector_frames, 60);
  o.detect_interval_s = -1;
  EXPECT_THROW(RunSimulation(src, oracle, o), common::Error);
}

// Everything a detector's result says about the run, timings aside, exactly (%.17g).
std::string Fingerprint(const RunResult& run) {
  std::string out;
  char buf[160];
  auto features = [&](const std::vector<TrackedFeature>& fs) {
    for (const TrackedFeature& f : fs) {
      std::snprintf(buf, sizeof buf, "%d %d %.17g %.17g %.17g %d %d %d|", f.id,
                    static_cast<int>(f.cls), f.position_m.x(), f.position_m.y(),
                    f.class_probability[static_cast<int>(f.cls)], f.num_points, f.num_frames,
                    f.final ? 1 : 0);
      out += buf;
    }
    out += "\n";
  };
  features(run.features);
  features(run.explored_features);
  for (const PipelineFrame& f : run.frames) {
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g %zu;", f.scan_index, f.time_s,
                  f.slam_pose.x_m, f.slam_pose.y_m, f.detections.size());
    out += buf;
    for (const Detection& d : f.detections) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g ", d.position_map_m.x(), d.position_map_m.y());
      out += buf;
    }
  }
  for (const Sentence& s : run.sentences) out += s.text + "\n";
  for (bool b : run.label_in_view) out += b ? '1' : '0';
  std::snprintf(buf, sizeof buf, " %d %d %d %d", run.stats.scans, run.stats.detector_frames,
                run.stats.detections, run.stats.corrections);
  return out + buf;
}

// One simulation for two detectors gives each exactly its own run: same frames, same
// tracked features (both passes), same sentences; the detectors see every frame once per pass.
TEST(Pipeline, SharedRunEqualsSeparateRuns) {
  const SimSource src = Office();
  PipelineOptions o;
  o.explored = true;
  o.max_time_s = 30.0;
  OracleDetector alone_a(RunLabels(src));
  AheadDetectorForTest alone_b;
  const RunResult ra = RunSimulation(src, alone_a, o), rb = RunSimulation(src, alone_b, o);
  OracleDetector shared_a(RunLabels(src));
  AheadDetectorForTest shared_b;
  int callbacks = 0;
  const std::vector<RunResult> both =
      RunSimulation(src, std::vector<FeatureDetector*>{&shared_a, &shared_b}, o,
                    [&](const PipelineFrame& f) { callbacks += f.detections.empty() ? 0 : 1; });
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].detector, "oracle");
  EXPECT_EQ(both[1].detector, "ahead");
  ASSERT_FALSE(ra.features.empty());
  ASSERT_FALSE(rb.features.empty());
  EXPECT_EQ(Fingerprint(both[0]), Fingerprint(ra));
  EXPECT_EQ(Fingerprint(both[1]), Fingerprint(rb));
  EXPECT_NE(Fingerprint(ra), Fingerprint(rb));
  EXPECT_EQ(shared_a.calls, 2 * both[0].stats.detector_frames);
  EXPECT_EQ(shared_b.calls, 2 * both[1].stats.detector_frames);
  EXPECT_GT(callbacks, 0);
  EXPECT_EQ(both[0].slam_map.cells(), ra.slam_map.cells());
  EXPECT_EQ(both[1].world_from_map->vector(), rb.world_from_map->vector());
  // The seen wall surface is the run's, shared by its detectors.
  EXPECT_FALSE(ra.seen_wall.empty());
  EXPECT_EQ(both[0].seen_wall, ra.seen_wall);
  EXPECT_EQ(both[1].seen_wall, ra.seen_wall);
  EXPECT_GT(both[0].stats.cpu_s, 0.0);
  EXPECT_THROW(Pipeline(std::vector<FeatureDetector*>{}, o), common::Error);
  Pipeline two(std::vector<FeatureDetector*>{&shared_a, &shared_b}, o);
  EXPECT_THROW(two.Finish(), common::Error);  // two results: FinishAll()
}

// Each detector of a shared run may have its own tracker options: the paper's rule reports
// a one-frame detection, the default rule (3 frames) never does.
TEST(Pipeline, DetectorsMayHaveTheirOwnTrackerOptions) {
  const SimSource src = Source(TestDir("support"));
  PipelineOptions paper;
  paper.max_time_s = 10.0;
  paper.tracker.support = TrackSupport::Paper();
  AheadDetectorForTest alone(5);
  const RunResult ra = RunSimulation(src, alone, paper);
  ASSERT_EQ(ra.features.size(), 1u);
  EXPECT_EQ(ra.features[0].num_frames, 1);
  EXPECT_EQ(ra.tracker.support, TrackSupport::Paper());

  PipelineOptions o;
  o.max_time_s = 10.0;
  o.detector_trackers = {paper.tracker, o.tracker};
  AheadDetectorForTest a(5), b(5);
  const std::vector<RunResult> both = RunSimulation(src, std::vector<FeatureDetector*>{&a, &b}, o);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(Fingerprint(both[0]), Fingerprint(ra));
  EXPECT_TRUE(both[1].features.empty());
  EXPECT_EQ(both[1].stats.detections, 1);
  EXPECT_EQ(both[1].tracker.support, TrackSupport());
  o.detector_trackers = {paper.tracker};
  try {
    Pipeline p(std::vector<FeatureDetector*>{&a, &b}, o);
    FAIL() << "one tracker option for two detectors";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected one per detector (2) or none"),
              std::string::npos);
  }
}

// A simulator failure (here its time limit, as a stuck robot would) throws by default;
// with end_on_sim_error the run ends at the last good scan and says why.
TEST(Pipeline, SimulatorFailureEndsTheRunWhenAsked) {
  SimSource src = Source(TestDir("limit"));
  src.sim.max_time_s = 5.0;  // the route needs far longer
  OracleDetector oracle(RunLabels(src));
  PipelineOptions o;
  EXPECT_THROW(RunSimulation(src, oracle, o), common::Error);
  o.end_on_sim_error = true;
  const RunResult run = RunSimulation(src, oracle, o);
  EXPECT_NE(run.ended_early.find("time limit"), std::string::npos) << run.ended_early;
  // Scans at 0.0 .. 5.0 s (10 Hz); the one past the limit is not used.
  EXPECT_EQ(run.stats.scans, 51);
  EXPECT_NEAR(run.stats.duration_s, 5.0, 1e-9);
  EXPECT_EQ(run.true_trajectory.size(), 51u);
  o.max_time_s = 3.0;  // a cut before the failure: a complete run
  EXPECT_TRUE(RunSimulation(src, oracle, o).ended_early.empty());
}

// The whole chain with a real (tiny, untrained) network from a weights file.
// A recorded CARMEN log replayed: every FLASER is a scan, the frames carry the log's first
// scan time (for sentences stamped from the log's start), and moving the log's clock to
// Unix time (as real logs have it) moves every time by the same amount and nothing else.
TEST(Pipeline, LogReplayIsTimeShiftInvariant) {
  const std::string dir = TestDir("log");
  sim::run::RunOptions ro;
  ro.map_path = sim::run::WriteTestBuilding(dir);
  ro.labels_path = dir + "/labels.yaml";
  ro.trajectory = "every-edge";
  ro.seed = 5;
  const sim::run::RunSummary summary = sim::run::RecordRun(ro, dir + "/run");
  const std::string log_path = dir + "/run/" + sim::run::kLogFile;

  constexpr double kShiftS = 1134864645.0;
  slam::log::CarmenLog log = slam::log::ReadCarmenLog(log_path);
  slam::log::CarmenWriter shifted;
  for (slam::log::Record& r : log.records) {
    std::visit(
        [&](auto& rec) {
          rec.stamp.ipc_timestamp_s += kShiftS;
          rec.stamp.logger_timestamp_s += kShiftS;
        },
        r);
    shifted.Add(r);
  }
  const std::string shifted_path = dir + "/shifted.clf";
  shifted.Write(shifted_path);

  AheadDetectorForTest a, b;
  const RunResult run = RunLog(log_path, a, {});
  const RunResult moved = RunLog(shifted_path, b, {});
  EXPECT_EQ(run.stats.scans, summary.frames);
  ASSERT_GT(run.frames.size(), 5u);
  ASSERT_EQ(moved.frames.size(), run.frames.size());
  EXPECT_EQ(a.calls, b.calls);
  const double first_s = run.frames.front().start_time_s;
  EXPECT_LE(first_s, run.frames.front().time_s);
  for (size_t i = 0; i < run.frames.size(); ++i) {
    const PipelineFrame& f = run.frames[i];
    const PipelineFrame& g = moved.frames[i];
    EXPECT_EQ(f.start_time_s, first_s);
    EXPECT_NEAR(g.start_time_s - kShiftS, first_s, 1e-5);
    EXPECT_NEAR(g.time_s - g.start_time_s, f.time_s - f.start_time_s, 1e-5);
    EXPECT_EQ(f.scan_index, g.scan_index);
    EXPECT_NEAR(g.slam_pose.x_m, f.slam_pose.x_m, 1e-9);
  }
  ASSERT_EQ(moved.features.size(), run.features.size());
  ASSERT_EQ(moved.sentences.size(), run.sentences.size());
  for (size_t i = 0; i < run.sentences.size(); ++i) {
    EXPECT_EQ(moved.sentences[i].text, run.sentences[i].text);
    EXPECT_EQ(FormatSentence(moved.sentences[i], moved.frames.front().start_time_s),
              FormatSentence(run.sentences[i], first_s));
  }
}

TEST(Pipeline, TinyNetworkEndToEnd) {
  const std::string dir = TestDir("tiny");
  const SimSource src = Source(dir);
  nn::Network net(nn::NetworkConfig::Tiny(2));
  net.Init(11);
  nn::SaveWeights(dir + "/tiny.nvw", net, nn::ModelKind::kCombined);
  NetworkDetectorOptions dopt;
  dopt.threshold = 0.0f;  // an untrained net: take every cell
  dopt.threads = 1;
  NetworkDetector detector(dir + "/tiny.nvw", dopt);
  PipelineOptions o;
  o.max_time_s = 15.0;
  const RunResult run = RunSimulation(src, detector, o);
  EXPECT_EQ(run.detector, "network:combined");
  EXPECT_GT(run.stats.detector_frames, 20);
  EXPECT_EQ(run.stats.detections, 4 * run.stats.detector_frames);  // 2 x 2 cells, threshold 0
  EXPECT_FALSE(run.features.empty());
  EXPECT_GT(run.stats.real_time_factor(), 0.0);
}

// The shipped combined weights on the shipped TEST map (gen_hall_a, held out of training),
// the first 120 s of the route: the narration names features that are really there — at
// least half of the features it names lie within 1 m of a labelled feature of their class.
TEST(Pipeline, ShippedWeightsNameRealFeatures) {
  const std::string weights = std::string(NAVFEAT_SOURCE_DIR) + "/weights/combined.nvw";
  if (!std::filesystem::exists(weights)) GTEST_SKIP() << weights << " is absent (not shipped yet)";
  SimSource src;
  src.map_yaml = std::string(NAVFEAT_SOURCE_DIR) + "/maps/gen_hall_a.yaml";
  src.labels_path = std::string(NAVFEAT_SOURCE_DIR) + "/labels/gen_hall_a.yaml";
  NetworkDetectorOptions dopt;
  dopt.threads = 1;
  NetworkDetector detector(weights, dopt);
  PipelineOptions o;
  o.max_time_s = 120.0;
  const RunResult run = RunSimulation(src, detector, o);
  int named = 0, real = 0;
  for (const Sentence& s : run.sentences) {
    for (int id : s.feature_ids) {
      for (const TrackedFeature& f : run.features) {
        if (f.id != id) continue;
        ++named;
        real += NearestLabel(run, f) <= 1.0;
      }
    }
  }
  EXPECT_GT(named, 0) << "no sentence";
  EXPECT_GE(2 * real, named) << real << " of " << named << " named features are real";
}

}  // namespace
}  // namespace navfeat::infer
