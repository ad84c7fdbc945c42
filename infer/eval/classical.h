// The classical baseline: a feature detector without learning, for the same frames as the
// network (infer::FeatureDetector), so the benchmarks show what the CNN adds.
//
//   Doors, from the raw scan (classical_scan.cc): the hits are split into straight wall
//   segments (split-and-merge). Two consecutive, collinear wall segments with a gap of door
//   width between them (0.7–1.3 m) are a doorway: if the beams in the gap reach past the
//   wall line, an open_room at the middle of the gap, set back by half a wall thickness
//   (labels sit on the wall centreline); if a short segment parallel to the wall closes the
//   gap set back by 5–22 cm (a panel in the door frame: the simulated panel lies on the
//   centreline), a closed_room at that segment's middle.
//   Corridor openings, from the local map (classical_map.cc): laser and GMap are fused into
//   one occupancy image (occupied wins), its free space is thinned into a corridor graph
//   (sim/plan/corridor_graph.h, the planner's own skeleton code), and at every junction of
//   3 or more corridor-wide branches (T, X, odd angles) and every sharp bend of a
//   corridor-wide edge (L) one corridor detection is placed on each branch at the mouth:
//   as far from the junction as the crossing branch is half wide.
//   Probabilities are scores in [0, 1] from how well a candidate fits (for the PR sweep),
//   not calibrated probabilities.
//
// Recesses in walls (0.05–0.4 m deep notches, door-wide) look exactly like closed doors to
// this rule; deep ones are rejected by the depth limit, shallow ones are false positives.
// Thresholds were tuned on the train split only (docs/benchmarks.md).
//
// Frames: robot frame x forward, y left (REP 103); images in dataset/frame.h's layout.
#ifndef NAVFEAT_INFER_EVAL_CLASSICAL_H_
#define NAVFEAT_INFER_EVAL_CLASSICAL_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "dataset/frame.h"
#include "dataset/targets.h"
#include "infer/detector.h"

namespace navfeat::infer::eval {

// A candidate in the robot frame.
struct ClassicalHit {
  FeatureClass cls = FeatureClass::kClosedRoom;
  float score = 0.0f;
  Eigen::Vector2d position_m{0, 0};
};

// ---- Scan: wall segments and doors (classical_scan.cc).
struct WallSegment {
  Eigen::Vector2d a{0, 0}, b{0, 0};  // ends, in beam order (robot frame)
  int first_beam = 0, last_beam = 0;
  double length_m() const { return (b - a).norm(); }
};

struct ScanDoorOptions {
  double split_tolerance_m = 0.05;  // split-and-merge: max point-to-segment distance (5 sigma)
  double max_point_gap_m = 0.2;     // consecutive hits further apart start a new run (tuned, train)
  int min_points = 4;               // per segment
  double min_segment_m = 0.25;      // wall segments flanking a door
  double collinear_tolerance_m = 0.05;
  double parallel_tolerance_rad = 0.17;  // ~10°
  double min_door_m = 0.7, max_door_m = 1.3;
  double closed_min_depth_m = 0.05, closed_max_depth_m = 0.22;
  double open_min_depth_m = 0.5;  // gap beams must reach this far past the wall line (alcoves)
  double wall_half_thickness_m = 0.12;  // face -> centreline, for open doors
  double max_range_m = 6.0;             // walls further away are too sparse to judge
};

// The hits of `scan` (finite, in [range_min, range_max)) as robot-frame points, in beam order,
// with their beam index.
std::vector<std::pair<int, Eigen::Vector2d>> ScanHits(const dataset::LaserScan& scan,
                                                      double max_range_m);
std::vector<WallSegment> FitWallSegments(const std::vector<std::pair<int, Eigen::Vector2d>>& hits,
                                         const ScanDoorOptions& options);
std::vector<ClassicalHit> DetectDoorsInScan(const dataset::LaserScan& scan,
                                            const ScanDoorOptions& options);

// ---- Local map: corridor mouths (classical_map.cc).
enum class Cell : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// A robot-centred occupancy image (frame.h layout).
struct OccupancyImage {
  int height_px = 0, width_px = 0;
  double resolution_m = 0.05;
  std::vector<Cell> cells;
  Cell at(int r, int c) const { return cells[static_cast<size_t>(r) * width_px + c]; }
};

// Fuses the GMap local map and the laser raster of the same extent (occupied wins over
// free, free over unknown). GMap values >= occupied_pct are occupied, 0..free_pct free.
OccupancyImage FuseInputs(const DetectorInput& input, bool use_laser, bool use_map,
                          int occupied_pct = 65, int free_pct = 19);

struct CorridorOptions {
  double footprint_radius_m = 0.45;  // the skeleton of where a robot centre fits
  double min_spur_m = 0.5;
  double min_half_width_m = 0.62;  // median clearance of a corridor branch (doors are narrower)
  double probe_m = 1.0;            // branch stretch checked beyond the junction clearance
  double min_bend_rad = 0.87;      // ~50°: sharper bends of an edge are L junctions
  double straight_tolerance_rad = 0.5;  // two branches this close to opposite are one corridor
};

std::vector<ClassicalHit> DetectCorridorMouths(const OccupancyImage& image,
                                               const CorridorOptions& options);

// ---- The detector.
struct ClassicalOptions {
  ScanDoorOptions doors;
  CorridorOptions corridors;
  bool use_laser = true, use_map = true;  // sources of the corridor occupancy image
  float threshold = 0.5f;                 // on the score
  dataset::GridOptions grid;              // detections only inside this view
  double merge_radius_m = 0.5;            // same-class candidates closer are one detection
};

// ---- Settings by name (`--set KEY=VALUE` of `navfeat eval`): one table for parsing and help.
// The number keys in help order (corridor.min_bend_deg in degrees), then "sources", whose
// value is laser, map or both (the sources of the corridor occupancy image).
std::vector<std::string> ClassicalSettingKeys();
// The keys as a help text: "scan.split_tolerance_m ... corridor.min_bend_deg
// sources=laser|map|both".
std::string ClassicalSettingsHelp();
// `options` with every KEY=VALUE of `settings` applied in order. Throws common::Error naming
// the setting: no '=', an unknown key, a value that is not a number (or, for sources, not
// laser / map / both).
ClassicalOptions ApplyClassicalSettings(ClassicalOptions options,
                                        const std::vector<std::string>& settings);

class ClassicalDetector : public FeatureDetector {
 public:
  explicit ClassicalDetector(const ClassicalOptions& options = {}) : options_(options) {}
  std::vector<Detection> Detect(const DetectorInput& input) override;
  std::string Name() const override { return "classical"; }
  ClassicalOptions& options() { return options_; }

 private:
  ClassicalOptions options_;
};

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_CLASSICAL_H_
