#include "slam/log_input.h"

#include <algorithm>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::slam {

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

log::CarmenLog ParseLogTolerant(const std::string& text, const std::string& name,
                                std::string* warning) {
  warning->clear();
  try {
    return log::ParseCarmenLog(text, name);
  } catch (const common::Error&) {
    const size_t last_newline = text.rfind('\n');
    if (text.empty() || text.back() == '\n' || last_newline == std::string::npos) throw;
    const std::string complete = text.substr(0, last_newline + 1);
    // An earlier bad line throws here, naming that line: that one is the error to fix.
    log::CarmenLog log = log::ParseCarmenLog(complete, name);
    const long line = std::count(complete.begin(), complete.end(), '\n') + 1;
    *warning = name + ": line " + std::to_string(line) +
               ": the log ends mid-line; that incomplete line is ignored";
    return log;
  }
}

log::CarmenLog ReadLogTolerant(const std::string& path, std::string* warning) {
  return ParseLogTolerant(common::ReadFile(path), path, warning);
}

}  // namespace navfeat::slam
