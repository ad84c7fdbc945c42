#include "sim/slam/log_input.h"

namespace navfeat::sim::slam {

LogScans ScansFromLog(const log::CarmenLog& log) {
  LogScans out;
  std::vector<const log::LaserRecord*> lasers = log.Lasers("FLASER");
  out.laser_type = "FLASER";
  if (lasers.empty()) {
    lasers = log.Lasers("ROBOTLASER1");
    out.laser_type = "ROBOTLASER1";
  }
  for (const log::LaserRecord* l : lasers) {
    Scan s;
    s.time_s = l->stamp.ipc_timestamp_s;
    s.odometry = Pose2(l->odom_pose);
    s.ranges_m = l->ranges_m;
    s.angles_rad.resize(l->ranges_m.size());
    for (size_t i = 0; i < s.angles_rad.size(); ++i) {
      s.angles_rad[i] = l->angle_min_rad + static_cast<double>(i) * l->angle_increment_rad;
    }
    s.sensor_offset = s.odometry.Between(Pose2(l->laser_pose));
    // Logs whose two triples live in different frames (corrected vs raw) would give a
    // meaningless offset: a laser is never a metre from the robot's centre.
    if (s.sensor_offset.translation().norm() > 1.0) {
      s.sensor_offset = Pose2();
      ++out.offset_warnings;
    }
    out.scans.push_back(std::move(s));
  }
  return out;
}

}  // namespace navfeat::sim::slam
