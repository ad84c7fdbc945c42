#include "infer/eval/frames.h"

#include <chrono>

namespace navfeat::infer::eval {

FrameLabels LabelsInView(const std::vector<dataset::FrameFeature>& features,
                         const dataset::GridOptions& grid) {
  FrameLabels out;
  // targets.h's rule, replayed to know WHICH label is dropped: per cell the label nearest
  // the cell centre wins, ties to the lower class, then to the earlier label.
  std::vector<int> winner(static_cast<size_t>(grid.cells) * grid.cells, -1);
  std::vector<double> best_d2(winner.size(), 0.0);
  std::vector<int> cell_of;
  for (size_t index = 0; index < features.size(); ++index) {
    const dataset::FrameFeature& f = features[index];
    int row, col;
    double x, y;
    if (!dataset::LocateInGrid(f.position_m, grid, row, col, x, y)) continue;
    const int cell = row * grid.cells + col;
    const double d2 = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5);
    const int k = static_cast<int>(out.labels.size());
    out.labels.push_back({f.cls, 1.0f, f.position_m});
    out.feature_index.push_back(static_cast<int>(index));
    cell_of.push_back(cell);
    const int w = winner[cell];
    if (w < 0 || d2 < best_d2[cell] ||
        (d2 == best_d2[cell] && static_cast<int>(f.cls) < static_cast<int>(out.labels[w].cls))) {
      winner[cell] = k;
      best_d2[cell] = d2;
    }
  }
  out.collided.resize(out.labels.size());
  for (size_t k = 0; k < out.labels.size(); ++k) {
    out.collided[k] = winner[cell_of[k]] != static_cast<int>(k);
    if (out.collided[k]) ++out.collided_per_class[static_cast<int>(out.labels[k].cls)];
  }
  return out;
}

ObservabilityCheck ObservabilityFor(const FeatureDetector& detector, double crop_m) {
  ObservabilityCheck c;
  c.observed_in = dataset::ObservedIn::kLaserOrGmap;
  c.input = {crop_m, 160};
  if (const auto* net = dynamic_cast<const NetworkDetector*>(&detector)) {
    c.input.size_px = net->config().input_size;
    if (net->kind() == ModelKind::kLaser) c.observed_in = dataset::ObservedIn::kLaser;
    if (net->kind() == ModelKind::kMap) c.observed_in = dataset::ObservedIn::kGmap;
  }
  return c;
}

dataset::Sample UnaugmentedInputs(const dataset::Frame& frame, const dataset::InputOptions& input) {
  return dataset::MakeSample(frame, dataset::Similarity{}, input);
}

void MarkObservable(const dataset::Sample& sample, const ObservabilityCheck& check,
                    FrameLabels& labels) {
  labels.observable.assign(labels.labels.size(), true);
  labels.unobservable_per_class.fill(0);
  if (check.observed_in == dataset::ObservedIn::kAll) return;
  for (size_t k = 0; k < labels.labels.size(); ++k) {
    labels.observable[k] = dataset::LabelObservable(
        check.observed_in, sample.laser.data(), sample.gmap.data(), check.input.size_px,
        check.input.resolution_m(), labels.labels[k].position_m, check.rule);
    if (!labels.observable[k])
      ++labels.unobservable_per_class[static_cast<int>(labels.labels[k].cls)];
  }
}

std::vector<ScoredPoint> ToScoredPoints(const std::vector<Detection>& detections) {
  std::vector<ScoredPoint> out;
  out.reserve(detections.size());
  for (const Detection& d : detections) out.push_back({d.cls, d.probability, d.position_robot_m});
  return out;
}

void FrameEvaluation::Add(const std::vector<ScoredPoint>& detections, const FrameLabels& labels,
                          const MatchOptions& options) {
  matches.Add(detections, labels.labels, options);
  observable_matches.Add(detections, labels.labels, options, labels.observable);
  for (int k = 0; k < kNumClasses; ++k) {
    collided[k] += labels.collided_per_class[k];
    unobservable[k] += labels.unobservable_per_class[k];
  }
  ++frames;
}

std::vector<size_t> ChooseFrames(const std::vector<size_t>& frames, size_t stride,
                                 size_t max_frames) {
  std::vector<size_t> chosen;
  for (size_t k = 0; k < frames.size(); k += std::max<size_t>(1, stride)) {
    if (max_frames > 0 && chosen.size() >= max_frames) break;
    chosen.push_back(frames[k]);
  }
  return chosen;
}

FrameEvaluation EvaluateFrames(const dataset::Dataset& dataset, const std::vector<size_t>& frames,
                               FeatureDetector& detector, const FrameEvalOptions& options,
                               const std::function<void(size_t, size_t)>& progress) {
  const std::vector<size_t> chosen = ChooseFrames(frames, options.stride, options.max_frames);
  FrameEvaluation eval;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const dataset::Frame frame = dataset.Read(chosen[k]);
    const DetectorInput input = InputFromFrame(frame);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Detection> detections = detector.Detect(input);
    eval.detect_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<ScoredPoint> kept;
    for (const ScoredPoint& p : ToScoredPoints(detections)) {
      if (p.probability >= options.min_threshold) kept.push_back(p);
    }
    FrameLabels labels = LabelsInView(frame.features, options.grid);
    if (options.observability.observed_in != dataset::ObservedIn::kAll) {
      MarkObservable(UnaugmentedInputs(frame, options.observability.input), options.observability,
                     labels);
    }
    eval.Add(kept, labels, options.match);
    if (progress) progress(k + 1, chosen.size());
  }
  return eval;
}

}  // namespace navfeat::infer::eval
