#include "infer/feature_map.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "common/error.h"
#include "infer/match.h"
#include "slam/local_map.h"

namespace navfeat::infer {
namespace {

using ordered_json = nlohmann::ordered_json;

float FeatureProbability(const TrackedFeature& f) {
  return static_cast<float>(f.class_probability[static_cast<int>(f.cls)]);
}

ordered_json Point(const Eigen::Vector2d& p) {
  // Millimetres are enough and keep the file diff-friendly.
  return ordered_json::array({std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});
}

}  // namespace

LocalAlignment LocalAlignmentOf(const RunResult& run) {
  std::vector<Pose2> slam, truth;
  for (const slam::TrajectoryPoint& t : run.trajectory) slam.push_back(t.pose);
  for (const Eigen::Vector3d& t : run.true_trajectory) truth.emplace_back(t);
  return LocalAlignment(std::move(slam), std::move(truth));
}

std::vector<LabelPoint> LabelsInMapFrame(const RunResult& run, Alignment alignment) {
  std::vector<LabelPoint> out;
  if (!run.labels || !run.world_from_map) return out;
  const Pose2 map_from_world = run.world_from_map->Inverse();
  std::optional<LocalAlignment> local;
  if (alignment == Alignment::kLocal) local.emplace(LocalAlignmentOf(run));
  for (size_t i = 0; i < run.labels->features.size(); ++i) {
    const common::map::Feature& f = run.labels->features[i];
    LabelPoint l;
    l.cls = f.cls;
    l.position_m =
        (local ? local->MapFromWorldAt(f.position_m) : map_from_world).Apply(f.position_m);
    l.counted = i < run.label_in_view.size() && run.label_in_view[i];
    l.id = f.id;
    out.push_back(l);
  }
  return out;
}

FeatureMatch FeatureMatchOf(const Matching& matching, const ClassCounts& counts,
                            const std::vector<int>& feature_index,
                            const std::vector<int>& label_index, size_t num_features,
                            size_t num_labels) {
  FeatureMatch m;
  m.label_of_feature.assign(num_features, -1);
  m.feature_of_label.assign(num_labels, -1);
  for (size_t d = 0; d < matching.label_of_detection.size(); ++d) {
    const int l = matching.label_of_detection[d];
    if (l < 0) continue;
    if (d >= feature_index.size() || static_cast<size_t>(l) >= label_index.size() ||
        feature_index[d] < 0 || static_cast<size_t>(feature_index[d]) >= num_features ||
        label_index[l] < 0 || static_cast<size_t>(label_index[l]) >= num_labels) {
      throw common::Error("FeatureMatchOf: matched detection " + std::to_string(d) + " or label " +
                          std::to_string(l) + " is outside the lists given");
    }
    m.label_of_feature[feature_index[d]] = label_index[l];
    m.feature_of_label[label_index[l]] = feature_index[d];
  }
  for (int c = 0; c < kNumClasses; ++c) {
    m.tp[c] = static_cast<int>(counts[c].tp);
    m.fp[c] = static_cast<int>(counts[c].fp);
    m.fn[c] = static_cast<int>(counts[c].fn);
  }
  return m;
}

FeatureMatch MatchFeatures(const std::vector<TrackedFeature>& features,
                           const std::vector<LabelPoint>& labels, double radius_m) {
  // infer/match.h's rule over the features in id order (its probability ties go to the
  // lower index, here the lower id) and the counted labels only.
  std::vector<int> by_id(features.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::stable_sort(by_id.begin(), by_id.end(),
                   [&](int a, int b) { return features[a].id < features[b].id; });
  std::vector<ScoredPoint> dets, labs;
  for (int fi : by_id)
    dets.push_back({features[fi].cls, FeatureProbability(features[fi]), features[fi].position_m});
  std::vector<int> label_index;
  for (size_t li = 0; li < labels.size(); ++li) {
    if (!labels[li].counted) continue;
    labs.push_back({labels[li].cls, 1.0f, labels[li].position_m});
    label_index.push_back(static_cast<int>(li));
  }
  const Matching matching = MatchGreedy(dets, labs, {.radius_m = radius_m});
  return FeatureMatchOf(matching, CountMatches(dets, labs, matching), by_id, label_index,
                        features.size(), labels.size());
}

cv::Scalar ClassColor(FeatureClass cls) {
  switch (cls) {
    case FeatureClass::kClosedRoom:
      return {40, 170, 40};  // green
    case FeatureClass::kOpenRoom:
      return {220, 90, 20};  // blue
    case FeatureClass::kCorridor:
      return {170, 40, 150};  // purple
  }
  return {0, 0, 0};
}

std::string FeatureMapJson(const RunResult& run, const std::vector<LabelPoint>* labels,
                           const FeatureMatch* match) {
  return FeatureMapDocument(run, labels, match).dump(1) + "\n";
}

ordered_json FeatureMapDocument(const RunResult& run, const std::vector<LabelPoint>* labels,
                                const FeatureMatch* match) {
  ordered_json j;
  j["version"] = 1;
  j["source"] = run.source;
  j["detector"] = run.detector;
  j["frame"] = "slam_map";
  if (run.world_from_map) {
    const Pose2& w = *run.world_from_map;
    j["world_from_map"] = {w.x_m, w.y_m, w.yaw_rad};
  } else {
    j["world_from_map"] = nullptr;
  }
  const PipelineStats& s = run.stats;
  j["stats"] = {{"scans", s.scans},
                {"detector_frames", s.detector_frames},
                {"detections", s.detections},
                {"sentences", s.sentences},
                {"corrections", s.corrections},
                {"duration_s", s.duration_s},
                {"wall_s", s.wall_s},
                {"real_time_factor", s.real_time_factor()}};
  const TrackerOptions& t = run.tracker;
  j["tracker"] = {{"track_link", TrackLinkName(t.link)},
                  {"same_class_link_m",
                   {t.link.same_class_m[0], t.link.same_class_m[1], t.link.same_class_m[2]}},
                  {"cross_class_link_m", t.link.cross_class_m},
                  {"mode_split_m", {t.link.mode_m[0], t.link.mode_m[1], t.link.mode_m[2]}},
                  {"lifetime_s", t.lifetime_s},
                  {"track_support", TrackSupportName(t.support)},
                  {"min_frames", t.support.min_frames},
                  {"min_support", t.support.min_support},
                  {"anchor", AnchorName(run.anchor)}};
  auto features_json = [&](const std::vector<TrackedFeature>& fs, const FeatureMatch* m) {
    ordered_json arr = ordered_json::array();
    for (size_t i = 0; i < fs.size(); ++i) {
      const TrackedFeature& f = fs[i];
      ordered_json o;
      o["id"] = f.id;
      o["class"] = common::map::ToString(f.cls);
      o["probability"] = {f.class_probability[0], f.class_probability[1], f.class_probability[2]};
      o["position_m"] = Point(f.position_m);
      if (run.world_from_map)
        o["position_world_m"] = Point(run.world_from_map->Apply(f.position_m));
      o["num_points"] = f.num_points;
      o["num_frames"] = f.num_frames;
      o["support"] = f.support;
      o["first_seen_s"] = f.first_seen_s;
      o["last_seen_s"] = f.last_seen_s;
      o["final"] = f.final;
      if (m && labels) {
        const int li = m->label_of_feature[i];
        o["label"] = li >= 0 ? ordered_json((*labels)[li].id) : ordered_json(nullptr);
      }
      arr.push_back(o);
    }
    return arr;
  };
  j["features"] = features_json(run.features, match);
  if (!run.explored_features.empty()) {
    j["explored_features"] = features_json(run.explored_features, nullptr);
  }
  ordered_json sentences = ordered_json::array();
  for (const Sentence& st : run.sentences) {
    sentences.push_back({{"time_s", std::round(st.time_s * 100) / 100},
                         {"text", st.text},
                         {"feature_ids", st.feature_ids}});
  }
  j["sentences"] = sentences;
  if (match && labels) {
    ordered_json score;
    score["radius_m"] = 0.5;
    for (int c = 0; c < 3; ++c) {
      score[common::map::ToString(static_cast<FeatureClass>(c))] = {
          {"tp", match->tp[c]}, {"fp", match->fp[c]}, {"fn", match->fn[c]}};
    }
    ordered_json missed = ordered_json::array();
    for (size_t li = 0; li < labels->size(); ++li) {
      if (match->feature_of_label[li] < 0 && (*labels)[li].counted)
        missed.push_back((*labels)[li].id);
    }
    score["missed_labels"] = missed;
    j["score"] = score;
  }
  return j;
}

cv::Mat RenderRun(const RunResult& run, const std::vector<LabelPoint>* labels,
                  const FeatureMatch* match, int scale, double max_step_m) {
  const common::map::OccupancyGrid& map = run.slam_map;
  cv::Mat grey = map.width() > 0 ? slam::RenderMap(map) : cv::Mat(100, 100, CV_8UC1, 205);
  cv::Mat img;
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  auto px = [&](const Eigen::Vector2d& p) {
    if (map.width() == 0) return cv::Point(0, 0);
    const Eigen::Vector2d g = map.WorldToGrid(p);
    return cv::Point(static_cast<int>(std::lround(g.x() * scale)),
                     static_cast<int>(std::lround((map.height() - g.y()) * scale)));
  };
  const double cell_px = scale / map.info().resolution_m;  // pixels per metre
  for (size_t i = 1; i < run.trajectory.size(); ++i) {
    const Eigen::Vector2d a = run.trajectory[i - 1].pose.translation(),
                          b = run.trajectory[i].pose.translation();
    if ((b - a).norm() > max_step_m) continue;
    cv::line(img, px(a), px(b), cv::Scalar(60, 140, 255), 1, cv::LINE_AA);
  }
  const int r = std::max(3, static_cast<int>(std::lround(0.25 * cell_px)));
  if (labels && match) {
    for (size_t li = 0; li < labels->size(); ++li) {
      const LabelPoint& l = (*labels)[li];
      if (match->feature_of_label[li] >= 0 || !l.counted) continue;
      cv::circle(img, px(l.position_m), r + 2, ClassColor(l.cls), 2, cv::LINE_AA);  // miss: ○
    }
  }
  for (size_t i = 0; i < run.features.size(); ++i) {
    const TrackedFeature& f = run.features[i];
    const cv::Point c = px(f.position_m);
    cv::circle(img, c, r, ClassColor(f.cls), cv::FILLED, cv::LINE_AA);
    if (labels && match && match->label_of_feature[i] < 0) {  // false positive: ×
      const int d = r + 3;
      cv::line(img, c + cv::Point(-d, -d), c + cv::Point(d, d), cv::Scalar(0, 0, 230), 2);
      cv::line(img, c + cv::Point(-d, d), c + cv::Point(d, -d), cv::Scalar(0, 0, 230), 2);
    }
  }
  // Legend in a white band under the map, so it hides nothing.
  const bool scored = labels && match;
  cv::Mat band(scored ? 40 : 22, std::max(img.cols, 330), CV_8UC3, cv::Scalar(255, 255, 255));
  const char* names[3] = {"closed-room", "open-room", "corridor"};
  for (int k = 0; k < 3; ++k) {
    const int x = 10 + 110 * k;
    cv::circle(band, cv::Point(x, 11), 5, ClassColor(static_cast<FeatureClass>(k)), cv::FILLED);
    cv::putText(band, names[k], cv::Point(x + 9, 15), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  if (scored) {
    cv::putText(band, "x false positive, o missed label (0.5 m)", cv::Point(6, 33),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::Mat out(img.rows + band.rows, band.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, 0, img.cols, img.rows)));
  band.copyTo(out(cv::Rect(0, img.rows, band.cols, band.rows)));
  img = out;
  return img;
}

}  // namespace navfeat::infer
