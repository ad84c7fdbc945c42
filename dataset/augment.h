// Network inputs from a frame, and the training-time augmentation (paper, "Data
// Augmentation"): a random similarity transform — rotation, translation, resize — applied
// identically to the laser points, the GMap local map and the labels, then the crop of
// crop_m x crop_m around the image centre resampled to size_px x size_px.
//
// The transform acts on robot-frame points (dataset/frame.h: x forward, y left):
//   p' = scale * R(rotation_rad) * p + translation_m,
// so a feature at p in the frame appears at p' in the augmented images. Output images
// follow frame.h's layout with res = crop_m / size_px.
//
// Occupancy encoding (laser and GMap alike): occupied 1, free 0, unknown 0.5 — the
// occupancy probability with the unknown prior 0.5. GMap values 0..100 map to v / 100
// (the SLAM's probability); the GMap is resampled bilinearly between pixel centres
// (outside the local map reads as unknown). The laser is rasterised exactly at the output
// resolution: every pixel a beam's segment crosses is free, the pixel holding a hit is
// occupied (hits win over free), everything else unknown; beams at max range or dropped
// out give free space up to range_max_m and no hit.
#ifndef NAVFEAT_DATASET_AUGMENT_H_
#define NAVFEAT_DATASET_AUGMENT_H_

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "common/random.h"
#include "dataset/frame.h"

namespace navfeat::dataset {

inline constexpr float kOccupiedValue = 1.0f;
inline constexpr float kFreeValue = 0.0f;
inline constexpr float kUnknownValue = 0.5f;

// nav_msgs value (-1, 0..100) -> input value.
inline float EncodeOccupancy(int8_t v) {
  return v < 0 ? kUnknownValue : (v > 100 ? kOccupiedValue : v / 100.0f);
}

struct InputOptions {
  double crop_m = kNetworkViewM;  // side of the robot-centred square the network sees
  int size_px = 244;              // network input side
  double resolution_m() const { return crop_m / size_px; }
};

struct AugmentOptions {
  double max_rotation_rad = M_PI / 4;  // uniform in [-max, max]
  double max_translation_m = 1.6;      // uniform in [-max, max], x and y independently
  double min_scale = 0.8;              // uniform in [min, max]
  double max_scale = 1.2;
};

struct Similarity {
  double rotation_rad = 0.0;
  double scale = 1.0;
  Eigen::Vector2d translation_m{0.0, 0.0};

  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const {
    const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
    return scale * Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + translation_m;
  }
  Eigen::Vector2d Invert(const Eigen::Vector2d& q) const {
    const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
    const Eigen::Vector2d d = (q - translation_m) / scale;
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
};

// Draws rotation, then translation x, y, then scale from `rng`.
Similarity SampleAugmentation(const AugmentOptions& options, common::Rng& rng);

// The laser occupancy image, size_px * size_px floats, row-major.
void RasterizeScan(const LaserScan& scan, const Similarity& t, const InputOptions& input,
                   float* out);
// The GMap input image, size_px * size_px floats, row-major.
void ResampleLocalMap(const LocalMap& map, const Similarity& t, const InputOptions& input,
                      float* out);
// Positions and door jambs moved by `t`.
std::vector<FrameFeature> TransformFeatures(const std::vector<FrameFeature>& features,
                                            const Similarity& t);

struct Sample {
  std::vector<float> laser;            // size_px * size_px
  std::vector<float> gmap;             // size_px * size_px
  std::vector<FrameFeature> features;  // moved by the transform (all, also outside the crop)
  Similarity transform;
};
Sample MakeSample(const Frame& frame, const Similarity& t, const InputOptions& input);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_AUGMENT_H_
