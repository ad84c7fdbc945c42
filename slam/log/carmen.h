// CARMEN log files (the text format GMapping's log tools and the Freiburg / Radish
// benchmark logs use): one message per line, fields separated by whitespace, '#' lines
// are comments. Messages read (field layouts in docs/carmen.md):
//   FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
//   RLASER  (the same layout, rear laser)
//   ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
//   ROBOTLASER1 laser_type start_angle fov angular_res max_range accuracy remission_mode
//     n r_1..r_n m rem_1..rem_m laser_x laser_y laser_theta robot_x robot_y robot_theta
//     tv rv forward_safety_dist side_safty_dist turn_axis ipc_timestamp host logger_timestamp
//   RAWLASER1 laser_type start_angle fov angular_res max_range accuracy remission_mode
//     n r_1..r_n m rem_1..rem_m ipc_timestamp host logger_timestamp
//   PARAM name value... [ipc_timestamp] host logger_timestamp
// Any other message type (NEFF, SYNC, TRUEPOS, ...) is skipped and counted.
//
// Units: metres, radians, seconds. Poses are (x_m, y_m, theta_rad) in the log's world
// frame. FLASER / RLASER carry no angles: beam i is at (i - floor(n/2)) * resolution
// (odd n: symmetric, 361 beams = -90°..+90°; even n: from -90°, as the Radish logs and
// GMapping's reader have it). The resolution is the last PARAM
// laser_front_laser_resolution (rear: laser_rear_laser_resolution; degrees) read before
// the line, else GMapping's table (180/181 beams: 1°, 360/361 and 540/541: 0.5°), else
// 180°/(n-1). The max range is PARAM robot_front_laser_max / robot_rear_laser_max, else
// 81.91 m. navfeat's writer emits those PARAMs before its first FLASER.
#ifndef NAVFEAT_SLAM_LOG_CARMEN_H_
#define NAVFEAT_SLAM_LOG_CARMEN_H_

#include <Eigen/Core>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace navfeat::slam::log {

struct Stamp {
  double ipc_timestamp_s = 0.0;
  std::string host = "navfeat";
  double logger_timestamp_s = 0.0;
};

// FLASER, RLASER, ROBOTLASER1 or RAWLASER1.
struct LaserRecord {
  std::string type = "FLASER";
  double angle_min_rad = -M_PI / 2;  // beam i at angle_min_rad + i * angle_increment_rad
  double angle_increment_rad = M_PI / 360;
  double max_range_m = 81.91;  // ROBOTLASER1/RAWLASER1: from the line; FLASER: see top
  std::vector<double> ranges_m;
  std::vector<double> remissions;       // ROBOTLASER1 / RAWLASER1 only
  Eigen::Vector3d laser_pose{0, 0, 0};  // FLASER's x y theta; ROBOTLASER1's laser pose
  Eigen::Vector3d odom_pose{0, 0, 0};   // FLASER's odom_*; ROBOTLASER1's robot pose
  // ROBOTLASER1 / RAWLASER1 header fields kept for writing back.
  int laser_type = 0;
  double accuracy_m = 0.0;
  int remission_mode = 0;
  double tv_mps = 0.0, rv_radps = 0.0;  // ROBOTLASER1
  double forward_safety_dist_m = 0.0, side_safety_dist_m = 0.0, turn_axis = 0.0;
  Stamp stamp;
};

struct OdomRecord {
  Eigen::Vector3d pose{0, 0, 0};
  double tv_mps = 0.0, rv_radps = 0.0, accel_mps2 = 0.0;
  Stamp stamp;
};

struct ParamRecord {
  std::string name;
  std::string value;  // may contain spaces (e.g. "1 0.0")
  Stamp stamp;
};

using Record = std::variant<LaserRecord, OdomRecord, ParamRecord>;

struct CarmenLog {
  std::vector<Record> records;                 // in file order
  std::map<std::string, int> skipped_by_type;  // unknown message types
  int num_skipped() const;
  int num_comments = 0;
  // Convenience views.
  std::vector<const LaserRecord*> Lasers(std::string_view type = "FLASER") const;
  std::vector<const OdomRecord*> Odoms() const;
};

// Reads a CARMEN log. A malformed line (a bad number, too few fields, a beam count that
// does not fit the line, a truncated last line) throws common::Error
// "<path>: line <n>: <what was expected>".
CarmenLog ReadCarmenLog(const std::string& path);
// The same on text in memory; `name` stands in for the file name in errors.
CarmenLog ParseCarmenLog(std::string_view text, const std::string& name);

// One line (no trailing newline) in the layouts above: ranges with 3 decimals (mm),
// poses and times with 6. FLASER writes laser_pose then odom_pose.
std::string FormatRecord(const Record& record);

// Builds a log in memory and writes it atomically (common/atomic_file.h).
class CarmenWriter {
 public:
  CarmenWriter();  // starts with a '#' header naming the message formats
  void Comment(std::string_view text);
  void Add(const Record& record);
  // FLASER for a simulated scan: GMapping reads its pose from the first triple and the
  // odometry from the second, so both get the noisy odometry pose. Also emits, once,
  // the PARAMs that tell readers the scan's field of view and resolution.
  // The fan must be symmetric as FLASER implies (angle_min = -floor(n/2) * increment).
  void AddFlaser(const std::vector<double>& ranges_m, double angle_min_rad,
                 double angle_increment_rad, double max_range_m, const Eigen::Vector3d& odom_pose,
                 double time_s);
  void AddOdom(const Eigen::Vector3d& odom_pose, double tv_mps, double rv_radps, double time_s);
  const std::string& text() const { return text_; }
  void Write(const std::string& path) const;

 private:
  std::string text_;
  bool wrote_laser_params_ = false;
};

}  // namespace navfeat::slam::log

#endif  // NAVFEAT_SLAM_LOG_CARMEN_H_
