#include "dataset/frame_input.h"

#include <algorithm>
#include <opencv2/core.hpp>

#include "slam/local_map.h"

namespace navfeat::dataset {

slam::Scan SlamScanOf(const sim::run::Frame& f, const Eigen::Vector3d& mount) {
  slam::Scan scan;
  scan.time_s = f.time_s;
  scan.odometry = slam::Pose2(f.odom_pose);
  scan.sensor_offset = slam::Pose2(mount);
  scan.ranges_m = f.scan.ranges_m;
  scan.angles_rad.reserve(f.scan.ranges_m.size());
  for (size_t i = 0; i < f.scan.ranges_m.size(); ++i) {
    scan.angles_rad.push_back(f.scan.BeamAngle(static_cast<int>(i)));
  }
  return scan;
}

LaserScan LaserScanOf(const slam::Scan& scan, double max_range_m) {
  LaserScan out;
  out.range_max_m = static_cast<float>(max_range_m);
  out.sensor_pose = scan.sensor_offset.vector();
  out.ranges_m.reserve(scan.ranges_m.size());
  out.angles_rad.reserve(scan.angles_rad.size());
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    out.ranges_m.push_back(static_cast<float>(scan.ranges_m[i]));
    out.angles_rad.push_back(static_cast<float>(scan.angles_rad[i]));
  }
  return out;
}

LocalMap LocalMapOf(const common::map::OccupancyGrid& map, const slam::Pose2& robot, double size_m,
                    double resolution_m) {
  slam::LocalMapOptions lm;
  lm.size_m = size_m;
  lm.resolution_m = resolution_m;
  const cv::Mat local = slam::LocalMap(map, robot, lm);
  LocalMap out;
  out.height_px = local.rows;
  out.width_px = local.cols;
  out.resolution_m = resolution_m;
  out.cells.resize(static_cast<size_t>(local.rows) * local.cols);
  for (int row = 0; row < local.rows; ++row) {
    const int8_t* p = local.ptr<int8_t>(row);
    std::copy(p, p + local.cols, out.cells.begin() + static_cast<size_t>(row) * local.cols);
  }
  return out;
}

}  // namespace navfeat::dataset
