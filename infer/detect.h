// `navfeat detect`: the detector over a whole static map, without simulation or SLAM.
//
// Algorithm:
//   1. The map stands in for the GMap: ResampleMap turns it into a trinary grid at the
//      dataset's GMap resolution (0.05 m): from a finer map each 5 cm cell takes the
//      source cells whose centres lie in it (occupied if any is occupied, else free if at
//      least as many are free as unknown, else unknown: a 2 cm wall survives); from a
//      coarser one, the source cell under its centre (nearest).
//   2. Poses along the corridor skeleton the planner uses (sim/plan/corridor_graph.h, the
//      free space of the robot's footprint): each connected part of the graph is walked
//      every corridor twice, once each way (sim/plan/route.h's Euler circuit from the
//      part's first dead end), short excursions cut (planner.h), a pose every step_m
//      facing the direction of travel. So every place is seen with two opposite headings,
//      and the tracker sees what a robot driving the route would see. Parts are walked
//      longest first (ties: the part holding the lower node index); parts shorter than
//      min_part_m (clutter, cupboards) are left out.
//   3. Time stamps are explicit: pose k (over all parts, in walk order) is at
//      k * step_m / speed_mps seconds (0.5 m at 0.5 m/s: 1 s per pose, the simulator's
//      speed range), so the tracker's 30 s lifetime spans 15 m of walk as in a run.
//   4. Per pose, the one input path (dataset/frame_input.h) makes the detector frame: the
//      scan ray-cast exactly from the original map at the simulator's laser
//      (sim/world/lidar.h, no noise: the map is the truth here; unknown cells stop a beam)
//      and the local map cut from the resampled map around the pose.
//   5. Detection runs in parallel (one detector per worker), the tracker sequentially in
//      pose order: the result does not depend on the number of workers.
//   6. "Final": the field-of-view logic is the tracker's, over the walk. At the end one
//      update far from the map makes every feature final (the robot has left, as in the
//      explored pass of infer/pipeline.h), so the feature map is Tracker::Map() then:
//      every confirmed track, none still "live".
//
// The labels draft (DetectedLabels): each tracked feature becomes a label in
// docs/labels.md's format. Doors get their jambs where the map shows the doorway
// (EstimateDoorway: the narrowest free chord across a wall gap near the feature whose ends
// are wall ends — wall cells, occupied or unknown as real scan maps draw walls, go on beyond
// both along the chord, and each has an occupied cell within labels check's 0.2 m —,
// whose middle is clear all round, and which flares on both sides, i.e. is a gap in a
// wall, not a corridor) and
// then sit at the jambs' midpoint, as the format defines; a door without a visible gap (a closed
// door drawn in the map) keeps the tracked position and no door geometry. Corridor labels take the
// nearest junction of the corridor graph within 3 m as their intersection.
//
// Frames: every position and pose is in the map's own (world) frame, metres, radians,
// common/map/grid.h; robot frame x forward, y left (REP 103).
#ifndef NAVFEAT_INFER_DETECT_H_
#define NAVFEAT_INFER_DETECT_H_

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/map/label_check.h"
#include "common/map/labels.h"
#include "infer/detector.h"
#include "infer/pipeline.h"
#include "infer/tracker.h"
#include "sim/plan/corridor_graph.h"
#include "sim/world/lidar.h"
#include "sim/world/raycast.h"
#include "slam/slam.h"

namespace navfeat::infer {

// The map resolutions `navfeat detect` accepts, and the one it resamples to (the
// dataset's GMap, frame_input.h).
inline constexpr double kDetectMinResolutionM = 0.02;
inline constexpr double kDetectMaxResolutionM = 0.2;
inline constexpr double kGmapResolutionM = 0.05;

// The map at `resolution_m`, trinary (kOccupied / kFree / kUnknown from the map's own
// thresholds), same origin; rule in the top comment.
common::map::OccupancyGrid ResampleMap(const common::map::OccupancyGrid& map,
                                       double resolution_m = kGmapResolutionM);

struct WalkOptions {
  double step_m = 0.5;               // between poses along the route
  double speed_mps = 0.5;            // time stamps: pose k at k * step_m / speed_mps
  double footprint_radius_m = 0.45;  // the planner's (sim/plan/planner.h)
  double min_spur_m = 0.5;           // the planner's
  double max_excursion_m = 2.0;      // the planner's: skeleton leftovers around clutter
  double min_part_m = 4.0;           // graph parts shorter than this are not walked
};

struct SkeletonWalk {
  std::vector<Pose2> poses;  // in walk order
  std::vector<double> times_s;
  sim::plan::CorridorGraph graph;
  int parts = 0;         // connected parts of the graph
  int walked_parts = 0;  // those long enough to walk
  double graph_m = 0.0;  // total edge length
  double walk_m = 0.0;   // length of the walked routes
};

// The walk over `grid`'s corridor graph (top comment). Throws common::FileError naming
// `source` when the map has no free space, none wide enough for the footprint, or no
// corridor long enough to walk.
SkeletonWalk WalkSkeleton(const common::map::OccupancyGrid& grid, const WalkOptions& options,
                          const std::string& source);

// What stands in for the GMap (step 1 of the top comment).
//   kSeen: the map a robot driving the walk would have built. The walk's ray-cast scans are
//          inserted at their poses into the SLAM's own log-odds grid (slam/slam.h: the
//          same beam splitting, evidence and thresholds as navfeat run's GMap), so only what
//          the laser reaches from the corridors is known. A finished building map is
//          complete (rooms mapped from inside, free space behind every wall), while the
//          networks learned GMaps of corridor runs, where the space behind a wall is unknown
//          unless a doorway shows it; fed the complete map they took walls with free space
//          behind them for open doors (session 11, docs/runtime.md).
//   kMap:  the resampled map itself (ResampleMap), sessions 9-10.
enum class DetectGmap { kSeen, kMap };
DetectGmap ParseDetectGmap(const std::string& name);  // "seen" | "map"; throws otherwise
std::string DetectGmapName(DetectGmap gmap);

struct DetectOptions {
  WalkOptions walk;
  DetectGmap gmap = DetectGmap::kSeen;
  TrackerOptions tracker;
  sim::world::LidarConfig lidar;  // the simulator's laser (sim/run/simulator.h SimConfig)
  double local_map_m = 16.0;      // the GMap input's side (the dataset's)
};

struct MapDetection {
  // features: Tracker::Map() after the final update; trajectory: the poses; slam_map: the
  // map the GMap input was cut from (DetectOptions::gmap); world_from_map: identity (the map is the
  // world); source, detector, tracker; stats: scans = detector_frames = poses, detections,
  // duration_s, timings.
  RunResult run;
  SkeletonWalk walk;
  common::map::OccupancyGrid map;        // the map as loaded (the laser's)
  common::map::OccupancyGrid resampled;  // ResampleMap(map): the walk's and the labels draft's
};

// The map a robot would have built from `scans` (laser frame, as SlamScanOf makes them)
// taken at `poses` (world frame): each inserted into a slam::LogOddsGrid with the
// SLAM's default options, as Slam::Map() builds navfeat run's GMap from its keyframes, on
// the lattice and within the extent of `frame` (origin, size; its cells are not read; its
// resolution must be the SLAM's, 0.05 m): cell for cell comparable with the map itself.
common::map::OccupancyGrid SeenMap(const std::vector<slam::Scan>& scans,
                                   const std::vector<Pose2>& poses,
                                   const common::map::OccupancyGrid& frame);

// (done, total) poses, from one thread at a time.
using DetectProgress = std::function<void(int done, int total)>;

// Checks the map (resolution within [kDetectMinResolutionM, kDetectMaxResolutionM], at
// least `crop_m` on each side, some free space) and throws common::FileError naming
// `source` otherwise.
void CheckDetectMap(const common::map::OccupancyGrid& map, const std::string& source,
                    double crop_m);

// The whole algorithm on a loaded map. `workers`: one detector per worker thread (the same
// detector, equal options; not shared between threads), at least one.
MapDetection DetectOnMap(const common::map::OccupancyGrid& map, const std::string& source,
                         const std::vector<FeatureDetector*>& workers, const DetectOptions& options,
                         const DetectProgress& progress = {});

// Per label of `labels`: at some pose it was in the field of view and in sight of the
// laser (LabelInSight on `caster`), the rule navfeat run and eval map count misses by.
std::vector<bool> LabelsSeen(const common::map::MapLabels& labels, const std::vector<Pose2>& poses,
                             const sim::world::RayCaster& caster, const FieldOfView& view,
                             const Eigen::Vector3d& mount);

struct DoorwaySearch {
  double radius_m = 0.5;        // chord centres within this of the feature
  double step_m = 0.1;          // their spacing
  double angle_step_deg = 5.0;  // chord directions in [0, 180)
  // What labels check accepts (common/map/label_check.h): door widths, a wall cell this near
  // each jamb.
  double min_width_m = common::map::CheckOptions().min_door_width_m;
  double max_width_m = common::map::CheckOptions().max_door_width_m;
  double jamb_wall_radius_m = common::map::CheckOptions().jamb_wall_radius_m;
  double flare_offset_m = 0.3;  // the chord moved this far to either side...
  double flare_gain_m = 0.25;   // ...must be this much wider (it is a gap, not a corridor)
  double wall_beyond_m = 0.15;  // the wall (2/3 of it) goes on this far beyond each jamb
  double mid_clearance = 0.8;   // the chord's midpoint is clear to this share of w / 2
};

// The doorway at a door feature near `p_m`, or nullopt (top comment). `caster` over `map`
// (unknown cells hit). Jambs on the wall's centreline, hinge / swing / room at their
// defaults (a map does not show them).
std::optional<common::map::Doorway> EstimateDoorway(const common::map::OccupancyGrid& map,
                                                    const sim::world::RayCaster& caster,
                                                    const Eigen::Vector2d& p_m,
                                                    const DoorwaySearch& search = {});

// The labels draft of a detection (top comment); `map_path`: the map YAML relative to the
// folder the labels will be written to. Ids: d<tracker id> for doors, c<tracker id> for
// corridors; intersections x<graph node>.
common::map::MapLabels DetectedLabels(const MapDetection& detection, const std::string& map_path);

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_DETECT_H_
