// Tiny hand-made frames shared by the dataset tests (header only; no library code).
#ifndef NAVFEAT_DATASET_TEST_FRAMES_H_
#define NAVFEAT_DATASET_TEST_FRAMES_H_

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "dataset/frame.h"

namespace navfeat::dataset::testing {

// A frame with 3 beams (one max-range), a 4 x 6 local map and two features.
inline Frame TinyFrame(uint32_t step = 0) {
  Frame f;
  f.map = "tiny_map";
  f.run_id = 7;
  f.step = step;
  f.time_s = 1.25 + step;
  f.split = Split::kVal;
  f.true_pose = {1.0, 2.0, 0.5};
  f.estimated_pose = {1.1, 1.9, 0.45};
  f.scan.ranges_m = {1.5f, 2.25f, 20.0f};
  f.scan.angles_rad = {-0.5f, 0.0f, 0.5f};
  f.scan.range_min_m = 0.05f;
  f.scan.range_max_m = 20.0f;
  f.scan.sensor_pose = {0.2, 0.0, 0.0};
  f.gmap.height_px = 4;
  f.gmap.width_px = 6;
  f.gmap.resolution_m = 0.5;
  f.gmap.cells = {-1, -1, -1, -1, 0,  0,  0,  0,  0,  100, 100, 100,
                  -1, 50, 0,  0,  -1, -1, -1, -1, -1, -1,  -1,  static_cast<int8_t>(step)};
  FrameFeature a;
  a.cls = FeatureClass::kOpenRoom;
  a.position_m = {1.5, -0.25};
  a.label_index = 3;
  a.door = FrameDoor{{1.0, -0.25}, {2.0, -0.25}, 40.0f};
  FrameFeature b;
  b.cls = FeatureClass::kCorridor;
  b.position_m = {-2.0, 3.0};
  b.label_index = 11;
  f.features = {a, b};
  return f;
}

// A fresh empty folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    path_ =
        std::filesystem::temp_directory_path() /
        ("navfeat_dataset_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

}  // namespace navfeat::dataset::testing

#endif  // NAVFEAT_DATASET_TEST_FRAMES_H_
