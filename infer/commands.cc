#include "infer/commands.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "infer/detector.h"
#include "infer/feature_map.h"
#include "infer/pipeline.h"

namespace navfeat::infer {
namespace {

struct RunArgs {
  std::string map_path, labels_path, weights_path, model, trajectory = "auto", log_path;
  std::string out_dir = "out/run";
  uint64_t seed = 1;
  std::optional<float> threshold;
  std::string track_support = TrackSupportName(TrackSupport());
  std::string track_link = TrackLinkName(TrackerOptions().link);
  std::string anchor = AnchorName(PipelineOptions().anchor);
  double detect_interval_s = PipelineOptions().detect_interval_s;
  double max_time_s = 0.0;
  int threads = 1;
  bool explored = false, speak = false, quiet = false;
};

// Speaks sentences through one espeak-ng process reading lines from its stdin, so the run
// does not wait for the speech.
class Speaker {
 public:
  explicit Speaker(bool enabled) {
    if (!enabled) return;
    if (std::system("command -v espeak-ng > /dev/null 2>&1") != 0) {
      std::cerr << "navfeat run: --speak: espeak-ng is not installed (scripts/setup --peers "
                   "installs it); printing only\n";
      return;
    }
    pipe_ = popen("espeak-ng 2> /dev/null", "w");
    if (!pipe_) std::cerr << "navfeat run: --speak: cannot start espeak-ng; printing only\n";
  }
  ~Speaker() {
    if (pipe_) pclose(pipe_);
  }
  void Say(const std::string& text) {
    if (!pipe_) return;
    std::fputs((text + "\n").c_str(), pipe_);
    std::fflush(pipe_);
  }

 private:
  FILE* pipe_ = nullptr;
};

void WritePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> png;
  cv::imencode(".png", img, png);
  common::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

void Run(const RunArgs& a) {
  if (a.log_path.empty() == a.map_path.empty()) {
    throw common::Error("navfeat run: give either --map (simulation) or --log (replay)");
  }
  if (!a.log_path.empty() && !a.labels_path.empty()) {
    throw common::Error("navfeat run: --labels go with --map (a log has no labels)");
  }
  NetworkDetectorOptions dopt;
  dopt.threshold = a.threshold;
  dopt.threads = a.threads;
  if (!a.model.empty()) dopt.kind = ParseKnownModelKind(a.model);
  NetworkDetector detector(a.weights_path, dopt);

  PipelineOptions options;
  options.detect_interval_s = a.detect_interval_s;
  options.explored = a.explored;
  options.max_time_s = a.max_time_s;
  options.tracker.support = ParseTrackSupport(a.track_support);
  options.tracker.link = ParseTrackLink(a.track_link);
  options.anchor = ParseAnchor(a.anchor);
  Speaker speaker(a.speak);
  const FrameCallback narrate = [&](const PipelineFrame& f) {
    for (const Sentence& s : f.sentences) {
      // A log's clock is Unix time: its sentences are stamped from the log's first scan.
      const double origin_s = a.log_path.empty() ? 0.0 : f.start_time_s;
      if (!a.quiet) std::cout << FormatSentence(s, origin_s) << std::endl;
      speaker.Say(s.text);
    }
  };
  RunResult run;
  if (!a.map_path.empty()) {
    SimSource src;
    src.map_yaml = a.map_path;
    src.labels_path = a.labels_path;
    src.trajectory = a.trajectory;
    src.seed = a.seed;
    run = RunSimulation(src, detector, options, narrate);
  } else {
    run = RunLog(a.log_path, detector, options, narrate);
  }

  std::filesystem::create_directories(a.out_dir);
  std::vector<LabelPoint> labels;
  FeatureMatch match;
  const bool scored = run.labels.has_value();
  if (scored) {
    labels = LabelsInMapFrame(run);
    match = MatchFeatures(run.features, labels);
  }
  common::WriteFileAtomically(
      a.out_dir + "/features.json",
      FeatureMapJson(run, scored ? &labels : nullptr, scored ? &match : nullptr));
  WritePng(a.out_dir + "/run.png",
           RenderRun(run, scored ? &labels : nullptr, scored ? &match : nullptr));

  const PipelineStats& st = run.stats;
  std::ostringstream sum;
  sum << std::fixed << std::setprecision(1) << "navfeat run: " << detector.Name() << ", "
      << st.duration_s << " s of run in " << st.wall_s << " s wall (" << st.real_time_factor()
      << "x real time): " << st.scans << " scans, " << st.detector_frames << " detector frames, "
      << st.detections << " detections, " << run.features.size() << " tracked features, "
      << st.sentences << " sentences\n";
  sum << std::setprecision(2) << "  thresholds on P(class):";
  for (int c = 0; c < 3; ++c) {
    sum << " " << common::map::ToString(static_cast<FeatureClass>(c)) << " "
        << detector.thresholds()[c] << (c < 2 ? "," : "");
  }
  sum << (a.threshold ? " (--threshold)\n" : " (the weights file's)\n");
  sum << "  track support: " << TrackSupportName(options.tracker.support)
      << " (features reported once confirmed)\n";
  sum << "  wall s: sim " << st.sim_wall_s << ", slam " << st.slam_wall_s << ", local map "
      << st.input_wall_s << ", detector " << st.detect_wall_s << ", tracking " << st.track_wall_s
      << "\n";
  if (scored) {
    sum << "  vs labels (0.5 m, misses only among labels seen):";
    for (int c = 0; c < 3; ++c) {
      sum << " " << common::map::ToString(static_cast<FeatureClass>(c)) << " tp " << match.tp[c]
          << " fp " << match.fp[c] << " fn " << match.fn[c] << (c < 2 ? ";" : "\n");
    }
  }
  if (a.explored) sum << "  explored pass: " << run.explored_features.size() << " features\n";
  sum << "  wrote " << a.out_dir << "/features.json, " << a.out_dir << "/run.png\n";
  if (!a.quiet) std::cout << sum.str();
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run the detector online: simulator (or CARMEN log) + SLAM + detection + tracking "
      "+ narration");
  cmd->footer(
      "Prints timestamped sentences ('[12.30 s] open-room on the left') as the robot drives,\n"
      "then writes DIR/features.json (the tracked feature map, SLAM map frame; with --labels\n"
      "also the score) and DIR/run.png (SLAM map, trajectory, features: closed-room green,\n"
      "open-room blue, corridor purple; with --labels false positives x, missed labels o,\n"
      "matched within 0.5 m). Details: docs/runtime.md.");
  cmd->add_option("--map", a->map_path, "map_server YAML to simulate in")->check(CLI::ExistingFile);
  cmd->add_option("--labels", a->labels_path, "labels of the map (doors, scoring)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--log", a->log_path, "replay this CARMEN log instead of simulating")
      ->check(CLI::ExistingFile);
  cmd->add_option("--weights", a->weights_path, "network weights (.nvw, navfeat train)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", a->model,
                  "laser | map | combined (default: the kind recorded in the weights)")
      ->check(CLI::IsMember({"laser", "map", "combined"}));
  cmd->add_option("--trajectory", a->trajectory,
                  "auto | every-edge | coverage | waypoint file (docs/sim.md)")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "simulation seed (doors, noise)")->capture_default_str();
  cmd->add_option("--threshold", a->threshold,
                  "one detection threshold on P(class) for every class (default: the weights "
                  "file's per-class thresholds, else 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--track-support", a->track_support, kTrackSupportHelp)->capture_default_str();
  cmd->add_option("--track-link", a->track_link, kTrackLinkHelp)->capture_default_str();
  cmd->add_option("--anchor", a->anchor, kAnchorHelp)->capture_default_str();
  cmd->add_option("--detect-interval", a->detect_interval_s,
                  "detect at every SLAM map update and at least this often, s (0: updates only)")
      ->capture_default_str();
  cmd->add_option("--max-time", a->max_time_s, "stop after this much run time, s (0: all)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads,
                  "network threads (1 keeps the run predictable on a busy machine: idle OpenMP "
                  "threads spin; 0: OpenMP's default)")
      ->capture_default_str();
  cmd->add_flag("--explored", a->explored,
                "also run the explored pass (the same frames on the final SLAM map)");
  cmd->add_option("--out", a->out_dir, "output folder")->capture_default_str();
  cmd->add_flag("--speak", a->speak, "speak the sentences with espeak-ng (if installed)");
  cmd->add_flag("--quiet", a->quiet, "print nothing");
  cmd->callback([a]() { Run(*a); });
}

}  // namespace navfeat::infer
