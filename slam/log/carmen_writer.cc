#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "slam/log/carmen.h"

// Writing CARMEN lines (the layouts in carmen.h): FormatRecord and CarmenWriter.
namespace navfeat::slam::log {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Fixed-point text without locale effects.
void AppendFixed(std::string& out, double v, int decimals) {
  char buf[64];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000"
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) throw common::Error("carmen: cannot format number");
  out.append(buf, p);
}

void AppendStamp(std::string& out, const Stamp& s) {
  out += ' ';
  AppendFixed(out, s.ipc_timestamp_s, 6);
  out += ' ';
  out += s.host.empty() ? std::string("nohost") : s.host;
  out += ' ';
  AppendFixed(out, s.logger_timestamp_s, 6);
}

void AppendPose(std::string& out, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) {
    out += ' ';
    AppendFixed(out, p[k], 6);
  }
}

void AppendNumbers(std::string& out, const std::vector<double>& v, int decimals) {
  out += ' ';
  out += std::to_string(v.size());
  for (double x : v) {
    out += ' ';
    AppendFixed(out, x, decimals);
  }
}

}  // namespace

std::string FormatRecord(const Record& record) {
  std::string out;
  if (const auto* l = std::get_if<LaserRecord>(&record)) {
    out = l->type;
    if (l->type == "FLASER" || l->type == "RLASER") {
      AppendNumbers(out, l->ranges_m, 3);
      AppendPose(out, l->laser_pose);
      AppendPose(out, l->odom_pose);
    } else if (l->type == "ROBOTLASER1" || l->type == "RAWLASER1") {
      out += ' ' + std::to_string(l->laser_type);
      const int n = static_cast<int>(l->ranges_m.size());
      for (double v : {l->angle_min_rad, std::max(0, n - 1) * l->angle_increment_rad,
                       l->angle_increment_rad, l->max_range_m, l->accuracy_m}) {
        out += ' ';
        AppendFixed(out, v, 6);
      }
      out += ' ' + std::to_string(l->remission_mode);
      AppendNumbers(out, l->ranges_m, 3);
      AppendNumbers(out, l->remissions, 3);
      if (l->type == "ROBOTLASER1") {
        AppendPose(out, l->laser_pose);
        AppendPose(out, l->odom_pose);
        for (double v : {l->tv_mps, l->rv_radps, l->forward_safety_dist_m, l->side_safety_dist_m,
                         l->turn_axis}) {
          out += ' ';
          AppendFixed(out, v, 6);
        }
      }
    } else {
      throw common::Error("carmen: cannot write laser message type '" + l->type + "'");
    }
    AppendStamp(out, l->stamp);
  } else if (const auto* o = std::get_if<OdomRecord>(&record)) {
    out = "ODOM";
    AppendPose(out, o->pose);
    for (double v : {o->tv_mps, o->rv_radps, o->accel_mps2}) {
      out += ' ';
      AppendFixed(out, v, 6);
    }
    AppendStamp(out, o->stamp);
  } else {
    const auto& p = std::get<ParamRecord>(record);
    if (p.name.empty() || p.value.empty() || p.name.find_first_of(" \t\n") != std::string::npos ||
        p.value.find('\n') != std::string::npos) {
      throw common::Error("carmen: PARAM '" + p.name + "': name and value must be non-empty, " +
                          "one line, the name one word");
    }
    out = "PARAM " + p.name + " " + p.value;
    AppendStamp(out, p.stamp);
  }
  return out;
}

CarmenWriter::CarmenWriter() {
  text_ =
      "# CARMEN log written by navfeat\n"
      "# message formats defined: PARAM ODOM FLASER\n"
      "# FLASER num_readings [range_readings] x y theta odom_x odom_y odom_theta "
      "ipc_timestamp ipc_hostname logger_timestamp\n"
      "# ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp\n";
}

void CarmenWriter::Comment(std::string_view text) {
  size_t pos = 0;
  while (pos <= text.size()) {  // one '#' line per line of text
    const size_t eol = std::min(text.find('\n', pos), text.size());
    text_ += "# ";
    text_ += text.substr(pos, eol - pos);
    text_ += '\n';
    pos = eol + 1;
  }
}

void CarmenWriter::Add(const Record& record) {
  text_ += FormatRecord(record);
  text_ += '\n';
}

void CarmenWriter::AddFlaser(const std::vector<double>& ranges_m, double angle_min_rad,
                             double angle_increment_rad, double max_range_m,
                             const Eigen::Vector3d& odom_pose, double time_s) {
  const int n = static_cast<int>(ranges_m.size());
  if (std::abs(angle_min_rad + (n / 2) * angle_increment_rad) > 1e-9) {
    throw common::Error("carmen: FLASER needs a fan with angle_min = -floor(n/2) * increment");
  }
  Stamp stamp{time_s, "navfeat", time_s};
  if (!wrote_laser_params_) {
    char res[64];
    const auto [p, ec] = std::to_chars(res, res + sizeof res, angle_increment_rad / kDeg);
    (void)ec;
    Add(ParamRecord{"laser_front_laser_resolution", std::string(res, p), stamp});
    std::string max;
    AppendFixed(max, max_range_m, 3);
    Add(ParamRecord{"robot_front_laser_max", max, stamp});
    wrote_laser_params_ = true;
  }
  LaserRecord l;
  l.type = "FLASER";
  l.ranges_m = ranges_m;
  l.laser_pose = odom_pose;  // GMapping takes this triple as the pose...
  l.odom_pose = odom_pose;   // ...and this one as the odometry: both the noisy odometry
  l.stamp = stamp;
  Add(l);
}

void CarmenWriter::AddOdom(const Eigen::Vector3d& odom_pose, double tv_mps, double rv_radps,
                           double time_s) {
  OdomRecord o;
  o.pose = odom_pose;
  o.tv_mps = tv_mps;
  o.rv_radps = rv_radps;
  o.stamp = Stamp{time_s, "navfeat", time_s};
  Add(o);
}

void CarmenWriter::Write(const std::string& path) const {
  common::WriteFileAtomically(path, text_);
}

}  // namespace navfeat::slam::log
