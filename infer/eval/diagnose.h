// Why a detector misses and why it fires falsely (`navfeat eval diagnose`, docs/benchmarks.md
// "Diagnosis"): Experiment One's frames and matching (frames.h, match.h: labels in the 8 x 8 m
// view, 0.5 m one-to-one, greedy by probability) at the operating point, and for every false
// positive (FP: an unmatched detection) and false negative (FN: an unmatched label) what
// stands there, how far from the robot, and (FN) whether the label was observable in the
// model's input (frames.h's ObservabilityCheck, dataset/observability.h).
//
// What stands there (Categorise; first rule that holds, radii in CategoryOptions):
//  1. A label within 0.6 m (the frame's labels, also those outside the view; for an FN the
//     missed label itself excluded), the nearest one: of the item's own class -> "closed
//     door" / "open doorway" / "intersection" by that class (an FP beside a label of its
//     class: a duplicate, or 0.5-0.6 m off); of another class -> "confusion" (its class is
//     recorded).
//  2. From the map grid (MapCategory), q = the occupied cell nearest to the point:
//     - no occupied cell centre within 0.5 m -> "open space";
//     - q's 8-connected occupied component, followed inside the 3 x 3 m window centred on q,
//       does not reach the window's border and spans < 1.5 m -> "clutter" (furniture, a
//       pillar: a blob that is not part of a long wall);
//     - else a wall. Its direction d: principal axis of that component's cells within 1 m
//       of q; its free side n: the side of the line through q with more free cells within
//       0.5 m. Depth profile: every cell step s in [-1.5, 1.5] m along d, the distance from
//       the line q + 0.7 m n back along -n to the first occupied cell (searched 1.3 m deep;
//       none: an opening). The face is the median depth. "recess": a run of samples set back
//       0.04-0.45 m behind the face, 0.5-1.5 m wide (door-wide: the generator's recesses are
//       0.6-1.4 m wide, 0.05-0.4 m deep), with face samples on both sides (within 2
//       samples), reaching within 0.5 m of the point along d. "plain wall": every sample
//       within 0.5 m of the point along d is face (+-0.04 m). Else "wall (other)": corners,
//       wall ends, openings, ragged walls.
//  The map is the map file the dataset was generated from (door panels as drawn there;
//  the run's own door states are in its labels, rule 1).
//
// Frames: labels are in the robot frame of the TRUE pose (dataset/generate.h), detections
// in that of the estimated pose (the network's inputs); both are matched as given (as
// Experiment One does) and placed in the map with the true pose.
//
// Distance bins: 0-2, 2-4, >= 4 m from the robot (the view's corners are 5.7 m away).
// Confusion table: per label in view, the class of the most probable detection within
// 0.5 m (any class) or "nothing"; the row "nothing" counts the detections with no label of
// any class within 0.5 m. FN probability: the network's P(class) = P(class | object) *
// P(object) at the label's output cell (targets.h); for a detector without output cells
// (classical), its most probable detection of the class within 0.5 m, else 0.
#ifndef NAVFEAT_INFER_EVAL_DIAGNOSE_H_
#define NAVFEAT_INFER_EVAL_DIAGNOSE_H_

#include <Eigen/Core>
#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "dataset/frame.h"
#include "dataset/manifest.h"
#include "infer/detector.h"
#include "infer/eval/frames.h"
#include "infer/match.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {

enum class Category : uint8_t {
  kClosedDoor,
  kOpenDoorway,
  kIntersection,
  kConfusion,
  kRecess,
  kPlainWall,
  kOtherWall,
  kClutter,
  kOpenSpace,
};
inline constexpr int kNumCategories = 9;
// "closed door", "open doorway", "intersection", "confusion", "recess", "plain wall",
// "wall (other)", "clutter", "open space".
const char* CategoryName(Category c);

struct CategoryOptions {
  double label_radius_m = 0.6;
  double occupied_radius_m = 0.5;
  double clutter_window_half_m = 1.5;
  double clutter_max_extent_m = 1.5;
  double direction_radius_m = 1.0;
  double profile_half_length_m = 1.5;
  double profile_offset_m = 0.7;  // start of each depth ray on the free side
  double profile_reach_m = 1.3;   // depth rays end this far behind their start
  double face_tolerance_m = 0.04;
  double recess_max_depth_m = 0.45;
  double recess_min_width_m = 0.5, recess_max_width_m = 1.5;
  double near_along_wall_m = 0.5;
};

// A label in the map (world) frame.
struct PlacedLabel {
  FeatureClass cls = FeatureClass::kClosedRoom;
  Eigen::Vector2d position_m{0, 0};
};

struct Categorised {
  Category category = Category::kOpenSpace;
  std::optional<FeatureClass> label_class;  // rule 1's label
};

// Rule 2 alone: what the map grid shows at a world point.
Category MapCategory(const common::map::OccupancyGrid& map, const Eigen::Vector2d& p_world_m,
                     const CategoryOptions& options = {});

// Rules 1 and 2 for an item of class `cls` at p_world_m; `labels` without the item itself.
Categorised Categorise(const common::map::OccupancyGrid& map, const Eigen::Vector2d& p_world_m,
                       FeatureClass cls, const std::vector<PlacedLabel>& labels,
                       const CategoryOptions& options = {});

inline constexpr int kNumDistanceBins = 3;  // 0-2, 2-4, >= 4 m
int DistanceBin(double distance_m);
const char* DistanceBinName(int bin);  // "0-2 m", "2-4 m", "4-6 m"

// One false positive or false negative.
struct DiagnosedCase {
  bool false_positive = true;  // else a false negative
  FeatureClass cls = FeatureClass::kClosedRoom;
  float probability = 0.0f;  // FP: the detection's P(cls); FN: P(cls) predicted at the label
  double distance_m = 0.0;   // from the robot
  Categorised what;
  bool observable = true;  // FN: the label was observable in the input; FP: true
  size_t frame = 0;        // global index in the dataset
  std::string map;
  Eigen::Vector2d position_robot_m{0, 0};  // the detection (FP) or the label (FN)
};

struct DiagnoseOptions {
  nn::ClassThresholds thresholds{kDefaultThreshold, kDefaultThreshold, kDefaultThreshold};
  MatchOptions match;
  dataset::GridOptions grid;
  ObservabilityCheck observability;
  CategoryOptions category;
  size_t stride = 1, max_frames = 0;
};

using PerClass = std::array<int64_t, kNumClasses>;
using CategoryCounts = std::array<std::array<int64_t, kNumCategories>, kNumClasses>;
using DistanceCounts = std::array<std::array<int64_t, kNumDistanceBins>, kNumClasses>;

struct Diagnosis {
  size_t frames = 0;
  ClassCounts counts{};  // at the operating point, all labels in view
  CategoryCounts fp_category{}, fn_category{};
  DistanceCounts labels_distance{}, fn_distance{}, fp_distance{};
  PerClass unobservable_labels{}, unobservable_fn{};
  // [label class or 3 = nothing][most probable detection's class within 0.5 m or 3 = nothing]
  std::array<std::array<int64_t, kNumClasses + 1>, kNumClasses + 1> confusion{};
  std::vector<DiagnosedCase> cases;  // in frame order, FPs of a frame before its FNs
};

// One frame: `detections` are all of the detector's (any threshold; those below the
// operating point are dropped here), `cells` its output cells (targets.h layout) or null,
// `map` the frame's map.
void DiagnoseFrame(const dataset::Frame& frame, size_t index,
                   const std::vector<Detection>& detections, const std::vector<float>* cells,
                   const common::map::OccupancyGrid& map, const DiagnoseOptions& options,
                   Diagnosis& out);

// The map of a frame, by its map name.
using MapLookup = std::function<const common::map::OccupancyGrid&(const std::string& map_name)>;

// Maps found from their names: <maps_dir>/<name>.yaml when maps_dir is given, else the map
// that <labels_dir>/<name>.yaml names. Loaded once each. Throws common::Error naming the
// file that is missing.
class MapCatalog {
 public:
  MapCatalog(std::string labels_dir, std::string maps_dir);
  const common::map::OccupancyGrid& Get(const std::string& map_name);
  // The map YAML of a name (no loading).
  std::string MapPath(const std::string& map_name) const;

 private:
  std::string labels_dir_, maps_dir_;
  std::vector<std::pair<std::string, common::map::OccupancyGrid>> loaded_;
};

// Runs the detector (at threshold 0) on the chosen frames and diagnoses each (a network
// with its own output grid).
// `progress(done, total)` after each frame when given.
Diagnosis Diagnose(const dataset::Dataset& dataset, const std::vector<size_t>& frames,
                   FeatureDetector& detector, const MapLookup& maps, const DiagnoseOptions& options,
                   const std::function<void(size_t, size_t)>& progress = {});

// The gallery's cases: the k most probable FPs and the k FNs with the lowest predicted
// probability (ties: frame order), FPs first.
std::vector<DiagnosedCase> WorstCases(const Diagnosis& d, size_t k);

// diagnose.md: counts, FP and FN categories per class, FN by distance and observability,
// FP by distance, the confusion table. `header` goes first.
std::string DiagnosisMarkdown(const Diagnosis& d, const std::string& header);
nlohmann::json DiagnosisJson(const Diagnosis& d, const std::vector<DiagnosedCase>& worst);

// The gallery: per case a tile of the GMap and laser input crops (as the model sees them,
// frames.h's UnaugmentedInputs at `input`) with the case's label (circle of the 0.5 m match
// radius, class colour) or detection (cross), the frame's other labels in view (thin
// circles) and detections at the operating point (small crosses), and a caption. Returns
// the image (BGR); dataset::WriteFramePng writes it.
cv::Mat RenderGallery(const dataset::Dataset& dataset, const std::vector<DiagnosedCase>& cases,
                      FeatureDetector& detector, const DiagnoseOptions& options);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_DIAGNOSE_H_
