#include "train/checkpoint.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"
#include "nn/byte_reader.h"

namespace navfeat::train {
namespace {

using common::FileError;

std::string Hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

double ParseHex(const std::string& path, const std::string& key, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') throw FileError(path, "meta " + key, "\"" + v + "\" not a number");
  return d;
}

EpochRecord ParseRecord(const std::string& path, const std::string& v) {
  std::istringstream in(v);
  std::vector<double> f;
  std::string w;
  while (in >> w) f.push_back(ParseHex(path, "log", w));
  if (f.size() != 13) throw FileError(path, "meta log", "13 values expected in \"" + v + "\"");
  EpochRecord r;
  r.epoch = static_cast<int>(f[0]);
  r.steps = static_cast<int64_t>(f[1]);
  r.train = {f[2], f[3], f[4], f[5]};
  r.val = {f[6], f[7], f[8], f[9]};
  r.samples_per_s = f[10];
  r.epoch_s = f[11];
  r.wall_s = f[12];
  return r;
}

}  // namespace

void SaveCheckpoint(const std::string& path, const CheckpointInfo& info, nn::Network& net,
                    const nn::Adadelta& opt, nn::Network& best) {
  std::string meta;
  for (const auto& [k, v] : info.setup) meta += k + "=" + v + "\n";
  meta += "epochs_done=" + std::to_string(info.epochs_done) + "\n";
  meta += "best_epoch=" + std::to_string(info.best_epoch) + "\n";
  meta += "best_val_total=" + Hex(info.best_val_total) + "\n";
  meta += "samples=" + std::to_string(info.samples) + "\n";
  meta += "cpu_s=" + Hex(info.cpu_s) + "\n";
  for (const EpochRecord& r : info.log) {
    meta += "log=" + std::to_string(r.epoch) + " " + std::to_string(r.steps);
    for (const LossValues* l : {&r.train, &r.val})
      for (double d : {l->total, l->ce, l->xy, l->conf}) meta += " " + Hex(d);
    meta += " " + Hex(r.samples_per_s) + " " + Hex(r.epoch_s) + " " + Hex(r.wall_s) + "\n";
  }
  const auto state = net.StateTensors();
  std::string s = "NVCK";
  nn::PutU32(s, kCheckpointVersion);
  nn::PutU32(s, static_cast<uint32_t>(meta.size()));
  s += meta;
  const size_t count = state.size() + 2 * opt.size() + (info.best_epoch > 0 ? state.size() : 0);
  nn::PutU32(s, static_cast<uint32_t>(count));
  for (const auto& [name, t] : state) nn::PutNamedTensor(s, "net/" + name, *t);
  for (int i = 0; i < opt.size(); ++i) {
    nn::PutNamedTensor(s, "adadelta.v/" + opt.parameter(i).name, opt.square_avg(i));
    nn::PutNamedTensor(s, "adadelta.u/" + opt.parameter(i).name, opt.acc_delta(i));
  }
  if (info.best_epoch > 0)
    for (const auto& [name, t] : best.StateTensors()) nn::PutNamedTensor(s, "best/" + name, *t);
  nn::PutU32(s, common::Crc32(s.data(), s.size()));
  common::WriteFileAtomically(path, s);
}

CheckpointInfo LoadCheckpoint(const std::string& path, const Setup& setup, nn::Network& net,
                              nn::Adadelta& opt, nn::Network& best) {
  const std::string bytes = common::ReadFile(path);
  nn::ByteReader r{path, bytes};
  char magic[4];
  r.Take(magic, 4, "header");
  if (std::memcmp(magic, "NVCK", 4) != 0)
    throw FileError(path, "header", "not a navfeat checkpoint (magic NVCK expected)");
  const uint32_t version = r.U32("header");
  if (version != kCheckpointVersion) {
    throw FileError(path, "header",
                    "version " + std::to_string(version) + ", this build reads " +
                        std::to_string(kCheckpointVersion));
  }
  // The checksum first: a corrupt file must not be reported as a setup mismatch.
  if (bytes.size() < 12) throw FileError(path, "checksum", "file truncated");
  uint32_t crc;
  std::memcpy(&crc, bytes.data() + bytes.size() - 4, 4);
  if (crc != common::Crc32(bytes.data(), bytes.size() - 4))
    throw FileError(path, "checksum", "checksum mismatch: file truncated or corrupt");

  const std::string meta = r.Str("meta");
  CheckpointInfo info;
  std::map<std::string, std::string> kv;
  std::istringstream in(meta);
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) throw FileError(path, "meta", "\"" + line + "\" is not key=value");
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "log") {
      info.log.push_back(ParseRecord(path, v));
    } else {
      kv[k] = v;
    }
  }
  for (const auto& [k, want] : setup) {
    const auto it = kv.find(k);
    const std::string have = it == kv.end() ? "(none)" : it->second;
    if (have != want) {
      throw FileError(path, k,
                      "the checkpoint was trained with \"" + have + "\", this command has \"" +
                          want + "\" (resume with the same setup, or train into another --out)");
    }
    info.setup.emplace_back(k, want);
  }
  for (const char* k : {"epochs_done", "best_epoch", "best_val_total"})
    if (!kv.count(k)) throw FileError(path, "meta", std::string("missing key ") + k);
  info.epochs_done = static_cast<int>(ParseHex(path, "epochs_done", kv["epochs_done"]));
  info.best_epoch = static_cast<int>(ParseHex(path, "best_epoch", kv["best_epoch"]));
  info.best_val_total = ParseHex(path, "best_val_total", kv["best_val_total"]);
  if (kv.count("samples"))
    info.samples = static_cast<int64_t>(ParseHex(path, "samples", kv["samples"]));
  if (kv.count("cpu_s")) info.cpu_s = ParseHex(path, "cpu_s", kv["cpu_s"]);

  std::map<std::string, nn::Tensor> tensors;
  const uint32_t count = r.U32("tensor count");
  for (uint32_t i = 0; i < count; ++i) tensors.insert(nn::ReadNamedTensor(r, i));
  auto take = [&](const std::string& name, nn::Tensor& dst) {
    auto it = tensors.find(name);
    if (it == tensors.end()) throw FileError(path, name, "tensor missing");
    if (!(it->second.shape() == dst.shape())) {
      throw FileError(
          path, name,
          "shape " + it->second.shape().ToString() + ", expected " + dst.shape().ToString());
    }
    dst = it->second;
  };
  const auto state = net.StateTensors();
  // Check everything before changing anything: a failed load leaves the network as it was.
  std::vector<nn::Tensor> staged;
  for (const auto& [name, t] : state) {
    staged.emplace_back(t->shape());
    take("net/" + name, staged.back());
  }
  std::vector<nn::Tensor> v, u;
  for (int i = 0; i < opt.size(); ++i) {
    v.emplace_back(opt.square_avg(i).shape());
    u.emplace_back(opt.acc_delta(i).shape());
    take("adadelta.v/" + opt.parameter(i).name, v.back());
    take("adadelta.u/" + opt.parameter(i).name, u.back());
  }
  std::vector<nn::Tensor> b;
  if (info.best_epoch > 0) {
    for (const auto& [name, t] : state) {
      b.emplace_back(t->shape());
      take("best/" + name, b.back());
    }
  }
  for (size_t i = 0; i < state.size(); ++i) *state[i].second = staged[i];
  for (int i = 0; i < opt.size(); ++i) {
    opt.square_avg(i) = v[i];
    opt.acc_delta(i) = u[i];
  }
  if (info.best_epoch > 0) {
    const auto best_state = best.StateTensors();
    for (size_t i = 0; i < best_state.size(); ++i) *best_state[i].second = b[i];
  }
  return info;
}

}  // namespace navfeat::train
