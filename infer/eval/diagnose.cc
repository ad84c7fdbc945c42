#include "infer/eval/diagnose.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "dataset/show.h"
#include "infer/eval/report.h"
#include "infer/feature_map.h"

namespace navfeat::infer::eval {

const char* CategoryName(Category c) {
  static constexpr const char* kNames[kNumCategories] = {
      "closed door", "open doorway", "intersection", "confusion", "recess",
      "plain wall",  "wall (other)", "clutter",      "open space"};
  return kNames[static_cast<int>(c)];
}

namespace {

using common::map::OccupancyGrid;

bool Occupied(const OccupancyGrid& map, int ix, int iy) {
  return map.Contains(ix, iy) && map.IsOccupied(ix, iy);
}

// The occupied cell whose centre is nearest to grid point g within radius_cells.
std::optional<Eigen::Vector2i> NearestOccupied(const OccupancyGrid& map, const Eigen::Vector2d& g,
                                               double radius_cells) {
  const int r = static_cast<int>(std::ceil(radius_cells)) + 1;
  const int cx = static_cast<int>(std::floor(g.x())), cy = static_cast<int>(std::floor(g.y()));
  std::optional<Eigen::Vector2i> best;
  double best_d2 = radius_cells * radius_cells;
  for (int iy = cy - r; iy <= cy + r; ++iy) {
    for (int ix = cx - r; ix <= cx + r; ++ix) {
      if (!Occupied(map, ix, iy)) continue;
      const double d2 = (Eigen::Vector2d(ix + 0.5, iy + 0.5) - g).squaredNorm();
      if (d2 <= best_d2 && (!best || d2 < best_d2)) {
        best = Eigen::Vector2i(ix, iy);
        best_d2 = d2;
      }
    }
  }
  return best;
}

// q's 8-connected occupied component inside the window of half side w cells around q.
struct Component {
  std::vector<Eigen::Vector2i> cells;
  bool touches_border = false;
};

Component FollowComponent(const OccupancyGrid& map, const Eigen::Vector2i& q, int w) {
  Component c;
  const int side = 2 * w + 1;
  std::vector<uint8_t> seen(static_cast<size_t>(side) * side, 0);
  auto key = [&](const Eigen::Vector2i& p) {
    return static_cast<size_t>(p.y() - q.y() + w) * side + (p.x() - q.x() + w);
  };
  std::vector<Eigen::Vector2i> stack = {q};
  seen[key(q)] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i p = stack.back();
    stack.pop_back();
    c.cells.push_back(p);
    if (std::abs(p.x() - q.x()) == w || std::abs(p.y() - q.y()) == w) c.touches_border = true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector2i n(p.x() + dx, p.y() + dy);
        if (std::abs(n.x() - q.x()) > w || std::abs(n.y() - q.y()) > w) continue;
        if (seen[key(n)] || !Occupied(map, n.x(), n.y())) continue;
        seen[key(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  return c;
}

double ExtentCells(const std::vector<Eigen::Vector2i>& cells) {
  Eigen::Vector2i lo = cells[0], hi = cells[0];
  for (const Eigen::Vector2i& p : cells) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff() + 1.0;
}

// Principal axis of the cells within radius_cells of q (unit vector, grid units).
Eigen::Vector2d WallDirection(const std::vector<Eigen::Vector2i>& cells, const Eigen::Vector2i& q,
                              double radius_cells) {
  std::vector<Eigen::Vector2d> near;
  for (const Eigen::Vector2i& p : cells) {
    if ((p - q).cast<double>().norm() <= radius_cells) near.push_back(p.cast<double>());
  }
  if (near.size() < 2) return {1.0, 0.0};
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : near) mean += p;
  mean /= static_cast<double>(near.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : near) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  return eig.eigenvectors().col(1).normalized();  // eigenvalues ascending
}

enum class Sample : uint8_t { kFace, kSetBack, kDeep, kFront };

}  // namespace

Category MapCategory(const OccupancyGrid& map, const Eigen::Vector2d& p_world_m,
                     const CategoryOptions& o) {
  const double res = map.resolution_m();
  const Eigen::Vector2d g = map.WorldToGrid(p_world_m);
  const std::optional<Eigen::Vector2i> q = NearestOccupied(map, g, o.occupied_radius_m / res);
  if (!q) return Category::kOpenSpace;
  const Component comp =
      FollowComponent(map, *q, static_cast<int>(std::lround(o.clutter_window_half_m / res)));
  if (!comp.touches_border && ExtentCells(comp.cells) * res < o.clutter_max_extent_m) {
    return Category::kClutter;
  }
  const Eigen::Vector2d d = WallDirection(comp.cells, *q, o.direction_radius_m / res);
  Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d qc = q->cast<double>() + Eigen::Vector2d(0.5, 0.5);
  // The free side: more free cells within occupied_radius of q.
  int balance = 0;
  const int r = static_cast<int>(std::ceil(o.occupied_radius_m / res));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int ix = q->x() + dx, iy = q->y() + dy;
      if (dx * dx + dy * dy > r * r || !map.Contains(ix, iy) || !map.IsFree(ix, iy)) continue;
      const double side = Eigen::Vector2d(dx, dy).dot(n);
      balance += side > 0 ? 1 : side < 0 ? -1 : 0;
    }
  }
  if (balance < 0) n = -n;
  // Depth profile along the wall, in metres.
  const int half = static_cast<int>(std::lround(o.profile_half_length_m / res));
  const double step = 0.25;  // cells
  std::vector<double> depth;
  for (int i = -half; i <= half; ++i) {
    const Eigen::Vector2d start = qc + d * i + n * (o.profile_offset_m / res);
    double found = std::nan("");
    for (double t = 0.0; t <= o.profile_reach_m / res; t += step) {
      const Eigen::Vector2d x = start - n * t;
      if (Occupied(map, static_cast<int>(std::floor(x.x())), static_cast<int>(std::floor(x.y())))) {
        found = t * res;
        break;
      }
    }
    depth.push_back(found);
  }
  std::vector<double> finite;
  for (double v : depth) {
    if (!std::isnan(v)) finite.push_back(v);
  }
  if (finite.empty()) return Category::kOtherWall;
  std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
  const double face = finite[finite.size() / 2];
  std::vector<Sample> kind;
  for (double v : depth) {
    kind.push_back(std::isnan(v) || v > face + o.recess_max_depth_m ? Sample::kDeep
                   : v < face - o.face_tolerance_m                  ? Sample::kFront
                   : v > face + o.face_tolerance_m                  ? Sample::kSetBack
                                                                    : Sample::kFace);
  }
  const double s_p = (g - qc).dot(d) * res;  // the point along the wall, metres
  auto s_of = [&](int k) { return (k - half) * res; };
  auto face_near = [&](int from, int dir) {
    for (int j = 1; j <= 2; ++j) {
      const int k = from + dir * j;
      if (k >= 0 && k < static_cast<int>(kind.size()) && kind[k] == Sample::kFace) return true;
    }
    return false;
  };
  for (int a = 0; a < static_cast<int>(kind.size());) {
    if (kind[a] != Sample::kSetBack) {
      ++a;
      continue;
    }
    int b = a;
    while (b + 1 < static_cast<int>(kind.size()) && kind[b + 1] == Sample::kSetBack) ++b;
    const double width_m = (b - a + 1) * res;
    if (width_m >= o.recess_min_width_m && width_m <= o.recess_max_width_m && face_near(a, -1) &&
        face_near(b, 1) && s_p >= s_of(a) - o.near_along_wall_m &&
        s_p <= s_of(b) + o.near_along_wall_m) {
      return Category::kRecess;
    }
    a = b + 1;
  }
  bool plain = true;
  for (int k = 0; k < static_cast<int>(kind.size()); ++k) {
    if (std::abs(s_of(k) - s_p) <= o.near_along_wall_m && kind[k] != Sample::kFace) plain = false;
  }
  return plain ? Category::kPlainWall : Category::kOtherWall;
}

Categorised Categorise(const OccupancyGrid& map, const Eigen::Vector2d& p_world_m, FeatureClass cls,
                       const std::vector<PlacedLabel>& labels, const CategoryOptions& o) {
  const PlacedLabel* nearest = nullptr;
  double best = o.label_radius_m;
  for (const PlacedLabel& l : labels) {
    const double dist = (l.position_m - p_world_m).norm();
    if (dist <= best) {
      best = dist;
      nearest = &l;
    }
  }
  if (nearest != nullptr) {
    if (nearest->cls != cls) return {Category::kConfusion, nearest->cls};
    const Category c = cls == FeatureClass::kClosedRoom ? Category::kClosedDoor
                       : cls == FeatureClass::kOpenRoom ? Category::kOpenDoorway
                                                        : Category::kIntersection;
    return {c, nearest->cls};
  }
  return {MapCategory(map, p_world_m, o), std::nullopt};
}

int DistanceBin(double distance_m) {
  return std::clamp(static_cast<int>(std::floor(distance_m / 2.0)), 0, kNumDistanceBins - 1);
}

const char* DistanceBinName(int bin) {
  static constexpr const char* kNames[kNumDistanceBins] = {"0-2 m", "2-4 m", "4-6 m"};
  return kNames[bin];
}

namespace {

std::vector<Detection> AtOperatingPoint(const std::vector<Detection>& detections,
                                        const nn::ClassThresholds& thresholds) {
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    if (d.probability >= thresholds[static_cast<int>(d.cls)]) kept.push_back(d);
  }
  return kept;
}

FrameLabels ObservedLabels(const dataset::Frame& frame, const DiagnoseOptions& o) {
  FrameLabels labels = LabelsInView(frame.features, o.grid);
  if (o.observability.observed_in != dataset::ObservedIn::kAll) {
    MarkObservable(UnaugmentedInputs(frame, o.observability.input), o.observability, labels);
  }
  return labels;
}

// P(cls) predicted at a robot-frame point: the output cell's, or the most probable
// detection of the class within the match radius.
float PredictedAt(const Eigen::Vector2d& p, FeatureClass cls,
                  const std::vector<Detection>& detections, const std::vector<float>* cells,
                  const DiagnoseOptions& o) {
  int row, col;
  double x, y;
  if (cells != nullptr && dataset::LocateInGrid(p, o.grid, row, col, x, y)) {
    const float* v =
        cells->data() + (static_cast<size_t>(row) * o.grid.cells + col) * dataset::kTargetChannels;
    return v[0] * v[3 + static_cast<int>(cls)];
  }
  float best = 0.0f;
  for (const Detection& d : detections) {
    if (d.cls == cls && (d.position_robot_m - p).norm() <= o.match.radius_m) {
      best = std::max(best, d.probability);
    }
  }
  return best;
}

}  // namespace

void DiagnoseFrame(const dataset::Frame& frame, size_t index,
                   const std::vector<Detection>& detections, const std::vector<float>* cells,
                   const OccupancyGrid& map, const DiagnoseOptions& o, Diagnosis& out) {
  const std::vector<Detection> kept = AtOperatingPoint(detections, o.thresholds);
  const std::vector<ScoredPoint> dets = ToScoredPoints(kept);
  const FrameLabels labels = ObservedLabels(frame, o);
  const Matching m = MatchGreedy(dets, labels.labels, o.match);
  const ClassCounts counts = CountMatches(dets, labels.labels, m);
  for (int k = 0; k < kNumClasses; ++k) out.counts[k] += counts[k];
  ++out.frames;

  const Pose2 pose(frame.true_pose);
  std::vector<PlacedLabel> placed;
  for (const dataset::FrameFeature& f : frame.features) {
    placed.push_back({f.cls, pose.Apply(f.position_m)});
  }
  auto make_case = [&](bool fp, const ScoredPoint& p) {
    DiagnosedCase c;
    c.false_positive = fp;
    c.cls = p.cls;
    c.probability = p.probability;
    c.distance_m = p.position_m.norm();
    c.frame = index;
    c.map = frame.map;
    c.position_robot_m = p.position_m;
    return c;
  };
  for (size_t d = 0; d < dets.size(); ++d) {
    if (m.label_of_detection[d] >= 0) continue;
    DiagnosedCase c = make_case(true, dets[d]);
    c.what = Categorise(map, pose.Apply(c.position_robot_m), c.cls, placed, o.category);
    const int k = static_cast<int>(c.cls);
    ++out.fp_category[k][static_cast<int>(c.what.category)];
    ++out.fp_distance[k][DistanceBin(c.distance_m)];
    out.cases.push_back(std::move(c));
  }
  for (size_t l = 0; l < labels.labels.size(); ++l) {
    const ScoredPoint& label = labels.labels[l];
    const int k = static_cast<int>(label.cls);
    const bool observable = labels.observable.empty() || labels.observable[l];
    ++out.labels_distance[k][DistanceBin(label.position_m.norm())];
    out.unobservable_labels[k] += !observable;
    if (m.detection_of_label[l] >= 0) continue;
    DiagnosedCase c = make_case(false, label);
    c.probability = PredictedAt(label.position_m, label.cls, detections, cells, o);
    c.observable = observable;
    std::vector<PlacedLabel> others = placed;
    others.erase(others.begin() + labels.feature_index[l]);
    c.what = Categorise(map, pose.Apply(c.position_robot_m), c.cls, others, o.category);
    ++out.fn_category[k][static_cast<int>(c.what.category)];
    ++out.fn_distance[k][DistanceBin(c.distance_m)];
    out.unobservable_fn[k] += !observable;
    out.cases.push_back(std::move(c));
  }
  // Confusion: labels vs the most probable detection within the radius; detections alone.
  auto nothing = kNumClasses;
  for (const ScoredPoint& label : labels.labels) {
    int best = -1;
    for (size_t d = 0; d < dets.size(); ++d) {
      if ((dets[d].position_m - label.position_m).norm() > o.match.radius_m) continue;
      if (best < 0 || dets[d].probability > dets[best].probability) best = static_cast<int>(d);
    }
    ++out.confusion[static_cast<int>(label.cls)]
                   [best < 0 ? nothing : static_cast<int>(dets[best].cls)];
  }
  for (const ScoredPoint& d : dets) {
    bool near = false;
    for (const ScoredPoint& label : labels.labels) {
      near = near || (d.position_m - label.position_m).norm() <= o.match.radius_m;
    }
    if (!near) ++out.confusion[nothing][static_cast<int>(d.cls)];
  }
}

MapCatalog::MapCatalog(std::string labels_dir, std::string maps_dir)
    : labels_dir_(std::move(labels_dir)), maps_dir_(std::move(maps_dir)) {}

std::string MapCatalog::MapPath(const std::string& name) const {
  namespace fs = std::filesystem;
  if (!maps_dir_.empty()) {
    const fs::path p = fs::path(maps_dir_) / (name + ".yaml");
    if (!fs::exists(p)) {
      throw common::FileError(p.string(), "map " + name,
                              "no such map YAML in --maps (the frame's map name + .yaml)");
    }
    return p.string();
  }
  const fs::path labels = fs::path(labels_dir_) / (name + ".yaml");
  if (!fs::exists(labels)) {
    throw common::FileError(labels.string(), "map " + name,
                            "no labels file of this map (give --labels DIR or --maps DIR)");
  }
  return (labels.parent_path() / common::map::LoadLabels(labels.string()).map).string();
}

const OccupancyGrid& MapCatalog::Get(const std::string& name) {
  for (const auto& [n, grid] : loaded_) {
    if (n == name) return grid;
  }
  loaded_.emplace_back(name, common::map::LoadMap(MapPath(name)));
  return loaded_.back().second;
}

Diagnosis Diagnose(const dataset::Dataset& dataset, const std::vector<size_t>& frames,
                   FeatureDetector& detector, const MapLookup& maps, const DiagnoseOptions& o,
                   const std::function<void(size_t, size_t)>& progress) {
  const std::vector<size_t> chosen = ChooseFrames(frames, o.stride, o.max_frames);
  const auto* net = dynamic_cast<const NetworkDetector*>(&detector);
  DiagnoseOptions own = o;
  if (net) own.grid = net->grid();  // the output cells PredictedAt reads
  Diagnosis out;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const dataset::Frame frame = dataset.Read(chosen[k]);
    const std::vector<Detection> detections = detector.Detect(InputFromFrame(frame));
    DiagnoseFrame(frame, chosen[k], detections, net ? &net->last_output() : nullptr,
                  maps(frame.map), own, out);
    if (progress) progress(k + 1, chosen.size());
  }
  return out;
}

std::vector<DiagnosedCase> WorstCases(const Diagnosis& d, size_t k) {
  std::vector<DiagnosedCase> fp, fn;
  for (const DiagnosedCase& c : d.cases) (c.false_positive ? fp : fn).push_back(c);
  std::stable_sort(fp.begin(), fp.end(), [](const DiagnosedCase& a, const DiagnosedCase& b) {
    return a.probability > b.probability;
  });
  std::stable_sort(fn.begin(), fn.end(), [](const DiagnosedCase& a, const DiagnosedCase& b) {
    return a.probability < b.probability;
  });
  fp.resize(std::min(fp.size(), k));
  fn.resize(std::min(fn.size(), k));
  fp.insert(fp.end(), fn.begin(), fn.end());
  return fp;
}

namespace {

std::string Share(int64_t n, int64_t total) {
  if (total == 0 || n == 0) return std::to_string(n);
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%lld (%.0f %%)", static_cast<long long>(n),
                100.0 * static_cast<double>(n) / static_cast<double>(total));
  return buf;
}

const char* ClassName(int k) { return common::map::ToString(static_cast<FeatureClass>(k)); }

std::string CategoryTable(const CategoryCounts& counts) {
  std::string text = "| class | total", sep = "|---|---:";
  for (int c = 0; c < kNumCategories; ++c) {
    text += std::string(" | ") + CategoryName(static_cast<Category>(c));
    sep += "|---:";
  }
  text += " |\n" + sep + "|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    int64_t total = 0;
    for (int64_t n : counts[k]) total += n;
    text += std::string("| ") + ClassName(k) + " | " + std::to_string(total);
    for (int c = 0; c < kNumCategories; ++c) text += " | " + Share(counts[k][c], total);
    text += " |\n";
  }
  return text;
}

std::string Ratio(int64_t a, int64_t b) { return std::to_string(a) + " / " + std::to_string(b); }

nlohmann::json CaseJson(const DiagnosedCase& c) {
  nlohmann::json j = {{"kind", c.false_positive ? "fp" : "fn"},
                      {"class", common::map::ToString(c.cls)},
                      {"probability", c.probability},
                      {"distance_m", c.distance_m},
                      {"category", CategoryName(c.what.category)},
                      {"frame", c.frame},
                      {"map", c.map},
                      {"x_m", c.position_robot_m.x()},
                      {"y_m", c.position_robot_m.y()}};
  if (c.what.label_class) j["label_class"] = common::map::ToString(*c.what.label_class);
  if (!c.false_positive) j["observable"] = c.observable;
  return j;
}

}  // namespace

std::string DiagnosisMarkdown(const Diagnosis& d, const std::string& header) {
  std::ostringstream s;
  s << header << "\n\n" << MetricsTable(d.counts);
  s << "\nFalse positives: what stands there (infer/eval/diagnose.h rules):\n\n"
    << CategoryTable(d.fp_category);
  s << "\nFalse negatives: what stands there (the missed label itself excluded):\n\n"
    << CategoryTable(d.fn_category);
  s << "\nFalse negatives / labels in view, by distance from the robot and by observability:\n\n"
    << "| class";
  for (int b = 0; b < kNumDistanceBins; ++b) s << " | " << DistanceBinName(b);
  s << " | observable | unobservable |\n|---|---:|---:|---:|---:|---:|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    int64_t labels = 0, fn = 0;
    s << "| " << ClassName(k);
    for (int b = 0; b < kNumDistanceBins; ++b) {
      s << " | " << Ratio(d.fn_distance[k][b], d.labels_distance[k][b]);
      labels += d.labels_distance[k][b];
      fn += d.fn_distance[k][b];
    }
    s << " | " << Ratio(fn - d.unobservable_fn[k], labels - d.unobservable_labels[k]) << " | "
      << Ratio(d.unobservable_fn[k], d.unobservable_labels[k]) << " |\n";
  }
  s << "\nFalse positives by distance from the robot:\n\n| class";
  for (int b = 0; b < kNumDistanceBins; ++b) s << " | " << DistanceBinName(b);
  s << " |\n|---|---:|---:|---:|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    s << "| " << ClassName(k);
    for (int b = 0; b < kNumDistanceBins; ++b) s << " | " << d.fp_distance[k][b];
    s << " |\n";
  }
  s << "\nConfusion: rows = labels in view (nothing: detections with no label within "
       "0.5 m), columns = the most probable detection within 0.5 m:\n\n"
    << "| label \\ detection | closed_room | open_room | corridor | nothing |\n"
    << "|---|---:|---:|---:|---:|\n";
  for (int r = 0; r <= kNumClasses; ++r) {
    s << "| " << (r < kNumClasses ? ClassName(r) : "nothing");
    for (int c = 0; c <= kNumClasses; ++c) {
      s << " | "
        << (r == kNumClasses && c == kNumClasses ? "–" : std::to_string(d.confusion[r][c]));
    }
    s << " |\n";
  }
  return s.str();
}

nlohmann::json DiagnosisJson(const Diagnosis& d, const std::vector<DiagnosedCase>& worst) {
  nlohmann::json classes;
  for (int k = 0; k < kNumClasses; ++k) {
    nlohmann::json fp, fn, fn_bins, fp_bins;
    for (int c = 0; c < kNumCategories; ++c) {
      fp[CategoryName(static_cast<Category>(c))] = d.fp_category[k][c];
      fn[CategoryName(static_cast<Category>(c))] = d.fn_category[k][c];
    }
    for (int b = 0; b < kNumDistanceBins; ++b) {
      fn_bins[DistanceBinName(b)] = {{"fn", d.fn_distance[k][b]},
                                     {"labels", d.labels_distance[k][b]}};
      fp_bins[DistanceBinName(b)] = d.fp_distance[k][b];
    }
    nlohmann::json j = CountsJson(d.counts[k]);
    j["fp_categories"] = fp;
    j["fn_categories"] = fn;
    j["fn_by_distance"] = fn_bins;
    j["fp_by_distance"] = fp_bins;
    j["unobservable_labels"] = d.unobservable_labels[k];
    j["unobservable_fn"] = d.unobservable_fn[k];
    classes[ClassName(k)] = j;
  }
  nlohmann::json confusion;
  for (int r = 0; r <= kNumClasses; ++r) {
    nlohmann::json row;
    for (int c = 0; c <= kNumClasses; ++c) {
      if (r < kNumClasses || c < kNumClasses) {
        row[c < kNumClasses ? ClassName(c) : "nothing"] = d.confusion[r][c];
      }
    }
    confusion[r < kNumClasses ? ClassName(r) : "nothing"] = row;
  }
  nlohmann::json worst_j = nlohmann::json::array(), cases = nlohmann::json::array();
  for (const DiagnosedCase& c : worst) worst_j.push_back(CaseJson(c));
  for (const DiagnosedCase& c : d.cases) cases.push_back(CaseJson(c));
  return {{"frames", d.frames},
          {"classes", classes},
          {"confusion", confusion},
          {"gallery", worst_j},
          {"cases", cases}};
}

namespace {

constexpr int kPanelPx = 240, kCaptionPx = 40, kGapPx = 10, kTilesPerRow = 3;

cv::Point ToPanel(const Eigen::Vector2d& p_robot_m, double crop_m) {
  const Eigen::Vector2d uv =
      dataset::RobotToImage(p_robot_m, kPanelPx, kPanelPx, crop_m / kPanelPx);
  return {static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y()))};
}

void DrawTile(cv::Mat& canvas, cv::Point origin, const DiagnosedCase& c,
              const dataset::Frame& frame, FeatureDetector& detector, const DiagnoseOptions& o) {
  const dataset::Sample inputs = UnaugmentedInputs(frame, o.observability.input);
  const std::vector<Detection> kept =
      AtOperatingPoint(detector.Detect(InputFromFrame(frame)), o.thresholds);
  const FrameLabels labels = LabelsInView(frame.features, o.grid);
  const double crop_m = o.observability.input.crop_m;
  const int n = o.observability.input.size_px;
  const std::vector<float>* images[2] = {&inputs.gmap, &inputs.laser};
  const char* names[2] = {"GMap", "laser"};
  for (int i = 0; i < 2; ++i) {
    cv::Mat panel = dataset::InputImage(images[i]->data(), n, kPanelPx);
    for (const ScoredPoint& l : labels.labels) {
      cv::circle(panel, ToPanel(l.position_m, crop_m), 6, ClassColor(l.cls), 1, cv::LINE_AA);
    }
    for (const Detection& d : kept) {
      cv::drawMarker(panel, ToPanel(d.position_robot_m, crop_m), ClassColor(d.cls),
                     cv::MARKER_CROSS, 8, 1, cv::LINE_AA);
    }
    const cv::Point p = ToPanel(c.position_robot_m, crop_m);
    if (c.false_positive) {
      cv::drawMarker(panel, p, ClassColor(c.cls), cv::MARKER_CROSS, 22, 3, cv::LINE_AA);
    } else {
      const int r = static_cast<int>(std::lround(o.match.radius_m / crop_m * kPanelPx));
      cv::circle(panel, p, r, ClassColor(c.cls), 2, cv::LINE_AA);
    }
    cv::arrowedLine(panel, ToPanel({0, 0}, crop_m), ToPanel({0.5, 0}, crop_m), {0, 0, 230}, 2,
                    cv::LINE_AA, 0, 0.35);
    cv::putText(panel, names[i], {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 200}, 1,
                cv::LINE_AA);
    panel.copyTo(canvas(cv::Rect(origin.x + i * kPanelPx, origin.y, kPanelPx, kPanelPx)));
  }
  char line1[160], line2[160];
  std::snprintf(line1, sizeof(line1), "%s %s p=%.2f %.1f m%s", c.false_positive ? "FP" : "FN",
                common::map::ToString(c.cls), c.probability, c.distance_m,
                c.false_positive ? "" : (c.observable ? " observable" : " unobservable"));
  std::snprintf(line2, sizeof(line2), "%s%s%s | %s #%zu", CategoryName(c.what.category),
                c.what.label_class ? ": " : "",
                c.what.label_class ? common::map::ToString(*c.what.label_class) : "", c.map.c_str(),
                c.frame);
  const cv::Scalar text(30, 30, 30);
  cv::putText(canvas, line1, origin + cv::Point(2, kPanelPx + 15), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              text, 1, cv::LINE_AA);
  cv::putText(canvas, line2, origin + cv::Point(2, kPanelPx + 33), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              text, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat RenderGallery(const dataset::Dataset& dataset, const std::vector<DiagnosedCase>& cases,
                      FeatureDetector& detector, const DiagnoseOptions& o) {
  // FPs fill the first rows, FNs start on a row of their own.
  std::vector<cv::Point> slots;
  int row = 0, col = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    if (k > 0 && cases[k - 1].false_positive && !cases[k].false_positive && col > 0) {
      ++row;
      col = 0;
    }
    slots.push_back({col * (2 * kPanelPx + kGapPx), row * (kPanelPx + kCaptionPx + kGapPx)});
    if (++col == kTilesPerRow) {
      ++row;
      col = 0;
    }
  }
  const int rows = std::max(1, row + (col > 0));
  cv::Mat canvas(rows * (kPanelPx + kCaptionPx + kGapPx),
                 kTilesPerRow * (2 * kPanelPx + kGapPx) - kGapPx, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  if (cases.empty()) {
    cv::putText(canvas, "no false positives or false negatives", {20, kPanelPx / 2},
                cv::FONT_HERSHEY_SIMPLEX, 0.8, {0, 0, 200}, 2, cv::LINE_AA);
  }
  for (size_t k = 0; k < cases.size(); ++k) {
    DrawTile(canvas, slots[k], cases[k], dataset.Read(cases[k].frame), detector, o);
  }
  return canvas;
}

}  // namespace navfeat::infer::eval
