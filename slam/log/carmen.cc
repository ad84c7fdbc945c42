#include "slam/log/carmen.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::slam::log {
namespace {

using common::FileError;

constexpr double kDeg = M_PI / 180.0;
constexpr double kDefaultMaxRange = 81.91;

std::vector<std::string_view> Tokenize(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<double> ToDouble(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const char* b = s.data();
  if (b != end && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Walks the tokens of one line, throwing "<file>: line <n>: ..." on anything wrong.
class Fields {
 public:
  Fields(std::vector<std::string_view> tokens, const std::string& file, int line, bool last)
      : t_(std::move(tokens)), file_(file), line_(line), last_(last) {}

  size_t size() const { return t_.size(); }
  size_t left() const { return t_.size() - i_; }
  std::string_view Word(const char* what) {
    Need(1, what);
    return t_[i_++];
  }
  double Number(const char* what) {
    Need(1, what);
    const auto v = ToDouble(t_[i_]);
    if (!v) {
      throw Fail("field " + std::to_string(i_ + 1) + " (" + what + "): expected a number, got '" +
                 std::string(t_[i_]) + "'");
    }
    ++i_;
    return *v;
  }
  int Count(const char* what, size_t max) {
    const double v = Number(what);
    if (v < 0 || v != std::floor(v) || v > double(max)) {
      throw Fail(std::string(what) + ": expected a count that fits the line (at most " +
                 std::to_string(max) + "), got " + std::string(t_[i_ - 1]));
    }
    return static_cast<int>(v);
  }
  Eigen::Vector3d Pose(const char* what) {
    const double x = Number(what), y = Number(what), th = Number(what);
    return {x, y, th};
  }
  Stamp TakeStamp() {
    Stamp s;
    s.ipc_timestamp_s = Number("ipc_timestamp");
    s.host = std::string(Word("host"));
    s.logger_timestamp_s = Number("logger_timestamp");
    return s;
  }
  void Done() {
    if (i_ != t_.size()) {
      throw Fail("expected " + std::to_string(i_) + " fields for " + std::string(t_[0]) + ", got " +
                 std::to_string(t_.size()));
    }
  }
  common::Error Fail(const std::string& what) const {
    return FileError(file_, "line " + std::to_string(line_),
                     last_ ? what + " (truncated last line?)" : what);
  }

 private:
  void Need(size_t n, const char* what) {
    if (left() < n) {
      throw Fail(std::string(t_[0]) + " ends early: expected " + what + " at field " +
                 std::to_string(i_ + 1));
    }
  }
  std::vector<std::string_view> t_;
  size_t i_ = 1;  // after the message name
  const std::string& file_;
  int line_;
  bool last_;
};

struct LaserParams {
  std::optional<double> resolution_deg;
  double max_range_m = kDefaultMaxRange;
};

double DefaultResolutionDeg(int n) {
  if (n == 180 || n == 181) return 1.0;
  if (n == 360 || n == 361 || n == 540 || n == 541) return 0.5;
  return n > 1 ? 180.0 / (n - 1) : 0.0;
}

LaserRecord ParseFlaser(Fields& f, std::string_view type, const LaserParams& params) {
  LaserRecord r;
  r.type = std::string(type);
  const int n = f.Count("num_readings", f.left() - 1);
  r.ranges_m.resize(n);
  for (double& v : r.ranges_m) v = f.Number("range");
  r.laser_pose = f.Pose("x y theta");
  r.odom_pose = f.Pose("odom_x odom_y odom_theta");
  r.stamp = f.TakeStamp();
  f.Done();
  const double res = params.resolution_deg.value_or(DefaultResolutionDeg(n)) * kDeg;
  r.angle_increment_rad = res;
  r.angle_min_rad = -(n / 2) * res;
  r.max_range_m = params.max_range_m;
  return r;
}

// RAWLASER1 and ROBOTLASER1 share the header and the range / remission blocks.
LaserRecord ParseLaser1(Fields& f, std::string_view type) {
  LaserRecord r;
  r.type = std::string(type);
  r.laser_type = static_cast<int>(f.Number("laser_type"));
  r.angle_min_rad = f.Number("start_angle");
  const double fov = f.Number("fov");
  r.angle_increment_rad = f.Number("angular_res");
  r.max_range_m = f.Number("max_range");
  r.accuracy_m = f.Number("accuracy");
  r.remission_mode = static_cast<int>(f.Number("remission_mode"));
  (void)fov;  // implied by n and the resolution; kept out of the record
  const int n = f.Count("num_readings", f.left());
  r.ranges_m.resize(n);
  for (double& v : r.ranges_m) v = f.Number("range");
  const int m = f.Count("num_remissions", f.left());
  r.remissions.resize(m);
  for (double& v : r.remissions) v = f.Number("remission");
  if (type == "ROBOTLASER1") {
    r.laser_pose = f.Pose("laser_pose_x y theta");
    r.odom_pose = f.Pose("robot_pose_x y theta");
    r.tv_mps = f.Number("tv");
    r.rv_radps = f.Number("rv");
    r.forward_safety_dist_m = f.Number("forward_safety_dist");
    r.side_safety_dist_m = f.Number("side_safety_dist");
    r.turn_axis = f.Number("turn_axis");
  }
  r.stamp = f.TakeStamp();
  f.Done();
  return r;
}

OdomRecord ParseOdom(Fields& f) {
  OdomRecord r;
  r.pose = f.Pose("x y theta");
  r.tv_mps = f.Number("tv");
  r.rv_radps = f.Number("rv");
  r.accel_mps2 = f.Number("accel");
  r.stamp = f.TakeStamp();
  f.Done();
  return r;
}

// PARAM name value... [ipc_timestamp] host logger_timestamp (old logs omit the first).
ParamRecord ParseParam(Fields& f, const std::vector<std::string_view>& t) {
  if (t.size() < 5) throw f.Fail("PARAM: expected name, value, host and logger_timestamp");
  ParamRecord r;
  r.name = std::string(t[1]);
  size_t value_end = t.size() - 2;  // the host's index
  const auto logger = ToDouble(t.back());
  if (!logger) throw f.Fail("PARAM: expected a logger_timestamp at the end");
  r.stamp.logger_timestamp_s = *logger;
  r.stamp.host = std::string(t[t.size() - 2]);
  if (value_end - 2 >= 2) {
    if (const auto ts = ToDouble(t[value_end - 1])) {
      r.stamp.ipc_timestamp_s = *ts;
      --value_end;
    }
  }
  for (size_t i = 2; i < value_end; ++i) {
    if (i > 2) r.value += ' ';
    r.value += t[i];
  }
  return r;
}

void ApplyParam(const ParamRecord& p, LaserParams& front, LaserParams& rear) {
  const auto v = ToDouble(p.value.substr(0, p.value.find(' ')));
  if (!v) return;
  if (p.name == "laser_front_laser_resolution" || p.name == "laser_frontlaser_resolution") {
    front.resolution_deg = *v;
  } else if (p.name == "laser_rear_laser_resolution" || p.name == "laser_rearlaser_resolution") {
    rear.resolution_deg = *v;
  } else if (p.name == "robot_front_laser_max") {
    front.max_range_m = *v;
  } else if (p.name == "robot_rear_laser_max") {
    rear.max_range_m = *v;
  }
}

}  // namespace

int CarmenLog::num_skipped() const {
  int n = 0;
  for (const auto& [type, count] : skipped_by_type) n += count;
  return n;
}

std::vector<const LaserRecord*> CarmenLog::Lasers(std::string_view type) const {
  std::vector<const LaserRecord*> out;
  for (const Record& r : records) {
    if (const auto* l = std::get_if<LaserRecord>(&r); l && l->type == type) out.push_back(l);
  }
  return out;
}

std::vector<const OdomRecord*> CarmenLog::Odoms() const {
  std::vector<const OdomRecord*> out;
  for (const Record& r : records) {
    if (const auto* o = std::get_if<OdomRecord>(&r)) out.push_back(o);
  }
  return out;
}

CarmenLog ParseCarmenLog(std::string_view text, const std::string& name) {
  CarmenLog log;
  LaserParams front, rear;
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    const bool last = eol == std::string_view::npos;
    if (last) eol = text.size();
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    std::vector<std::string_view> tokens = Tokenize(line);
    if (tokens.empty()) continue;
    if (tokens[0][0] == '#') {
      ++log.num_comments;
      continue;
    }
    const std::string_view type = tokens[0];
    Fields f(tokens, name, line_no, last);
    if (type == "FLASER" || type == "RLASER") {
      log.records.push_back(ParseFlaser(f, type, type == "FLASER" ? front : rear));
    } else if (type == "ROBOTLASER1" || type == "RAWLASER1") {
      log.records.push_back(ParseLaser1(f, type));
    } else if (type == "ODOM") {
      log.records.push_back(ParseOdom(f));
    } else if (type == "PARAM") {
      ParamRecord p = ParseParam(f, tokens);
      ApplyParam(p, front, rear);
      log.records.push_back(std::move(p));
    } else {
      ++log.skipped_by_type[std::string(type)];
    }
  }
  return log;
}

CarmenLog ReadCarmenLog(const std::string& path) {
  return ParseCarmenLog(common::ReadFile(path), path);
}

}  // namespace navfeat::slam::log
