// The network's target grid (paper, "Implementation details", after YOLO): the crop_m x
// crop_m input crop is divided into cells x cells cells (5 x 5 over 8 x 8 m); cell (i, j) is
// row i from the top, column j from the left of the input image (dataset/frame.h layout:
// up = robot forward, left = robot left). Each cell holds 6 values, in this order:
//   0: confidence (1 if a feature's position lies in the cell, else 0),
//   1: x, 2: y — the feature within its cell in [0, 1), measured from the cell's top-left
//      corner, x along columns (image right = robot -y), y along rows (image down = robot -x),
//   3..5: one-hot class in FeatureClass order (closed_room, open_room, corridor).
// Tensor layout: float[cells][cells][6], row-major (i, j, channel). Cells without a feature
// are all zero. Two or more features in one cell: the one nearest the cell's centre is kept
// (ties: the lower class, then the earlier feature) and the others are counted as collisions.
// Decoding (shared with the runtime): P(class) = P(class | object) * P(object); a cell gives
// a detection of its most probable class if that probability >= threshold, at the cell
// position converted back to robot metres.
#ifndef NAVFEAT_DATASET_TARGETS_H_
#define NAVFEAT_DATASET_TARGETS_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "dataset/frame.h"

namespace navfeat::dataset {

inline constexpr int kTargetChannels = 6;

struct GridOptions {
  int cells = 5;
  double crop_m = kNetworkViewM;
  size_t size() const { return static_cast<size_t>(cells) * cells * kTargetChannels; }
};

struct EncodeStats {
  int encoded = 0;     // features written into a cell
  int outside = 0;     // features outside the crop (not targets)
  int collisions = 0;  // features dropped because another one kept their cell
};

// Where a robot-frame point falls: its cell and its (x, y) within the cell; false outside
// the crop.
bool LocateInGrid(const Eigen::Vector2d& p_m, const GridOptions& grid, int& row, int& col,
                  double& x, double& y);
// The robot-frame point of (row, col, x, y).
Eigen::Vector2d GridToRobot(int row, int col, double x, double y, const GridOptions& grid);

// Fills `out` (grid.size() floats) with the targets of `features` (robot frame).
EncodeStats EncodeTargets(const std::vector<FrameFeature>& features, const GridOptions& grid,
                          float* out);

struct Detection {
  FeatureClass cls = FeatureClass::kClosedRoom;
  float probability = 0.0f;                  // P(cls) = P(cls | object) * P(object)
  std::array<float, 3> class_probability{};  // P(class) of all three classes
  Eigen::Vector2d position_m{0, 0};          // robot frame
  int row = 0, col = 0;
};

// Decodes a prediction or a target grid (grid.size() floats, layout above). Class values are
// taken as given (P(class | object), e.g. after a softmax); x, y are clamped to [0, 1].
// Detections are in cell order (row-major).
std::vector<Detection> DecodeTargets(const float* values, const GridOptions& grid, float threshold);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_TARGETS_H_
