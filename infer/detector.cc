#include "infer/detector.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "nn/inference.h"
#include "nn/network.h"
#include "nn/weights_file.h"

namespace navfeat::infer {

ModelKind ParseKnownModelKind(const std::string& text, const std::string& option) {
  const std::optional<ModelKind> k = ParseModelKind(text);
  if (!k || *k == ModelKind::kUnknown) {
    throw common::Error(option + " " + text + ": expected laser, map or combined");
  }
  return *k;
}

DetectorInput InputFromFrame(const dataset::Frame& frame) {
  DetectorInput in;
  in.time_s = frame.time_s;
  in.robot_pose = Pose2(frame.estimated_pose);
  in.scan = frame.scan;
  in.gmap = frame.gmap;
  return in;
}

dataset::Detection Detection::ToDatasetDetection() const {
  dataset::Detection d;
  d.cls = cls;
  d.probability = probability;
  d.class_probability = class_probability;
  d.position_m = position_robot_m;
  d.row = row;
  d.col = col;
  return d;
}

std::vector<Detection> PlaceDetections(const std::vector<dataset::Detection>& robot_frame,
                                       const Pose2& robot_pose) {
  std::vector<Detection> out;
  out.reserve(robot_frame.size());
  for (const dataset::Detection& d : robot_frame) {
    Detection o;
    o.cls = d.cls;
    o.probability = d.probability;
    o.class_probability = d.class_probability;
    o.position_robot_m = d.position_m;
    o.position_map_m = robot_pose.Apply(d.position_m);
    o.row = d.row;
    o.col = d.col;
    out.push_back(o);
  }
  return out;
}

std::vector<dataset::Detection> ToDatasetDetections(const std::vector<Detection>& detections) {
  std::vector<dataset::Detection> out;
  out.reserve(detections.size());
  for (const Detection& d : detections) out.push_back(d.ToDatasetDetection());
  return out;
}

std::vector<dataset::Detection> SuppressDuplicates(std::vector<dataset::Detection> detections,
                                                   double radius_m) {
  if (radius_m <= 0 || detections.size() < 2) return detections;
  std::vector<size_t> order(detections.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return detections[a].probability > detections[b].probability;
  });
  std::vector<bool> keep(detections.size(), false);
  for (size_t i : order) {
    bool dup = false;
    for (size_t j : order) {
      if (j == i) break;
      if (keep[j] && detections[j].cls == detections[i].cls &&
          (detections[j].position_m - detections[i].position_m).norm() < radius_m) {
        dup = true;
        break;
      }
    }
    keep[i] = !dup;
  }
  std::vector<dataset::Detection> out;
  for (size_t i = 0; i < detections.size(); ++i)
    if (keep[i]) out.push_back(detections[i]);
  return out;
}

void ActivateOutput(const float* raw_chw, int grid, float* cells) {
  const int plane = grid * grid;
  for (int i = 0; i < plane; ++i) {
    float* c = cells + static_cast<size_t>(i) * dataset::kTargetChannels;
    for (int k = 0; k < 3; ++k) c[k] = 1.0f / (1.0f + std::exp(-raw_chw[k * plane + i]));
    // Softmax with the maximum subtracted: large scores must not overflow.
    const float s0 = raw_chw[3 * plane + i], s1 = raw_chw[4 * plane + i],
                s2 = raw_chw[5 * plane + i];
    const float m = std::max({s0, s1, s2});
    const float e0 = std::exp(s0 - m), e1 = std::exp(s1 - m), e2 = std::exp(s2 - m);
    const float sum = e0 + e1 + e2;
    c[3] = e0 / sum;
    c[4] = e1 / sum;
    c[5] = e2 / sum;
  }
}

NetworkDetector::NetworkDetector(const std::string& weights_path,
                                 const NetworkDetectorOptions& options)
    : options_(options) {
  const nn::NetworkConfig config = nn::ReadWeightsConfig(weights_path);
  // Recorded by the trainer (weights version >= 2); kUnknown in older files.
  const ModelKind recorded = nn::ReadWeightsModel(weights_path);
  if (options_.kind == ModelKind::kUnknown) {
    throw common::Error("NetworkDetector: the model kind must be laser, map or combined");
  }
  if (options_.kind && recorded != ModelKind::kUnknown && recorded != *options_.kind) {
    throw common::FileError(weights_path, "model kind",
                            std::string("the file holds the ") + ModelKindName(recorded) +
                                " model, not the " + ModelKindName(*options_.kind) + " one");
  }
  if (!options_.kind) {
    if (config.branches == 2) {
      options_.kind = ModelKind::kCombined;
    } else if (recorded != ModelKind::kUnknown) {
      options_.kind = recorded;
    } else {
      throw common::FileError(weights_path, "architecture",
                              "a one-branch network without a recorded model kind: "
                              "say whether it is the laser or the map model (--model)");
    }
  }
  if (BranchesOf(*options_.kind) != config.branches) {
    throw common::FileError(weights_path, "architecture",
                            "the " + std::string(ModelKindName(*options_.kind)) + " model needs " +
                                std::to_string(BranchesOf(*options_.kind)) +
                                " branch(es), the file has " + std::to_string(config.branches));
  }
  network_ = std::make_unique<nn::Network>(config);
  nn::LoadWeights(weights_path, *network_);
  file_thresholds_ = nn::ReadWeightsThresholds(weights_path);
  Init();
}

NetworkDetector::NetworkDetector(std::unique_ptr<nn::Network> network,
                                 const NetworkDetectorOptions& options)
    : options_(options), network_(std::move(network)) {
  if (!network_) throw common::Error("NetworkDetector: no network");
  if (!options_.kind || *options_.kind == ModelKind::kUnknown) {
    throw common::Error("NetworkDetector: the model kind (laser, map or combined) is required");
  }
  if (BranchesOf(*options_.kind) != network_->config().branches) {
    throw common::Error("NetworkDetector: the " + std::string(ModelKindName(*options_.kind)) +
                        " model does not fit a network with " +
                        std::to_string(network_->config().branches) + " branch(es)");
  }
  Init();
}

NetworkDetector::~NetworkDetector() = default;

void NetworkDetector::Init() {
  kind_ = *options_.kind;
  const nn::NetworkConfig& c = network_->config();
  input_.crop_m = options_.crop_m;
  input_.size_px = c.input_size;
  grid_.cells = c.grid();
  grid_.crop_m = options_.crop_m;
  engine_ = std::make_unique<nn::InferenceEngine>(*network_, 1);
  cells_.assign(grid_.size(), 0.0f);
  thresholds_.fill(options_.threshold.value_or(kDefaultThreshold));
  if (!options_.threshold && file_thresholds_) thresholds_ = *file_thresholds_;
  images_.clear();
  for (int b = 0; b < c.branches; ++b) images_.emplace_back(1, 1, c.input_size, c.input_size);
}

const nn::NetworkConfig& NetworkDetector::config() const { return network_->config(); }

std::string NetworkDetector::Name() const { return std::string("network:") + ModelKindName(kind_); }

void NetworkDetector::FillInput(const DetectorInput& input, int branch, float* out) const {
  const dataset::Similarity identity;  // no augmentation at run time
  // Branch order: the laser branch first (Laser, Combined), then the map (Map, Combined).
  const bool laser = kind_ == ModelKind::kLaser || (kind_ == ModelKind::kCombined && branch == 0);
  if (laser) {
    dataset::RasterizeScan(input.scan, identity, input_, out);
  } else {
    dataset::ResampleLocalMap(input.gmap, identity, input_, out);
  }
}

std::vector<std::vector<float>> NetworkDetector::BuildInputs(const DetectorInput& input) const {
  std::vector<std::vector<float>> images(network_->config().branches);
  for (size_t b = 0; b < images.size(); ++b) {
    images[b].resize(static_cast<size_t>(input_.size_px) * input_.size_px);
    FillInput(input, static_cast<int>(b), images[b].data());
  }
  return images;
}

std::vector<Detection> NetworkDetector::Detect(const DetectorInput& input) {
  const int branches = static_cast<int>(images_.size());
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  // The Combined model's two images are independent: one per thread when there are two.
#pragma omp parallel for num_threads(std::min(branches, threads)) if (branches > 1 && threads > 1)
  for (int b = 0; b < branches; ++b) FillInput(input, b, images_[b].data());
  std::vector<const nn::Tensor*> inputs;
  for (const nn::Tensor& t : images_) inputs.push_back(&t);
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  const nn::Tensor& out = engine_->Run(inputs);
  ActivateOutput(out.data(), grid_.cells, cells_.data());
  // Decoded at the lowest threshold, then each class at its own (a cell yields at most
  // one detection, of its most probable class, either way).
  const float floor = *std::min_element(thresholds_.begin(), thresholds_.end());
  std::vector<dataset::Detection> decoded = dataset::DecodeTargets(cells_.data(), grid_, floor);
  std::erase_if(decoded, [&](const dataset::Detection& d) {
    return d.probability < thresholds_[static_cast<int>(d.cls)];
  });
  return PlaceDetections(SuppressDuplicates(std::move(decoded), options_.duplicate_radius_m),
                         input.robot_pose);
}

}  // namespace navfeat::infer
