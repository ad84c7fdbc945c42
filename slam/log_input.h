// Turns a CARMEN log (slam/log/carmen.h) into the scans the SLAM eats: every FLASER line
// (or, in logs without FLASER, ROBOTLASER1 lines) in file order, with time = the ipc
// timestamp, odometry = the odom pose triple, and the laser offset = the laser pose seen
// from the odometry pose (zero in the Freiburg logs, where both triples agree).
#ifndef NAVFEAT_SLAM_LOG_INPUT_H_
#define NAVFEAT_SLAM_LOG_INPUT_H_

#include <string>
#include <vector>

#include "slam/log/carmen.h"
#include "slam/slam.h"

namespace navfeat::slam {

struct LogScans {
  std::vector<Scan> scans;
  std::string laser_type;   // FLASER or ROBOTLASER1
  int offset_warnings = 0;  // laser offsets > 1 m, taken as zero
};

LogScans ScansFromLog(const log::CarmenLog& log);

// Reads a CARMEN log like log::ReadCarmenLog, except that a log ending mid-line (the
// recorder died while writing: no final newline and a last line that does not parse)
// loses only that line: *warning then says "FILE: line N: ..." (else it is cleared).
// Any other malformed line throws as in ReadCarmenLog, naming the file and line.
log::CarmenLog ReadLogTolerant(const std::string& path, std::string* warning);
log::CarmenLog ParseLogTolerant(const std::string& text, const std::string& name,
                                std::string* warning);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_LOG_INPUT_H_
