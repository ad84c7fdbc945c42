#include "infer/eval/commands.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "common/atomic_file.h"
#include "common/cli_util.h"
#include "common/error.h"
#include "dataset/loader.h"
#include "dataset/show.h"
#include "infer/eval/calibrate.h"
#include "infer/eval/classical.h"
#include "infer/eval/detect_command.h"
#include "infer/eval/detector_args.h"
#include "infer/eval/diagnose.h"
#include "infer/eval/experiment.h"
#include "infer/eval/frames.h"
#include "infer/eval/report.h"
#include "infer/eval/tables.h"
#include "infer/eval/threshold_views.h"
#include "nn/network.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {
namespace {

using common::Error;

void AddDetectorOptions(CLI::App* c, DetectorArgs& a) {
  c->add_option("--weights", a.weights, "network weights (.nvw) for --detector network");
  c->add_option("--detector", a.detector, "network | classical")
      ->check(CLI::IsMember({"network", "classical"}))
      ->capture_default_str();
  c->add_option("--model", a.model,
                "laser | map | combined: the kind of a one-branch weights file that does not "
                "record it");
  c->add_option("--threshold", a.threshold,
                "one operating point on P(class) for every class (default: the per-class "
                "thresholds the weights file records, else 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--set", a.set,
                "classical detector option KEY=VALUE (repeatable): " + ClassicalSettingsHelp());
}

std::optional<float> AsFloat(const std::optional<double>& v) {
  return v ? std::optional<float>(static_cast<float>(*v)) : std::nullopt;
}

const char kAlignHelp[] =
    "how tracked features reach the labels' frame (infer/alignment.h): local (per place, by "
    "the nearest scan's SLAM and true poses: SLAM drift is not scored as detection error) "
    "or global (one world_from_map for the run, the SLAM origin's)";

std::optional<common::map::Split> ParseSplit(const std::string& s) {
  if (s == "all") return std::nullopt;
  const std::optional<common::map::Split> v = common::map::SplitFromString(s);
  if (!v) throw Error("--split " + s + ": expected train, val, test or all");
  return v;
}

void Progress(size_t done, size_t total, const char* what) {
  if (done == total || done % 50 == 0) {
    std::cerr << "\r" << what << " " << done << " / " << total << std::flush;
    if (done == total) std::cerr << "\n";
  }
}

struct FramesArgs {
  std::string data, split = "test", out, name;
  size_t stride = 1, max_frames = 0;
  DetectorArgs det;
};

// The options of a command over a dataset split's frames (eval frames, eval diagnose).
void AddFramesOptions(CLI::App* c, FramesArgs& a) {
  c->add_option("--data", a.data, "dataset folder")->required();
  c->add_option("--split", a.split, "train | val | test | all")->capture_default_str();
  c->add_option("--out", a.out, "output folder")->required();
  c->add_option("--name", a.name, "the detector's name in the tables");
  c->add_option("--stride", a.stride, "every N-th frame")->capture_default_str();
  c->add_option("--max-frames", a.max_frames, "at most N frames (0: all)")->capture_default_str();
  AddDetectorOptions(c, a.det);
}

// The frames of a split; an error when there are none.
std::vector<size_t> SplitFrames(const dataset::Dataset& data, const std::string& split_name) {
  const std::vector<size_t> frames = dataset::FramesOfSplit(data, ParseSplit(split_name));
  if (frames.empty()) {
    throw common::FileError(data.dir(), "split " + split_name, "no frames in this split");
  }
  return frames;
}

// Every frame of the split through the detector at threshold 0 (all its detections).
FrameEvaluation EvaluateSplit(const std::string& data_dir, const std::string& split_name,
                              const DetectorArgs& det, size_t stride, size_t max_frames,
                              FrameEvalOptions* options, std::string* name) {
  const dataset::Dataset data(data_dir);
  const std::vector<size_t> frames = SplitFrames(data, split_name);
  std::unique_ptr<FeatureDetector> d = MakeDetector(det, 0.0f);
  if (name->empty()) *name = d->Name();
  options->observability = ObservabilityFor(*d);
  options->stride = stride;
  options->max_frames = max_frames;
  return EvaluateFrames(data, frames, *d, *options,
                        [](size_t done, size_t total) { Progress(done, total, "frames"); });
}

std::string ThresholdsText(const nn::ClassThresholds& t) {
  std::string s;
  for (int k = 0; k < kNumClasses; ++k) {
    s += std::string(k ? ", " : "") + common::map::ToString(static_cast<FeatureClass>(k)) + " " +
         FormatMetric(t[k]);
  }
  return s;
}

void RunFrames(const FramesArgs& a) {
  std::string name = a.name;
  FrameEvalOptions o;
  const FrameEvaluation e =
      EvaluateSplit(a.data, a.split, a.det, a.stride, a.max_frames, &o, &name);
  const nn::ClassThresholds op = OperatingPoint(a.det);
  ClassCounts at, at_observable;
  std::array<int64_t, kNumClasses> ignored{};
  nlohmann::json classes, curves, thresholds, observable_classes;
  for (int k = 0; k < kNumClasses; ++k) {
    const FeatureClass c = static_cast<FeatureClass>(k);
    const char* cname = common::map::ToString(c);
    at[k] = e.matches.At(c, op[k]);
    at_observable[k] = e.observable_matches.At(c, op[k]);
    ignored[k] = e.observable_matches.IgnoredAt(c, op[k]);
    nlohmann::json oj = CountsJson(at_observable[k]);
    oj["labels"] = e.observable_matches.labels(c);
    oj["unobservable_labels"] = e.unobservable[k];
    oj["ignored_detections"] = ignored[k];
    observable_classes[cname] = oj;
    nlohmann::json j = CountsJson(at[k]);
    j["labels"] = e.matches.labels(c);
    j["collided_labels"] = e.collided[k];
    j["threshold"] = op[k];
    const std::vector<PrPoint> curve = SweepThresholds(e.matches, c);
    nlohmann::json cj = nlohmann::json::array();
    for (const PrPoint& p : curve) {
      cj.push_back({{"threshold", p.threshold},
                    {"tp", p.counts.tp},
                    {"fp", p.counts.fp},
                    {"fn", p.counts.fn}});
    }
    classes[cname] = j;
    curves[cname] = cj;
    thresholds[cname] = op[k];
    WritePrCurvePng(a.out + "/pr_" + cname + ".png", curve, op[k],
                    name + " " + a.split + ": " + cname);
  }
  const nlohmann::json out = {
      {"experiment", "frames"},
      {"detector", name},
      {"data", a.data},
      {"split", a.split},
      {"frames", e.frames},
      {"threshold", thresholds},
      {"match_radius_m", o.match.radius_m},
      {"detect_s_per_frame", e.frames ? e.detect_seconds / e.frames : 0},
      {"classes", classes},
      {"pr_curve", curves},
      {"observable",
       {{"observed_in", dataset::ObservedInName(o.observability.observed_in)},
        {"input_size_px", o.observability.input.size_px},
        {"crop_m", o.observability.input.crop_m},
        {"radius_m", o.observability.rule.radius_m},
        {"min_known_fraction", o.observability.rule.min_known_fraction},
        {"classes", observable_classes}}}};
  common::WriteFileAtomically(a.out + "/frames.json", out.dump(1) + "\n");
  const std::string table =
      MetricsTable(at) + "\nAll labels in view vs observable labels (dataset/observability.h, " +
      dataset::ObservedInName(o.observability.observed_in) + " input, " +
      std::to_string(o.observability.input.size_px) +
      " px; the observable score drops unobservable labels and the detections that match only "
      "them):\n\n" +
      AllVsObservableTable(at, at_observable, e.unobservable, ignored);
  common::WriteFileAtomically(a.out + "/frames.md", "Experiment One, " + name + ", split " +
                                                        a.split + ", " + std::to_string(e.frames) +
                                                        " frames, thresholds " +
                                                        ThresholdsText(op) + "\n\n" + table);
  std::cout << table;
}

struct DiagnoseArgs : FramesArgs {
  std::string maps, labels;
  size_t gallery = 12;
};

// The labels folder that locates a dataset's maps: --labels, else the generated validation
// maps' (DATA/val-maps/labels), else the shipped labels/ (generation.json records map names,
// not folders).
std::string DefaultLabelsDir(const DiagnoseArgs& a) {
  if (!a.labels.empty() || !a.maps.empty()) return a.labels;
  const std::filesystem::path val = std::filesystem::path(a.data) / "val-maps" / "labels";
  return std::filesystem::is_directory(val) ? val.string() : "labels";
}

void RunDiagnose(const DiagnoseArgs& a) {
  const dataset::Dataset data(a.data);
  const std::vector<size_t> frames = SplitFrames(data, a.split);
  std::unique_ptr<FeatureDetector> detector = MakeDetector(a.det, 0.0f);
  const std::string name = a.name.empty() ? detector->Name() : a.name;
  DiagnoseOptions o;
  o.thresholds = OperatingPoint(a.det);
  o.observability = ObservabilityFor(*detector);
  o.stride = a.stride;
  o.max_frames = a.max_frames;
  MapCatalog maps(DefaultLabelsDir(a), a.maps);
  const Diagnosis d = Diagnose(
      data, frames, *detector, [&](const std::string& m) -> const auto& { return maps.Get(m); }, o,
      [](size_t done, size_t total) { Progress(done, total, "frames"); });
  const std::vector<DiagnosedCase> worst = WorstCases(d, a.gallery);
  std::filesystem::create_directories(a.out);
  const std::string md = DiagnosisMarkdown(
      d, "Diagnosis, " + name + ", " + a.data + " split " + a.split + ", " +
             std::to_string(d.frames) + " frames, thresholds " + ThresholdsText(o.thresholds) +
             ", observability: " + dataset::ObservedInName(o.observability.observed_in) +
             " input at " + std::to_string(o.observability.input.size_px) + " px");
  common::WriteFileAtomically(a.out + "/diagnose.md", md);
  nlohmann::json j = DiagnosisJson(d, worst);
  j["detector"] = name;
  j["data"] = a.data;
  j["split"] = a.split;
  for (int k = 0; k < kNumClasses; ++k) {
    j["threshold"][common::map::ToString(static_cast<FeatureClass>(k))] = o.thresholds[k];
  }
  j["observed_in"] = dataset::ObservedInName(o.observability.observed_in);
  common::WriteFileAtomically(a.out + "/diagnose.json", j.dump(1) + "\n");
  dataset::WriteFramePng(a.out + "/gallery.png", RenderGallery(data, worst, *detector, o));
  std::cout << md;
}

std::vector<std::string> ExpandLabels(const std::vector<std::string>& in) {
  std::vector<std::string> out;
  for (const std::string& p : in) {
    if (std::filesystem::is_directory(p)) {
      std::vector<std::string> files;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

struct ThresholdsArgs {
  std::string data, split = "all", out, grid = "0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,0.95";
  std::vector<std::string> labels;
  int runs = 2, threads = 1;
  uint64_t seed = 1;
  double max_time_s = 0.0;
  bool verify = true;
  std::string track_support = TrackSupportName(TrackSupport());
  std::string track_link = TrackLinkName(TrackerOptions().link);
  std::string anchor = AnchorName(PipelineOptions().anchor);
  std::string align = "local";
  DetectorArgs det;
};

// Warns on stderr for every class that kept 0.5.
void WarnUncalibrated(const ChosenThresholds& c) {
  for (FeatureClass k : c.uncalibrated) {
    std::cerr << "eval thresholds: warning: " << common::map::ToString(k)
              << ": no threshold tried gives a true positive; kept 0.5 (not calibrated)\n";
  }
}

// Frames mode: per class, the best-F1 threshold of the PR sweep on validation frames.
nn::ClassThresholds ChooseOnFrames(const ThresholdsArgs& a) {
  std::string name;
  FrameEvalOptions o;
  const FrameEvaluation e = EvaluateSplit(a.data, a.split, a.det, 1, 0, &o, &name);
  const ChosenThresholds c = eval::ChooseOnFrames(e.matches);
  WarnUncalibrated(c);
  ClassCounts before, after;
  for (int k = 0; k < kNumClasses; ++k) {
    before[k] = e.matches.At(static_cast<FeatureClass>(k), kDefaultThreshold);
    after[k] = e.matches.At(static_cast<FeatureClass>(k), c.thresholds[k]);
  }
  std::cout << name << " on " << a.data << " (split " << a.split << ", " << e.frames
            << " frames)\n\nat 0.5:\n\n"
            << MetricsTable(before) << "\nat the chosen thresholds ("
            << ThresholdsText(c.thresholds) << "):\n\n"
            << MetricsTable(after);
  return c.thresholds;
}

// Tracked mode: simulated runs of the labelled maps with the tracker (unexplored pass, as
// Experiment Two), one tracker per grid threshold over one network evaluation per frame;
// per class, the grid threshold of the best F1 of the counts summed over the runs. The
// tracker mixes classes (a cluster takes its highest mean P(class)), so the chosen
// combination is then run once more and reported as it is (unless --no-verify).
std::vector<MapExperimentResult> RunThresholdViews(const ThresholdsArgs& a,
                                                   const std::vector<nn::ClassThresholds>& ts) {
  float floor = 1.0f;
  for (const nn::ClassThresholds& t : ts)
    floor = std::min(floor, *std::min_element(t.begin(), t.end()));
  std::vector<std::shared_ptr<SharedDetections>> shared;
  std::vector<std::vector<std::unique_ptr<ThresholdView>>> views(a.threads);
  DetectorSets sets(a.threads);
  for (int w = 0; w < a.threads; ++w) {
    shared.push_back(std::make_shared<SharedDetections>(MakeDetector(a.det, floor)));
    for (const nn::ClassThresholds& t : ts) {
      views[w].push_back(std::make_unique<ThresholdView>(shared.back(), t));
      sets[w].push_back(views[w].back().get());
    }
  }
  MapExperimentOptions o;
  o.runs = a.runs;
  o.first_seed = a.seed;
  o.explored = false;
  o.score.split = ParseSplit(a.split);
  o.pipeline.max_time_s = a.max_time_s;
  o.pipeline.tracker.support = ParseTrackSupport(a.track_support);
  o.pipeline.tracker.link = ParseTrackLink(a.track_link);
  o.pipeline.anchor = ParseAnchor(a.anchor);
  o.score.alignment = ParseAlignment(a.align);
  return RunMapExperiments(ExpandLabels(a.labels), sets, o,
                           [](int done, int total, const MapRunRecord& rec) {
                             std::cerr << "\rrun " << done << " / " << total << " ("
                                       << std::filesystem::path(rec.labels_path).stem().string()
                                       << " seed " << rec.seed << ")" << std::flush;
                             if (done == total) std::cerr << "\n";
                           });
}

std::string TrackedRow(const std::string& label, const MapExperimentResult& r) {
  std::string row = "| " + label;
  for (int k = 0; k < kNumClasses; ++k) {
    const Counts& c = r.unexplored_summary[k].total;
    row += " | " + FormatMetric(c.tp ? c.f1() : 0.0) + " (" + std::to_string(c.tp) + " / " +
           std::to_string(c.fp) + " / " + std::to_string(c.fn) + ")";
  }
  return row + " |\n";
}

nn::ClassThresholds ChooseOnRuns(const ThresholdsArgs& a) {
  if (a.threads < 1) throw Error("--threads must be >= 1");
  const std::vector<float> grid = ParseThresholdGrid(a.grid);
  std::vector<nn::ClassThresholds> uniform;
  for (float t : grid) uniform.push_back({t, t, t});
  const std::vector<MapExperimentResult> results = RunThresholdViews(a, uniform);
  std::string table =
      "| threshold | closed_room F1 (TP / FP / FN) | open_room | corridor |\n"
      "|---:|---|---|---|\n";
  for (size_t g = 0; g < grid.size(); ++g) table += TrackedRow(FormatMetric(grid[g]), results[g]);
  const ChosenThresholds c = ChooseOnGrid(grid, results);
  WarnUncalibrated(c);
  const nn::ClassThresholds& chosen = c.thresholds;
  if (a.verify) table += TrackedRow("chosen", RunThresholdViews(a, {chosen})[0]);
  std::cout << "network " << a.det.weights << ", tracked (unexplored), " << results[0].maps.size()
            << " maps x " << a.runs << " seeds, split " << a.split << ", track support "
            << TrackSupportName(ParseTrackSupport(a.track_support)) << ", track link "
            << TrackLinkName(ParseTrackLink(a.track_link)) << ", anchor "
            << AnchorName(ParseAnchor(a.anchor)) << ", " << a.align
            << " alignment, counts summed over the runs"
            << (a.verify ? "; last row: the chosen thresholds" : "") << ":\n\n"
            << table;
  return chosen;
}

// Per class, a detection threshold chosen on validation data, written with the weights.
void RunThresholds(const ThresholdsArgs& a) {
  if (a.det.weights.empty()) {
    throw Error("eval thresholds: --weights FILE (.nvw) is required (networks only)");
  }
  if (a.data.empty() == a.labels.empty()) {
    throw Error("eval thresholds: give --data (validation frames) or --labels (validation maps)");
  }
  const nn::ClassThresholds chosen = a.data.empty() ? ChooseOnRuns(a) : ChooseOnFrames(a);
  WriteWithThresholds(a.det.weights, a.out, chosen, a.data.empty(),
                      a.det.model.empty() ? ModelKind::kUnknown : ParseKnownModelKind(a.det.model));
  std::cout << "\nchosen (" << (a.data.empty() ? "tracked" : "frame")
            << " thresholds): " << ThresholdsText(chosen) << "\nwrote " << a.out << "\n";
}

struct MapArgs {
  std::vector<std::string> labels, detectors;
  std::string split = "test", out, name, trajectory = "coverage";
  std::vector<std::string> track_support = {TrackSupportName(TrackSupport())};
  std::string track_link = TrackLinkName(TrackerOptions().link);
  std::string anchor = AnchorName(PipelineOptions().anchor);
  std::string align = "local";
  int runs = 30, threads = 1;
  uint64_t seed = 1;
  double max_time_s = 0.0;
  bool no_explored = false, only_final = false;
  double plain_wall_margin_m = MapScoreOptions().plain_wall_margin_m;
  DetectorArgs det;
};

// `thresholds`: the network's per-class thresholds (none for the classical detector).
void WriteMapResult(const MapExperimentResult& r, const MapExperimentOptions& o, const MapArgs& a,
                    const std::string& name, const std::optional<nn::ClassThresholds>& thresholds,
                    const std::string& dir) {
  nlohmann::json j = ExperimentJson(r, o, name);
  if (thresholds) {
    for (int k = 0; k < kNumClasses; ++k) {
      j["thresholds"][common::map::ToString(static_cast<FeatureClass>(k))] = (*thresholds)[k];
    }
  }
  common::WriteFileAtomically(dir + "/map.json", j.dump(1) + "\n");
  std::string md =
      "Map-level (tracked), " + name +
      (thresholds ? " (thresholds " + ThresholdsText(*thresholds) + ")" : "") + ", track support " +
      TrackSupportName(o.pipeline.tracker.support) + ", track link " +
      TrackLinkName(o.pipeline.tracker.link) + ", anchor " + AnchorName(o.pipeline.anchor) + ", " +
      ToString(o.score.alignment) + " alignment, split " + a.split + ", " + std::to_string(a.runs) +
      " seeds from " + std::to_string(a.seed) + ", " + std::to_string(r.maps.size()) +
      " maps, mean ± std over seeds" +
      (r.ended_early
           ? "; " + std::to_string(r.ended_early) + " of " + std::to_string(r.runs.size()) +
                 " runs ended early (robot stuck: scored until then)"
           : std::string()) +
      "\n\n" + "Unexplored:\n\n" + SummaryTable(r.unexplored_summary) + "\n" +
      PlainWallLine(r.unexplored_walls) + "\n";
  if (o.explored) {
    md += "\nExplored:\n\n" + SummaryTable(r.explored_summary) + "\n" +
          PlainWallLine(r.explored_walls) + "\n";
  }
  common::WriteFileAtomically(dir + "/map.md", md);
  std::cout << md;
}

// The --track-support list, parsed; a rule given twice (also in another spelling) is an
// error.
std::vector<TrackSupport> ParseTrackSupportList(const std::vector<std::string>& list) {
  if (list.empty()) throw Error("--track-support: at least one rule expected");
  std::vector<TrackSupport> rules;
  for (const std::string& text : list) {
    const TrackSupport r = ParseTrackSupport(text);
    if (std::find(rules.begin(), rules.end(), r) != rules.end()) {
      throw Error("--track-support: " + TrackSupportName(r) + " given twice");
    }
    rules.push_back(r);
  }
  return rules;
}

void RunMap(const MapArgs& a) {
  if (a.threads < 1) throw Error("--threads must be >= 1");
  if (!(a.plain_wall_margin_m >= 0)) throw Error("--plain-wall-margin-m must be >= 0");
  // The detectors under test and their output folders: one (--weights / --detector, OUT)
  // or a list (--detectors, OUT/<name>); with several --track-support rules, each detector
  // under each rule (OUT[/<name>]/<rule>).
  std::vector<NamedDetector> list;
  if (a.detectors.empty()) {
    list.push_back({a.name, a.det});
  } else {
    if (!a.det.weights.empty() || !a.name.empty() || !a.det.model.empty() ||
        a.det.detector != "network") {
      throw Error("--detectors replaces --weights, --detector, --model and --name");
    }
    list = ParseDetectorList(a.detectors, a.det);
  }
  const std::vector<TrackSupport> rules = ParseTrackSupportList(a.track_support);
  const size_t num_rules = rules.size();
  MapExperimentOptions o;
  o.runs = a.runs;
  o.first_seed = a.seed;
  o.trajectory = a.trajectory;
  o.explored = !a.no_explored;
  o.score.split = ParseSplit(a.split);
  o.score.only_final = a.only_final;
  o.score.alignment = ParseAlignment(a.align);
  o.score.plain_wall_margin_m = a.plain_wall_margin_m;
  o.pipeline.max_time_s = a.max_time_s;
  o.pipeline.tracker.support = rules[0];
  o.pipeline.tracker.link = ParseTrackLink(a.track_link);
  o.pipeline.anchor = ParseAnchor(a.anchor);
  // One detector set per worker (a detector is not shared between threads). Several rules:
  // the detector runs once per frame (SharedDetections) and feeds one lane per rule at its
  // own operating point, each lane with its own tracker.
  std::vector<std::vector<std::unique_ptr<FeatureDetector>>> owned(a.threads);
  std::vector<std::vector<std::unique_ptr<ThresholdView>>> views(a.threads);
  std::vector<std::string> base_names;
  DetectorSets sets(a.threads);
  for (int w = 0; w < a.threads; ++w) {
    for (const NamedDetector& d : list) {
      if (num_rules == 1) {
        owned[w].push_back(MakeDetector(d.args, AsFloat(d.args.threshold)));
        sets[w].push_back(owned[w].back().get());
        if (w == 0) base_names.push_back(sets[0].back()->Name());
        continue;
      }
      const nn::ClassThresholds op = TrackedOperatingPoint(d.args);
      auto shared = std::make_shared<SharedDetections>(
          MakeDetector(d.args, *std::min_element(op.begin(), op.end())));
      if (w == 0) base_names.push_back(shared->Name());
      for (const TrackSupport& rule : rules) {
        views[w].push_back(std::make_unique<ThresholdView>(shared, op));
        sets[w].push_back(views[w].back().get());
        if (w == 0) {
          TrackerOptions t = o.pipeline.tracker;
          t.support = rule;
          o.pipeline.detector_trackers.push_back(t);
        }
      }
    }
  }
  const std::vector<MapExperimentResult> results = RunMapExperiments(
      ExpandLabels(a.labels), sets, o, [](int done, int total, const MapRunRecord& rec) {
        std::cerr << "run " << done << " / " << total << ": "
                  << std::filesystem::path(rec.labels_path).stem().string() << " seed " << rec.seed
                  << " (" << rec.stats.detector_frames << " detector frames, "
                  << FormatMetric(rec.stats.duration_s, 0) << " s simulated, "
                  << FormatMetric(rec.stats.cpu_s, 1) << " s CPU, "
                  << FormatMetric(rec.stats.wall_s, 1) << " s wall)"
                  << (rec.ended_early.empty() ? "" : " ended early: " + rec.ended_early) << "\n";
      });
  for (size_t d = 0; d < list.size(); ++d) {
    const std::string name = list[d].name.empty() ? base_names[d] : list[d].name;
    const std::string dir = a.detectors.empty() ? a.out : a.out + "/" + list[d].name;
    std::optional<nn::ClassThresholds> thresholds;
    if (list[d].args.detector == "network") thresholds = TrackedOperatingPoint(list[d].args);
    for (size_t k = 0; k < num_rules; ++k) {
      MapExperimentOptions ok = o;
      ok.pipeline.tracker.support = rules[k];
      WriteMapResult(results[d * num_rules + k], ok, a, name, thresholds,
                     num_rules == 1 ? dir : dir + "/" + TrackSupportName(rules[k]));
    }
  }
  std::cerr << "eval map: " << list.size() << " detector(s) x " << num_rules
            << " track support rule(s), " << results[0].runs.size() << " runs, "
            << FormatMetric(results[0].cpu_s, 0) << " s CPU, " << FormatMetric(results[0].wall_s, 0)
            << " s wall on " << a.threads << " worker(s)\n";
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  RegisterDetectCommand(app);  // first: `navfeat --help` lists it right after `run`
  CLI::App* group = common::GetOrAddGroup(
      app, "eval", "Evaluate detectors: the paper's experiments (docs/benchmarks.md)");

  auto fa = std::make_shared<FramesArgs>();
  CLI::App* f = group->add_subcommand(
      "frames",
      "Experiment One: run a detector on every frame of a dataset split (no augmentation, "
      "no tracking) and score it per class: a detection matches an unmatched label of its "
      "class within 0.5 m, one-to-one, greedy by probability; labels are those in the "
      "8 x 8 m view (same-cell labels included). Writes OUT/frames.json, OUT/frames.md and "
      "OUT/pr_<class>.png (precision-recall over the threshold).");
  AddFramesOptions(f, *fa);
  f->callback([fa] { RunFrames(*fa); });

  auto da = std::make_shared<DiagnoseArgs>();
  CLI::App* dg = group->add_subcommand(
      "diagnose",
      "Why a detector misses and fires falsely, per class: Experiment One's frames and "
      "matching at the operating point; for every false positive and false negative what "
      "stands there in the map (a label within 0.6 m, a confusion with another class, a "
      "recess, a plain wall, other wall shapes, clutter, open space: rules in "
      "infer/eval/diagnose.h), its distance from the robot and (misses) whether the label "
      "was observable in the model's input; a confusion table labels vs the most probable "
      "detection within 0.5 m. Writes OUT/diagnose.md, OUT/diagnose.json and OUT/gallery.png "
      "(the worst cases on the model's GMap and laser inputs).");
  AddFramesOptions(dg, *da);
  dg->add_option("--maps", da->maps,
                 "folder of the dataset's map YAMLs (<map name>.yaml); default: the map each "
                 "labels file of --labels names");
  dg->add_option("--labels", da->labels,
                 "folder of the dataset's labels files (<map name>.yaml), used to find the maps; "
                 "default: DATA/val-maps/labels if present, else labels/");
  dg->add_option("--gallery", da->gallery,
                 "cases per kind in gallery.png: the most probable false positives and the "
                 "false negatives with the lowest predicted probability")
      ->capture_default_str();
  dg->callback([da] { RunDiagnose(*da); });

  auto ta = std::make_shared<ThresholdsArgs>();
  CLI::App* th = group->add_subcommand(
      "thresholds",
      "Choose a network's detection threshold per class on validation data and write the "
      "weights again with them; `navfeat run` and `navfeat eval` then use them by default. "
      "With --labels (validation maps): the best tracked F1 of simulated runs (Experiment "
      "Two's unexplored pass, one tracker per --grid threshold over one network pass), the "
      "runtime's operating point. With --data (validation frames): the best frame F1 "
      "(Experiment One's matching, 0.05..0.95 in steps of 0.01). Ties go to the higher "
      "threshold. Choose on data the reported results do not come from.");
  th->add_option("--labels", ta->labels, "validation labels files or folders (tracked mode)");
  th->add_option("--data", ta->data, "validation dataset folder (frames mode)");
  th->add_option("--split", ta->split, "train | val | test | all")->capture_default_str();
  th->add_option("--weights", ta->det.weights, "network weights (.nvw)")->required();
  th->add_option("--model", ta->det.model, "laser | map | combined, for a file without its kind");
  th->add_option("--out", ta->out, "weights file to write (may be --weights itself)")->required();
  th->add_option("--grid", ta->grid, "tracked mode: thresholds tried, comma-separated")
      ->capture_default_str();
  th->add_option("--runs", ta->runs, "tracked mode: seeds")->capture_default_str();
  th->add_option("--seed", ta->seed, "tracked mode: first seed")->capture_default_str();
  th->add_option("--threads", ta->threads, "tracked mode: worker threads (runs in parallel)")
      ->capture_default_str();
  th->add_flag(
      "--no-verify", [ta](int64_t) { ta->verify = false; },
      "tracked mode: skip the second pass that runs the chosen thresholds together");
  th->add_option("--max-time-s", ta->max_time_s,
                 "tracked mode: stop each run at this time (0: whole run)")
      ->capture_default_str();
  th->add_option(
        "--track-support", ta->track_support,
        std::string("tracked mode: the rule the thresholds are chosen under, ") + kTrackSupportHelp)
      ->capture_default_str();
  th->add_option(
        "--track-link", ta->track_link,
        std::string("tracked mode: the links the thresholds are chosen under, ") + kTrackLinkHelp)
      ->capture_default_str();
  th->add_option("--anchor", ta->anchor, std::string("tracked mode: ") + kAnchorHelp)
      ->capture_default_str();
  th->add_option("--align", ta->align, std::string("tracked mode: ") + kAlignHelp)
      ->capture_default_str();
  th->callback([ta] { RunThresholds(*ta); });

  auto ma = std::make_shared<MapArgs>();
  CLI::App* m = group->add_subcommand(
      "map",
      "Experiments Two / Three(a): drive every labelled map along a coverage trajectory "
      "with SLAM, the detector and the tracker (unexplored), then again over the built map "
      "(explored); score the tracked feature map against the labels seen (0.5 m, "
      "one-to-one), per seed summed over the maps; mean ± std over --runs seeds. Writes "
      "OUT/map.json and OUT/map.md; with --detectors, one simulation and SLAM per run "
      "feeds every detector listed and each writes OUT/<name>/map.json and map.md.");
  m->add_option("--labels", ma->labels, "labels files or folders (their maps from `map:`)")
      ->required();
  m->add_option("--runs", ma->runs, "seeds (the paper: 30)")->capture_default_str();
  m->add_option("--seed", ma->seed, "first seed")->capture_default_str();
  m->add_option("--split", ma->split, "score labels / features in: train | val | test | all")
      ->capture_default_str();
  m->add_option("--trajectory", ma->trajectory, "coverage | every-edge | auto | FILE")
      ->capture_default_str();
  m->add_option("--max-time-s", ma->max_time_s, "stop each run at this time (0: whole run)")
      ->capture_default_str();
  m->add_flag("--no-explored", ma->no_explored, "skip the explored pass");
  m->add_flag("--only-final", ma->only_final,
              "score only features that left the view (not those live at the run's end)");
  m->add_option("--out", ma->out, "output folder")->required();
  m->add_option("--name", ma->name, "the detector's name in the tables");
  m->add_option("--detectors", ma->detectors,
                "several detectors on the same runs, comma-separated: classical or NAME=WEIGHTS "
                "(NAME laser, map or combined is also the kind the file must hold), e.g. "
                "laser=weights/laser.nvw,map=weights/map.nvw,classical; replaces --weights, "
                "--detector, --model, --name")
      ->delimiter(',');
  m->add_option("--track-support", ma->track_support,
                std::string(kTrackSupportHelp) +
                    "; several, comma-separated: every detector under each rule on the same "
                    "runs (one detector pass per frame), written to OUT[/<name>]/<rule>/")
      ->delimiter(',')
      ->capture_default_str();
  m->add_option("--track-link", ma->track_link, kTrackLinkHelp)->capture_default_str();
  m->add_option("--anchor", ma->anchor, kAnchorHelp)->capture_default_str();
  m->add_option("--align", ma->align, kAlignHelp)->capture_default_str();
  m->add_option("--plain-wall-margin-m", ma->plain_wall_margin_m,
                "closed rooms on plain walls (map.md): wall seen and closed-room features "
                "count only farther than this from every label")
      ->capture_default_str();
  m->add_option("--threads", ma->threads,
                "worker threads, each running whole (seed, map) runs; the results do not "
                "depend on it")
      ->capture_default_str();
  AddDetectorOptions(m, ma->det);
  m->callback([ma] { RunMap(*ma); });

  auto results = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* t = group->add_subcommand(
      "tables",
      "Tables III-V of the paper beside ours, as markdown, from a results folder: "
      "RESULTS/frames/<detector>/<split>/frames.json, RESULTS/map/<detector>/map.json, "
      "RESULTS/real/<detector>/map.json (<detector>: laser, map, combined, classical). "
      "Cells read \"ours (paper)\".");
  t->add_option("--results", *results, "results folder")->required();
  t->add_option("--out", *out, "markdown file (default: stdout)");
  t->callback([results, out] {
    const std::string md = ComparisonTables(*results);
    if (out->empty()) {
      std::cout << md;
    } else {
      common::WriteFileAtomically(*out, md);
    }
  });
}

}  // namespace navfeat::infer::eval
