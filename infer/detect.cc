#include "infer/detect.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <sstream>

#include "common/error.h"
#include "common/map/label_check.h"
#include "dataset/frame_input.h"
#include "sim/plan/bridges.h"
#include "sim/plan/planner.h"
#include "sim/plan/route.h"
#include "sim/run/simulator.h"

namespace navfeat::infer {
namespace {

using common::FileError;
using common::map::OccupancyGrid;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int8_t Trinary(const OccupancyGrid& map, int ix, int iy) {
  if (!map.Contains(ix, iy)) return common::map::kUnknown;
  if (map.IsOccupied(ix, iy)) return common::map::kOccupied;
  return map.IsFree(ix, iy) ? common::map::kFree : common::map::kUnknown;
}

// The source cells whose centres (i + 0.5, in source cells) lie in target cell j of
// `ratio` source cells: [ceil(j ratio - 0.5), ceil((j + 1) ratio - 0.5) - 1]. Consecutive
// targets use the same bound, so every source cell falls in exactly one target.
int FirstSourceCell(int j, double ratio) { return static_cast<int>(std::ceil(j * ratio - 0.5)); }

double PolylineLength(const std::vector<Eigen::Vector2d>& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

// body(k, worker) for every pose k in [0, n) on num_workers OpenMP threads (dynamic chunks).
// The first exception stops the others from starting poses and is rethrown, naming `source`.
template <typename Body>
void ForEachPose(int n, int num_workers, int chunk, const std::string& source, const Body& body) {
  std::string error;
  std::atomic<bool> failed{false};
  std::mutex mu;
#pragma omp parallel num_threads(num_workers)
  {
    const int w = std::min(omp_get_thread_num(), num_workers - 1);
#pragma omp for schedule(dynamic, chunk)
    for (int k = 0; k < n; ++k) {
      if (failed) continue;
      try {
        body(k, w);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failed) error = e.what();
        failed = true;
      }
    }
  }
  if (failed) throw common::Error(source + ": detect: " + error);
}

}  // namespace

OccupancyGrid ResampleMap(const OccupancyGrid& map, double resolution_m) {
  if (!(resolution_m > 0)) throw common::Error("ResampleMap: resolution must be > 0");
  common::map::MapInfo info;
  info.resolution_m = resolution_m;
  info.origin = map.info().origin;
  const double ratio = resolution_m / map.resolution_m();  // source cells per target cell
  if (std::abs(ratio - 1.0) < 1e-9) {
    OccupancyGrid out(map.width(), map.height(), info);
    for (int iy = 0; iy < map.height(); ++iy) {
      for (int ix = 0; ix < map.width(); ++ix) out.at(ix, iy) = Trinary(map, ix, iy);
    }
    return out;
  }
  const int w = static_cast<int>(std::ceil(map.width() / ratio - 1e-9));
  const int h = static_cast<int>(std::ceil(map.height() / ratio - 1e-9));
  OccupancyGrid out(w, h, info);
  if (ratio < 1.0) {  // a coarser source: the cell under the target's centre
    for (int jy = 0; jy < h; ++jy) {
      const int iy = static_cast<int>(std::floor((jy + 0.5) * ratio));
      for (int jx = 0; jx < w; ++jx) {
        out.at(jx, jy) = Trinary(map, static_cast<int>(std::floor((jx + 0.5) * ratio)), iy);
      }
    }
    return out;
  }
  // A finer source: every source cell counts in the one target holding its centre, so a
  // wall one source cell thick is neither dropped nor doubled.
  for (int jy = 0; jy < h; ++jy) {
    const int y0 = FirstSourceCell(jy, ratio),
              y1 = std::min(FirstSourceCell(jy + 1, ratio), map.height());
    for (int jx = 0; jx < w; ++jx) {
      const int x0 = FirstSourceCell(jx, ratio),
                x1 = std::min(FirstSourceCell(jx + 1, ratio), map.width());
      int occupied = 0, free = 0, unknown = 0;
      for (int iy = y0; iy < y1; ++iy) {
        for (int ix = x0; ix < x1; ++ix) {
          const int8_t v = Trinary(map, ix, iy);
          occupied += v == common::map::kOccupied;
          free += v == common::map::kFree;
          unknown += v == common::map::kUnknown;
        }
      }
      out.at(jx, jy) = occupied > 0                  ? common::map::kOccupied
                       : free > 0 && free >= unknown ? common::map::kFree
                                                     : common::map::kUnknown;
    }
  }
  return out;
}

void CheckDetectMap(const OccupancyGrid& map, const std::string& source, double crop_m) {
  const double res = map.resolution_m();
  if (!(res >= kDetectMinResolutionM - 1e-12 && res <= kDetectMaxResolutionM + 1e-12)) {
    std::ostringstream s;
    s << "resolution " << res << " m/px is outside " << kDetectMinResolutionM << ".."
      << kDetectMaxResolutionM << " m/px (the map is resampled to the network's "
      << kGmapResolutionM << " m/px)";
    throw FileError(source, "key 'resolution'", s.str());
  }
  if (map.width_m() < crop_m - 1e-9 || map.height_m() < crop_m - 1e-9) {
    std::ostringstream s;
    s << "the map is " << map.width_m() << " x " << map.height_m() << " m, smaller than the "
      << "detector's " << crop_m << " x " << crop_m << " m crop";
    throw FileError(source, "", s.str());
  }
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width(); ++ix) {
      if (map.IsFree(ix, iy)) return;
    }
  }
  throw FileError(source, "", "the map has no free space (no cell below free_thresh)");
}

SkeletonWalk WalkSkeleton(const OccupancyGrid& grid, const WalkOptions& o,
                          const std::string& source) {
  if (!(o.step_m > 0) || !(o.speed_mps > 0)) {
    throw common::Error("WalkSkeleton: step_m and speed_mps must be > 0");
  }
  SkeletonWalk walk;
  try {
    walk.graph = sim::plan::BuildCorridorGraph(grid, {o.footprint_radius_m, o.min_spur_m});
  } catch (const common::Error& e) {
    throw FileError(source, "", e.what());
  }
  const sim::plan::CorridorGraph& g = walk.graph;
  const std::vector<int> part = sim::plan::ComponentIds(g, &walk.parts);
  std::vector<double> part_m(walk.parts, 0.0);
  for (const sim::plan::GraphEdge& e : g.edges) {
    part_m[part[e.a]] += e.length_m;
    walk.graph_m += e.length_m;
  }
  // Longest first; part ids follow their first node, so ties go to the lower node.
  std::vector<int> order(walk.parts);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return part_m[a] > part_m[b]; });
  for (int p : order) {
    if (part_m[p] < o.min_part_m) continue;
    int start = -1;
    for (int v = 0; v < static_cast<int>(g.nodes.size()); ++v) {
      if (part[v] != p) continue;
      if (start < 0) start = v;
      if (g.nodes[v].kind == sim::plan::NodeKind::kDeadEnd) {
        start = v;
        break;
      }
    }
    const sim::plan::Route route = sim::plan::EveryEdgeTwiceRoute(g, start);
    const std::vector<Eigen::Vector2d> path =
        sim::plan::RemoveShortExcursions(route.path_m, o.max_excursion_m);
    const std::vector<Eigen::Vector2d> pts = sim::plan::Resample(path, o.step_m);
    if (pts.size() < 2) continue;
    ++walk.walked_parts;
    walk.walk_m += PolylineLength(path);
    double yaw = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      // Facing the next pose; the last one keeps the heading it arrived with.
      const Eigen::Vector2d d = i + 1 < pts.size() ? pts[i + 1] - pts[i] : pts[i] - pts[i - 1];
      if (d.norm() > 1e-9) yaw = std::atan2(d.y(), d.x());
      walk.poses.emplace_back(pts[i].x(), pts[i].y(), yaw);
    }
  }
  if (walk.poses.empty()) {
    std::ostringstream s;
    s << "no corridor to walk along: the free space wide enough for the " << o.footprint_radius_m
      << " m footprint has no skeleton part of at least " << o.min_part_m << " m";
    throw FileError(source, "", s.str());
  }
  const double dt_s = o.step_m / o.speed_mps;
  walk.times_s.resize(walk.poses.size());
  for (size_t k = 0; k < walk.poses.size(); ++k) walk.times_s[k] = static_cast<double>(k) * dt_s;
  return walk;
}

DetectGmap ParseDetectGmap(const std::string& name) {
  if (name == "seen") return DetectGmap::kSeen;
  if (name == "map") return DetectGmap::kMap;
  throw common::Error("--gmap: expected seen or map, got '" + name + "'");
}

std::string DetectGmapName(DetectGmap gmap) { return gmap == DetectGmap::kSeen ? "seen" : "map"; }

OccupancyGrid SeenMap(const std::vector<slam::Scan>& scans, const std::vector<Pose2>& poses,
                      const OccupancyGrid& frame) {
  if (scans.size() != poses.size()) throw common::Error("SeenMap: one pose per scan");
  const slam::Options slam;
  if (std::abs(frame.resolution_m() - slam.resolution_m) > 1e-9) {
    throw common::Error("SeenMap: the frame grid must have the SLAM's resolution");
  }
  slam::LogOddsOptions lo = slam.log_odds;
  lo.resolution_m = slam.resolution_m;
  lo.with_field = false;
  slam::LogOddsGrid grid(lo);
  // Inserted in the frame grid's own frame, so that the log-odds lattice (whole multiples
  // of the resolution there) is the frame grid's lattice.
  const Eigen::Vector3d& o = frame.info().origin;
  const Pose2 grid_from_world = Pose2(o.x(), o.y(), o.z()).Inverse();
  std::vector<Eigen::Vector2d> points;
  std::vector<slam::Beam> beams;
  for (size_t k = 0; k < scans.size(); ++k) {
    const Pose2 pose = grid_from_world * poses[k];
    slam::SplitReadings(scans[k], slam, &points, &beams);
    for (slam::Beam& b : beams) b.end_m = pose.Apply(b.end_m);
    grid.InsertScan(pose.Apply(scans[k].sensor_offset.Apply(Eigen::Vector2d::Zero())), beams);
  }
  const OccupancyGrid seen = grid.ToOccupancyGrid(slam.occupied_prob, slam.free_prob);
  OccupancyGrid out(frame.width(), frame.height(), frame.info(), common::map::kUnknown);
  if (seen.width() == 0) return out;
  const int dx = static_cast<int>(std::lround(seen.info().origin.x() / slam.resolution_m));
  const int dy = static_cast<int>(std::lround(seen.info().origin.y() / slam.resolution_m));
  for (int iy = 0; iy < out.height(); ++iy) {
    for (int ix = 0; ix < out.width(); ++ix) {
      if (seen.Contains(ix - dx, iy - dy)) out.at(ix, iy) = seen.at(ix - dx, iy - dy);
    }
  }
  return out;
}

MapDetection DetectOnMap(const OccupancyGrid& map, const std::string& source,
                         const std::vector<FeatureDetector*>& workers, const DetectOptions& options,
                         const DetectProgress& progress) {
  const auto start = Clock::now();
  if (workers.empty()) throw common::Error("detect: no detector");
  for (const FeatureDetector* d : workers) {
    if (!d) throw common::Error("detect: null detector");
  }
  options.lidar.Validate();
  MapDetection out;
  out.map = map;
  RunResult& run = out.run;
  out.resampled = ResampleMap(map);
  out.walk = WalkSkeleton(out.resampled, options.walk, source);
  const std::vector<Pose2>& poses = out.walk.poses;
  const int n = static_cast<int>(poses.size());

  // The laser sees the map at its own resolution; unknown space stops a beam as in the
  // simulator (WorldConfig's default).
  const sim::world::RayCaster caster(map, sim::world::UnknownPolicy::kHit);
  const sim::world::Lidar lidar(options.lidar, /*seed=*/0);  // exact casts: the seed is unused
  const Eigen::Vector3d mount = options.lidar.mount_offset;
  const int num_workers = static_cast<int>(workers.size());
  std::vector<double> input_s(num_workers, 0.0), detect_s(num_workers, 0.0);

  // Pass 1: the scans, as the simulator records them and the pipeline reads them (every
  // one is needed before the seen map exists).
  std::vector<slam::Scan> scans(n);
  std::vector<double> max_range_m(n, 0.0);
  ForEachPose(n, num_workers, 16, source, [&](int k, int w) {
    const auto t0 = Clock::now();
    sim::run::Frame f;
    f.index = k;
    f.time_s = out.walk.times_s[k];
    f.true_pose = f.odom_pose = poses[k].vector();
    f.scan = lidar.MeasureExact(caster, f.true_pose);
    scans[k] = dataset::SlamScanOf(f, mount);
    max_range_m[k] = f.scan.max_range_m;
    input_s[w] += SecondsSince(t0);
  });
  {
    const auto t0 = Clock::now();
    run.slam_map =
        options.gmap == DetectGmap::kSeen ? SeenMap(scans, poses, out.resampled) : out.resampled;
    input_s[0] += SecondsSince(t0);
  }

  // Pass 2: detection.
  std::vector<std::vector<Detection>> found(n);
  std::mutex mu;
  int done = 0;
  ForEachPose(n, num_workers, 4, source, [&](int k, int w) {
    auto t0 = Clock::now();
    DetectorInput in;
    in.time_s = out.walk.times_s[k];
    in.robot_pose = poses[k];
    in.scan = dataset::LaserScanOf(scans[k], max_range_m[k]);
    in.gmap = dataset::LocalMapOf(run.slam_map, poses[k], options.local_map_m);
    input_s[w] += SecondsSince(t0);
    t0 = Clock::now();
    found[k] = workers[w]->Detect(in);
    detect_s[w] += SecondsSince(t0);
    std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (progress) progress(done, n);
  });

  const auto t_track = Clock::now();
  Tracker tracker(options.tracker);
  PipelineStats& st = run.stats;
  for (int k = 0; k < n; ++k) {
    tracker.Update(out.walk.times_s[k], poses[k], ToDatasetDetections(found[k]));
    st.detections += static_cast<int>(found[k].size());
    run.trajectory.push_back({out.walk.times_s[k], poses[k], false});
  }
  // The walk is over and the robot gone: every feature is final (as in the explored pass).
  tracker.Update(out.walk.times_s.back(), Pose2(1e9, 1e9, 0), {});
  run.features = tracker.Map();
  st.track_wall_s = SecondsSince(t_track);

  st.scans = st.detector_frames = n;
  st.duration_s = out.walk.times_s.back();
  for (int w = 0; w < num_workers; ++w) {
    st.input_wall_s += input_s[w];
    st.detect_wall_s += detect_s[w];
  }
  run.world_from_map = Pose2();
  run.source = source;
  run.detector = workers[0]->Name();
  run.tracker = options.tracker;
  st.wall_s = SecondsSince(start);
  return out;
}

std::vector<bool> LabelsSeen(const common::map::MapLabels& labels, const std::vector<Pose2>& poses,
                             const sim::world::RayCaster& caster, const FieldOfView& view,
                             const Eigen::Vector3d& mount) {
  std::vector<bool> seen(labels.features.size(), false);
  const Pose2 mount_pose(mount);
  for (size_t i = 0; i < labels.features.size(); ++i) {
    const Eigen::Vector2d& p = labels.features[i].position_m;
    for (const Pose2& pose : poses) {
      if (InFieldOfView(view, pose, p) && LabelInSight(caster, pose * mount_pose, p)) {
        seen[i] = true;
        break;
      }
    }
  }
  return seen;
}

std::optional<common::map::Doorway> EstimateDoorway(const OccupancyGrid& map,
                                                    const sim::world::RayCaster& caster,
                                                    const Eigen::Vector2d& p_m,
                                                    const DoorwaySearch& s) {
  const double half_cell_m = 0.5 * map.resolution_m();
  // A wall cell for a jamb: occupied, or unknown inside the map (real scan maps draw most
  // walls as unknown between sparse occupied cells).
  auto wall = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2i c = map.WorldToCell(q);
    return map.Contains(c.x(), c.y()) && !map.IsFree(c.x(), c.y());
  };
  // The chord through c along yaw: forward / backward ranges to the first hit.
  auto chord = [&](const Eigen::Vector2d& c, double yaw, double max_m, double* fwd, double* back) {
    *fwd = caster.Cast(c, yaw, max_m);
    *back = caster.Cast(c, yaw + M_PI, max_m);
  };
  // A doorway chord at c: within the door widths, both ends wall ends with a wall cell
  // (occupied) as near as labels check asks.
  auto door_chord = [&](const Eigen::Vector2d& c, double yaw, double* fwd, double* back) {
    chord(c, yaw, s.max_width_m, fwd, back);
    const double w = *fwd + *back;
    if (*fwd >= s.max_width_m || *back >= s.max_width_m) return false;
    if (w < s.min_width_m || w > s.max_width_m) return false;
    // The wall goes on beyond both ends (a door panel's tip does not): most samples along
    // the chord's line beyond each end are wall.
    const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
    int samples = 0, fwd_wall = 0, back_wall = 0;
    for (double t = half_cell_m; t <= s.wall_beyond_m + 1e-9; t += half_cell_m) {
      ++samples;
      fwd_wall += wall(c + (*fwd + t) * u);
      back_wall += wall(c - (*back + t) * u);
    }
    if (!wall(c + (*fwd + half_cell_m) * u) || !wall(c - (*back + half_cell_m) * u)) return false;
    if (3 * fwd_wall < 2 * samples || 3 * back_wall < 2 * samples) return false;
    return std::isfinite(common::map::NearestOccupiedM(map, c + *fwd * u, s.jamb_wall_radius_m)) &&
           std::isfinite(common::map::NearestOccupiedM(map, c - *back * u, s.jamb_wall_radius_m));
  };
  struct Best {
    double width_m = INFINITY, offset_m = INFINITY, yaw = 0.0;
    Eigen::Vector2d c{0, 0};
  } best;
  const int reach = static_cast<int>(std::floor(s.radius_m / s.step_m + 1e-9));
  const int num_angles = std::max(1, static_cast<int>(std::lround(180.0 / s.angle_step_deg)));
  for (int iy = -reach; iy <= reach; ++iy) {
    for (int ix = -reach; ix <= reach; ++ix) {
      const Eigen::Vector2d off(ix * s.step_m, iy * s.step_m);
      if (off.norm() > s.radius_m + 1e-9) continue;
      const Eigen::Vector2d c = p_m + off;
      for (int t = 0; t < num_angles; ++t) {
        const double yaw = t * M_PI / num_angles;
        double fwd, back;
        if (!door_chord(c, yaw, &fwd, &back)) continue;
        const double w = fwd + back;
        if (w > best.width_m + 1e-9 || (w > best.width_m - 1e-9 && off.norm() >= best.offset_m)) {
          continue;
        }
        // Nothing stands in the opening: its middle is clear all round to about half its
        // width (a chord squeezed beside a drawn panel is not).
        const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
        const Eigen::Vector2d mid = c + 0.5 * (fwd - back) * u;
        const double clear_m = s.mid_clearance * 0.5 * w;
        bool clear = true;
        for (int k = 0; k < 16 && clear; ++k) {
          clear = caster.Cast(mid, k * M_PI / 8, clear_m) >= clear_m;
        }
        if (!clear) continue;
        // A gap in a wall widens on both sides; a corridor's width does not.
        const Eigen::Vector2d n(-u.y(), u.x());
        bool flares = true;
        for (double side : {-1.0, 1.0}) {
          double f2, b2;
          chord(c + side * s.flare_offset_m * n, yaw, s.max_width_m + s.flare_gain_m, &f2, &b2);
          flares = flares && f2 + b2 >= w + s.flare_gain_m;
        }
        if (!flares) continue;
        best = {w, off.norm(), yaw, c};
      }
    }
  }
  if (!std::isfinite(best.width_m)) return std::nullopt;
  // The jambs on the wall's centreline: the middle of the stretch across the wall where
  // the chord keeps (about) its width.
  const Eigen::Vector2d u(std::cos(best.yaw), std::sin(best.yaw)), n(-u.y(), u.x());
  const double step = half_cell_m;
  double lo = 0.0, hi = 0.0;
  for (double side : {-1.0, 1.0}) {
    double& end = side < 0 ? lo : hi;
    for (int k = 1; k * step <= s.flare_offset_m; ++k) {
      double fwd, back;
      if (!door_chord(best.c + side * k * step * n, best.yaw, &fwd, &back) ||
          fwd + back > best.width_m + 2 * half_cell_m) {
        break;
      }
      end = side * k * step;
    }
  }
  const Eigen::Vector2d c = best.c + 0.5 * (lo + hi) * n;
  double fwd, back;
  if (!door_chord(c, best.yaw, &fwd, &back)) return std::nullopt;
  common::map::Doorway door;
  door.jamb_a_m = c - back * u;
  door.jamb_b_m = c + fwd * u;
  // The label sits at the jambs' midpoint: it must still match the detection.
  if ((0.5 * (door.jamb_a_m + door.jamb_b_m) - p_m).norm() > s.radius_m + 1e-9) return std::nullopt;
  return door;
}

common::map::MapLabels DetectedLabels(const MapDetection& d, const std::string& map_path) {
  common::map::MapLabels labels;
  labels.map = map_path;
  const sim::world::RayCaster caster(d.map, sim::world::UnknownPolicy::kHit);
  const sim::plan::CorridorGraph& g = d.walk.graph;
  constexpr double kIntersectionReachM = 3.0;  // a mouth lies about a corridor width away
  auto round_mm = [](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000);
  };
  for (const TrackedFeature& f : d.run.features) {
    common::map::Feature x;
    x.cls = f.cls;
    x.position_m = round_mm(f.position_m);
    if (f.cls == FeatureClass::kCorridor) {
      x.id = "c" + std::to_string(f.id);
      int nearest = -1;
      double nearest_m = kIntersectionReachM;
      for (size_t v = 0; v < g.nodes.size(); ++v) {
        if (g.nodes[v].kind != sim::plan::NodeKind::kJunction) continue;
        const double dist = (g.nodes[v].position_m - f.position_m).norm();
        if (dist <= nearest_m) {
          nearest_m = dist;
          nearest = static_cast<int>(v);
        }
      }
      if (nearest >= 0) x.intersection = "x" + std::to_string(nearest);
    } else {
      x.id = "d" + std::to_string(f.id);
      if (std::optional<common::map::Doorway> door = EstimateDoorway(d.map, caster, f.position_m)) {
        door->jamb_a_m = round_mm(door->jamb_a_m);
        door->jamb_b_m = round_mm(door->jamb_b_m);
        // The midpoint to 0.1 mm (so within labels check's 0.05 m), short in the file.
        const Eigen::Vector2d mid = 0.5 * (door->jamb_a_m + door->jamb_b_m);
        x.position_m = {std::round(mid.x() * 1e4) / 1e4, std::round(mid.y() * 1e4) / 1e4};
        x.door = door;
      }
    }
    labels.features.push_back(x);
  }
  return labels;
}

}  // namespace navfeat::infer
