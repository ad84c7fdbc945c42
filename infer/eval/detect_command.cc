#include "infer/eval/detect_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/map_io.h"
#include "common/map/render.h"
#include "infer/detect.h"
#include "infer/eval/experiment.h"
#include "infer/eval/map_score.h"
#include "infer/eval/report.h"
#include "infer/feature_map.h"

namespace navfeat::infer::eval {
namespace {

namespace fs = std::filesystem;
using common::Error;
using common::FileError;

struct DetectArgs {
  std::string map_path, weights_path, model, labels_path, out_dir;
  std::optional<float> threshold;
  std::string track_support = TrackSupportName(TrackerOptions().support);
  std::string track_link = TrackLinkName(TrackerOptions().link);
  double step_m = WalkOptions().step_m;
  double min_part_m = WalkOptions().min_part_m;
  std::string gmap = DetectGmapName(DetectOptions().gmap);
  int threads = 1;
  bool quiet = false;
};

// `to` as the labels file in `dir` names it: relative to that folder when both are on one
// root, else absolute.
std::string RelativeTo(const std::string& to, const std::string& dir) {
  const fs::path target = fs::absolute(to).lexically_normal();
  const fs::path rel = target.lexically_relative(fs::absolute(dir).lexically_normal());
  return rel.empty() ? target.string() : rel.string();
}

std::string ThresholdsLine(const nn::ClassThresholds& t) {
  std::ostringstream s;
  for (int c = 0; c < kNumClasses; ++c) {
    s << (c ? ", " : "") << common::map::ToString(static_cast<FeatureClass>(c)) << " " << t[c];
  }
  return s.str();
}

// The comments above the labels draft: what it is and how it becomes labels.
std::string LabelsHeader(const DetectArgs& a, const NetworkDetector& detector,
                         const std::string& labels_file, const common::map::MapLabels& labels) {
  int doors = 0, doors_without = 0;
  for (const common::map::Feature& f : labels.features) {
    if (f.cls == FeatureClass::kCorridor) continue;
    ++doors;
    doors_without += !f.door.has_value();
  }
  std::ostringstream s;
  s << "# A DRAFT written by `navfeat detect " << a.map_path << " --weights " << a.weights_path
    << "`\n"
    << "# (" << detector.Name() << ", thresholds " << ThresholdsLine(detector.thresholds())
    << "): what the detector found, not checked labels.\n"
    << "# To label the building with it (docs/runtime.md, \"navfeat detect\"):\n"
    << "#   1. navfeat map render " << a.map_path << " --labels " << labels_file
    << " --ids --grid 0.5 --scale 2 --out check.png\n"
    << "#      and look at it (--crop X0,Y0,X1,Y1 --scale 4 to zoom).\n"
    << "#   2. Delete the false features, fix classes and positions, add what is missing\n"
    << "#      (docs/labels.md: doors at the jambs' midpoint, corridor labels at the mouths).\n"
    << "#      " << doors_without << " of " << doors << " doors have no `door:` block (no gap "
    << "seen in the map, e.g. a closed door\n"
    << "#      drawn in it): give them jamb_a / jamb_b (and panel_in_map: true for a drawn "
    << "panel).\n"
    << "#      hinge, swing and room are defaults: set them where you know them.\n"
    << "#   3. Give the map a split (`split: train` below `map:`, or `regions:`).\n"
    << "#   4. navfeat labels check " << a.map_path << " " << labels_file << "\n"
    << "#   5. Put it with the other labels files: navfeat dataset generate --labels DIR ...,\n"
    << "#      then navfeat train ... (docs/dataset.md, docs/training.md).\n";
  return s.str();
}

void RunDetect(const DetectArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  if (a.threads < 1) throw Error("navfeat detect: --threads must be >= 1");
  if (!(a.step_m > 0)) throw Error("navfeat detect: --step must be > 0");
  // Every input is read and checked before anything is computed or written.
  const common::map::OccupancyGrid map = common::map::LoadMap(a.map_path);
  NetworkDetectorOptions dopt;
  dopt.threshold = a.threshold;
  dopt.threads = 1;  // the workers are the parallelism
  if (!a.model.empty()) dopt.kind = ParseKnownModelKind(a.model);
  CheckDetectMap(map, a.map_path, dopt.crop_m);
  std::optional<common::map::MapLabels> labels;
  if (!a.labels_path.empty()) {
    labels = common::map::LoadLabels(a.labels_path);
    const std::string named = MapOfLabels(a.labels_path);
    std::error_code ec;
    if (!fs::equivalent(named, a.map_path, ec)) {
      throw FileError(a.labels_path, "key 'map'",
                      "names " + named + ", not the map given (" + a.map_path + ")");
    }
  }
  DetectOptions options;
  options.gmap = ParseDetectGmap(a.gmap);
  options.walk.step_m = a.step_m;
  options.walk.min_part_m = a.min_part_m;
  options.tracker.support = ParseTrackSupport(a.track_support);
  options.tracker.link = ParseTrackLink(a.track_link);
  std::vector<std::unique_ptr<NetworkDetector>> owned;
  std::vector<FeatureDetector*> workers;
  for (int w = 0; w < a.threads; ++w) {
    owned.push_back(std::make_unique<NetworkDetector>(a.weights_path, dopt));
    workers.push_back(owned.back().get());
  }
  const NetworkDetector& detector = *owned.front();

  const DetectProgress progress = [&](int done, int total) {
    if (a.quiet || (done % 100 != 0 && done != total)) return;
    std::cerr << "\rnavfeat detect: pose " << done << " / " << total << std::flush;
    if (done == total) std::cerr << "\n";
  };
  const MapDetection d = DetectOnMap(map, a.map_path, workers, options, progress);
  const RunResult& run = d.run;

  // The score: Experiment Three's rule on the labels some pose saw.
  std::vector<LabelPoint> points;
  FeatureMatch match;
  MapScore score;
  if (labels) {
    const sim::world::RayCaster caster(map, sim::world::UnknownPolicy::kHit);
    const std::vector<bool> seen =
        LabelsSeen(*labels, d.walk.poses, caster, options.tracker.view, options.lidar.mount_offset);
    score = ScoreMap(TrackedToWorld(run.features, Pose2()), *labels, seen);
    match = ToFeatureMatch(score, run.features.size(), labels->features.size());
    for (size_t i = 0; i < labels->features.size(); ++i) {
      const common::map::Feature& f = labels->features[i];
      points.push_back({f.cls, f.position_m, seen[i], f.id});
    }
  }
  const std::vector<LabelPoint>* lp = labels ? &points : nullptr;
  const FeatureMatch* mp = labels ? &match : nullptr;

  // features.json: the run's document in the map's own frame, without what a static map
  // does not have (sentences) or what differs between identical commands (wall times).
  nlohmann::ordered_json j = FeatureMapDocument(run, lp, mp);
  j["source"] = a.map_path;
  j["frame"] = "map";
  j.erase("sentences");
  j["stats"] = {{"poses", run.stats.detector_frames},
                {"detections", run.stats.detections},
                {"features", run.features.size()},
                {"duration_s", run.stats.duration_s}};
  const WalkOptions& w = options.walk;
  j["detect"] = {
      {"gmap", DetectGmapName(options.gmap)},
      {"map_resolution_m", map.resolution_m()},
      {"gmap_resolution_m", kGmapResolutionM},
      // map.png draws this grid: cell (0, 0)'s corner, width and height in cells.
      {"gmap_origin_m", {run.slam_map.info().origin.x(), run.slam_map.info().origin.y()}},
      {"gmap_size_cells", {run.slam_map.width(), run.slam_map.height()}},
      {"step_m", w.step_m},
      {"speed_mps", w.speed_mps},
      {"footprint_radius_m", w.footprint_radius_m},
      {"min_part_m", w.min_part_m},
      {"graph_m", d.walk.graph_m},
      {"walk_m", d.walk.walk_m},
      {"parts", d.walk.parts},
      {"walked_parts", d.walk.walked_parts}};
  for (int c = 0; c < kNumClasses; ++c) {
    j["thresholds"][common::map::ToString(static_cast<FeatureClass>(c))] = detector.thresholds()[c];
  }
  if (labels) {
    j["score"]["rule"] =
        "Experiment Three (infer/eval/map_score.h): 0.5 m, one-to-one, greedy by P, same "
        "class; misses among the labels some pose saw";
    for (int c = 0; c < kNumClasses; ++c) {
      const char* name = common::map::ToString(static_cast<FeatureClass>(c));
      j["score"][name] = CountsJson(score.counts[c]);
    }
  }
  const std::string labels_file = (fs::path(a.out_dir) / "labels.yaml").string();
  const common::map::MapLabels draft = DetectedLabels(d, RelativeTo(a.map_path, a.out_dir));
  const std::string labels_text =
      LabelsHeader(a, detector, labels_file, draft) + common::map::LabelsText(draft, labels_file);

  // Consecutive poses of one graph part are at most 1.5 steps apart (planner.h Resample).
  common::map::WritePng(RenderRun(run, lp, mp, 2, 2.0 * w.step_m),
                        (fs::path(a.out_dir) / "map.png").string());
  common::WriteFileAtomically((fs::path(a.out_dir) / "features.json").string(), j.dump(1) + "\n");
  common::WriteFileAtomically(labels_file, labels_text);

  if (a.quiet) return;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::array<int, kNumClasses> per_class{};
  for (const TrackedFeature& f : run.features) ++per_class[static_cast<int>(f.cls)];
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "navfeat detect: " << detector.Name() << ", " << a.map_path << " (" << map.width_m() << " x "
    << map.height_m() << " m at " << FormatMetric(map.resolution_m(), 3)
    << " m/px): " << run.stats.detector_frames << " poses along " << d.walk.walk_m
    << " m of skeleton walk (" << d.walk.walked_parts << " of " << d.walk.parts << " graph parts), "
    << run.stats.detections << " detections, " << run.features.size() << " features ("
    << per_class[0] << " closed_room, " << per_class[1] << " open_room, " << per_class[2]
    << " corridor) in " << wall_s << " s wall on " << a.threads << " thread(s)\n";
  s.precision(2);
  s << "  thresholds on P(class): " << ThresholdsLine(detector.thresholds())
    << (a.threshold ? " (--threshold)" : " (the weights file's)") << "; track support "
    << TrackSupportName(options.tracker.support) << ", link " << TrackLinkName(options.tracker.link)
    << "; GMap " << DetectGmapName(options.gmap) << "\n";
  s << "  wall s: inputs " << run.stats.input_wall_s << ", detector " << run.stats.detect_wall_s
    << " (summed over threads), tracking " << run.stats.track_wall_s << "\n";
  std::cout << s.str();
  if (labels) {
    std::cout << "vs " << a.labels_path
              << " (Experiment Three's rule: 0.5 m, misses among the labels seen):\n\n"
              << MetricsTable(score.counts) << "\n";
  }
  std::cout << "  wrote " << a.out_dir << "/features.json, " << labels_file << ", " << a.out_dir
            << "/map.png\n";
}

}  // namespace

void RegisterDetectCommand(CLI::App& app) {
  auto a = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect",
      "Run the detector over a whole static map (no simulation, no SLAM): scans are ray-cast "
      "from it along the corridor skeleton, the map they build stands in for the GMap "
      "(--gmap), and the tracked detections make one feature map");
  cmd->footer(
      "The map (0.02..0.2 m/px, resampled to the network's 0.05 m) is walked along its\n"
      "corridor graph (the planner's, sim/plan): every corridor twice, once each way, a pose\n"
      "every --step metres facing the way of travel, pose k at k * step / 0.5 m/s. At each\n"
      "pose the scan is ray-cast from the map and the detector sees the same inputs as in\n"
      "training (dataset/frame_input.h); the tracker (--track-support, --track-link as in\n"
      "navfeat run) makes the feature map, every feature final once the walk is over.\n"
      "Writes DIR/features.json (the tracked features, map frame = world metres), DIR/labels.yaml\n"
      "(a draft in the labels format, docs/labels.md: correct it by hand, check it with\n"
      "`navfeat labels check`, train on it) and DIR/map.png (the map, the walk, the features:\n"
      "closed-room green, open-room blue, corridor purple). With --labels, scored as\n"
      "Experiment Three (0.5 m, one-to-one; x false positive, o missed label). The same\n"
      "command gives the same bytes whatever --threads. Details: docs/runtime.md.");
  cmd->add_option("map", a->map_path, "map_server YAML of the map")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--weights", a->weights_path, "network weights (.nvw, navfeat train)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out_dir, "output folder")->required();
  cmd->add_option("--labels", a->labels_path, "labels of this map: score the feature map")
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", a->model,
                  "laser | map | combined (default: the kind recorded in the weights)")
      ->check(CLI::IsMember({"laser", "map", "combined"}));
  cmd->add_option("--threshold", a->threshold,
                  "one detection threshold on P(class) for every class (default: the weights "
                  "file's tracked per-class thresholds, as navfeat run, else 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--track-support", a->track_support, kTrackSupportHelp)->capture_default_str();
  cmd->add_option("--track-link", a->track_link, kTrackLinkHelp)->capture_default_str();
  cmd->add_option("--gmap", a->gmap,
                  "what stands in for the GMap: seen (the map the walk's ray-cast scans build, "
                  "as navfeat run's SLAM would: only what the laser reaches from the corridors "
                  "is known) or map (the map itself, resampled)")
      ->capture_default_str();
  cmd->add_option("--step", a->step_m, "metres between poses along the walk")
      ->capture_default_str();
  cmd->add_option("--min-part", a->min_part_m,
                  "parts of the corridor graph shorter than this (metres of skeleton: clutter, "
                  "small rooms) are not walked")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads,
                  "worker threads, each with its own detector on one network thread (the "
                  "output does not depend on it)")
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "print nothing (no progress line, no summary)");
  cmd->callback([a]() { RunDetect(*a); });
}

}  // namespace navfeat::infer::eval
