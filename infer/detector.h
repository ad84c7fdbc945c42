// Feature detectors of the runtime: one frame in (the laser scan and / or the GMap local map
// around the robot), the detected closed-room / open-room / corridor features out.
//
// NetworkDetector runs the paper's CNN (nn/network.h) in inference mode: the inputs are
// built by the SAME code as training (dataset::RasterizeScan / ResampleLocalMap with the
// identity transform, i.e. no augmentation: the 8 x 8 m robot-centred crop at the network's
// input size), the folded engine (nn/inference.h) computes the raw [6, G, G] output, and
// decoding follows the loss: confidence and x, y through a sigmoid, the class scores through
// a softmax, then dataset::DecodeTargets (P(class) = P(class | object) * P(object), one
// detection per cell whose most probable class reaches the threshold).
// Branch order of the weights (train/): a one-branch network reads the laser image (laser
// model) or the GMap image (map model); the combined model reads branch 0 = laser,
// branch 1 = GMap.
//
// Frames: robot frame x forward, y left (REP 103), images in dataset/frame.h's layout;
// `robot_pose` and Detection::position_map_m are in the global (SLAM map) frame of
// common/map/grid.h, p_map = robot_pose.Apply(p_robot) (slam/pose2.h).
#ifndef NAVFEAT_INFER_DETECTOR_H_
#define NAVFEAT_INFER_DETECTOR_H_

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "dataset/augment.h"
#include "dataset/frame.h"
#include "dataset/targets.h"
#include "nn/weights_file.h"
#include "slam/pose2.h"

namespace navfeat::nn {
class InferenceEngine;
}  // namespace navfeat::nn

namespace navfeat::infer {

using common::map::FeatureClass;
using slam::Pose2;

// The model kinds are train's (nn/weights_file.h: laser, map, combined, unknown).
using nn::BranchesOf;
using nn::ModelKind;
using nn::ModelKindName;
using nn::ParseModelKind;

// A kind the user names (--model): laser, map or combined; anything else, "unknown"
// included, throws common::Error naming `option` and the text.
ModelKind ParseKnownModelKind(const std::string& text, const std::string& option = "--model");

// One detector frame.
struct DetectorInput {
  double time_s = 0.0;
  Pose2 robot_pose;         // the robot (base) pose in the global map frame (SLAM estimate)
  dataset::LaserScan scan;  // the raw scan; sensor_pose in the robot frame
  dataset::LocalMap gmap;   // robot-centred, robot-aligned SLAM local map (frame.h layout)
};

// The input of a recorded dataset frame: its estimated pose, scan and GMap.
DetectorInput InputFromFrame(const dataset::Frame& frame);

struct Detection {
  FeatureClass cls = FeatureClass::kClosedRoom;
  float probability = 0.0f;                  // P(cls) = P(cls | object) * P(object)
  std::array<float, 3> class_probability{};  // P(class) of all three classes
  Eigen::Vector2d position_robot_m{0, 0};    // robot frame
  Eigen::Vector2d position_map_m{0, 0};      // global map frame
  int row = 0, col = 0;                      // output cell (targets.h), -1 if none

  // The robot-frame detection the tracker takes (infer/tracker.h).
  dataset::Detection ToDatasetDetection() const;
};

// Robot-frame detections placed in the map frame of a robot at `robot_pose`.
std::vector<Detection> PlaceDetections(const std::vector<dataset::Detection>& robot_frame,
                                       const Pose2& robot_pose);
std::vector<dataset::Detection> ToDatasetDetections(const std::vector<Detection>& detections);

class FeatureDetector {
 public:
  virtual ~FeatureDetector() = default;
  // Detections of one frame, above the detector's threshold, in a deterministic order.
  virtual std::vector<Detection> Detect(const DetectorInput& input) = 0;
  // A short name for logs and tables ("network:combined", "baseline", ...).
  virtual std::string Name() const = 0;
};

inline constexpr float kDefaultThreshold = 0.5f;

struct NetworkDetectorOptions {
  // On P(class) = P(class | object) * P(object). Set: the same threshold for every class.
  // Unset: the per-class thresholds the weights file records (chosen on validation data by
  // `navfeat eval thresholds`), or kDefaultThreshold for a file without them.
  std::optional<float> threshold;
  // The model kind (not kUnknown); nullopt = from the weights file (a combined network has
  // two branches; a one-branch file must record its kind, else this must be given). A kind
  // given here that differs from the one the file records is an error.
  std::optional<ModelKind> kind;
  double crop_m = dataset::kNetworkViewM;  // the side of the square the network sees
  // OpenMP threads of the network (0: OpenMP's default). One is best for small networks and
  // on a loaded machine, where idle threads spin.
  int threads = 0;
  // Two detections of one class closer than this are one feature seen from two cells (a
  // door on a cell border): only the more probable is kept. Below the closest two labels
  // of one class come (the corridor mouths of a 1 m corridor's L, 1 m apart), so that two
  // features are not merged; 0 keeps every cell's detection (the paper's decoding).
  double duplicate_radius_m = 0.7;
};

// Greedy non-maximum suppression per class: in order of falling probability (ties: cell
// order), a detection is dropped when a kept one of its class lies within radius_m. The
// result stays in cell order. Thresholding before or after gives the same detections.
std::vector<dataset::Detection> SuppressDuplicates(std::vector<dataset::Detection> detections,
                                                   double radius_m);

// Sigmoid of channels 0..2 and softmax of channels 3..5 of a raw network output
// [6, G, G] (NCHW, one sample) into targets.h's layout float[G][G][6].
void ActivateOutput(const float* raw_chw, int grid, float* cells);

class NetworkDetector : public FeatureDetector {
 public:
  // Loads a .nvw weights file (nn/weights_file.h). Throws common::Error naming the file
  // when it cannot be read or its kind is unknown / does not fit its branches.
  explicit NetworkDetector(const std::string& weights_path,
                           const NetworkDetectorOptions& options = {});
  // A network already in memory (tests, freshly trained ones); `options.kind` is required.
  NetworkDetector(std::unique_ptr<nn::Network> network, const NetworkDetectorOptions& options);
  ~NetworkDetector() override;

  std::vector<Detection> Detect(const DetectorInput& input) override;
  std::string Name() const override;

  // The network inputs of a frame, one float[S][S] image per branch, in branch order.
  std::vector<std::vector<float>> BuildInputs(const DetectorInput& input) const;
  // The activated output of the last Detect() (targets.h layout, G * G * 6 floats).
  const std::vector<float>& last_output() const { return cells_; }

  ModelKind kind() const { return kind_; }
  const nn::NetworkConfig& config() const;
  const dataset::GridOptions& grid() const { return grid_; }
  // The thresholds in use, per class (closed_room, open_room, corridor).
  const nn::ClassThresholds& thresholds() const { return thresholds_; }

 private:
  void Init();
  // Image `branch` of the frame into out (S * S floats): the laser raster or the GMap crop.
  void FillInput(const DetectorInput& input, int branch, float* out) const;

  NetworkDetectorOptions options_;
  ModelKind kind_ = ModelKind::kCombined;
  std::unique_ptr<nn::Network> network_;
  std::unique_ptr<nn::InferenceEngine> engine_;
  dataset::InputOptions input_;
  dataset::GridOptions grid_;
  std::vector<float> cells_;
  std::vector<nn::Tensor> images_;  // one [1,1,S,S] per branch, reused by Detect()
  std::optional<nn::ClassThresholds> file_thresholds_;
  nn::ClassThresholds thresholds_{};
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_DETECTOR_H_
