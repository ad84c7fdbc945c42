#include "sim/log/carmen.h"

#include "sim/common/error.h"

namespace navfeat::sim::log {

int CarmenLog::num_skipped() const {
  int n = 0;
  for (const auto& [type, count] : skipped_by_type) n += count;
  return n;
}
std::vector<const LaserRecord*> CarmenLog::Lasers(std::string_view) const { return {}; }
std::vector<const OdomRecord*> CarmenLog::Odoms() const { return {}; }
CarmenLog ReadCarmenLog(const std::string&) { throw common::Error("not implemented"); }
CarmenLog ParseCarmenLog(std::string_view, const std::string&) {
  throw common::Error("not implemented");
}
std::string FormatRecord(const Record&) { throw common::Error("not implemented"); }
CarmenWriter::CarmenWriter() {}
void CarmenWriter::Comment(std::string_view) {}
void CarmenWriter::Add(const Record&) {}
void CarmenWriter::AddFlaser(const std::vector<double>&, double, double, const Eigen::Vector3d&,
                             double) {}
void CarmenWriter::AddOdom(const Eigen::Vector3d&, double, double, double) {}
void CarmenWriter::Write(const std::string&) const {}

}  // namespace navfeat::sim::log
