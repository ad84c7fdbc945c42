#include "nn/weights_file.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"
#include "nn/byte_reader.h"

namespace navfeat::nn {
namespace {

using common::Error;
using common::FileError;

struct Parsed {
  std::string description;
  ModelKind model = ModelKind::kUnknown;
  std::optional<ClassThresholds> thresholds, frame_thresholds;
  std::string record;
  std::vector<std::pair<std::string, Tensor>> tensors;
};

// u32 count (0 or 3) + that many probabilities.
std::optional<ClassThresholds> ReadThresholds(ByteReader& r, const std::string& path,
                                              const std::string& where) {
  const uint32_t n = r.U32(where);
  if (n != 0 && n != 3) {
    throw FileError(path, where, std::to_string(n) + " values, expected 0 or 3");
  }
  if (n == 0) return std::nullopt;
  ClassThresholds t;
  r.Take(t.data(), sizeof t, where);
  for (float v : t) {
    if (!(v >= 0.0f && v <= 1.0f)) {
      throw FileError(path, where, std::to_string(v) + ", expected a probability in [0, 1]");
    }
  }
  return t;
}

void PutThresholds(std::string& s, const std::optional<ClassThresholds>& t) {
  PutU32(s, t ? 3u : 0u);
  if (t) s.append(reinterpret_cast<const char*>(t->data()), sizeof *t);
}

void CheckThresholds(const std::string& path, const std::optional<ClassThresholds>& t) {
  if (!t) return;
  for (float v : *t) {
    if (!(v >= 0.0f && v <= 1.0f)) {
      throw Error("SaveWeights " + path + ": threshold " + std::to_string(v) +
                  ", expected a probability in [0, 1]");
    }
  }
}

Parsed Parse(const std::string& path) {
  const std::string bytes = common::ReadFile(path);
  ByteReader r{path, bytes};
  char magic[4];
  r.Take(magic, 4, "header");
  if (std::memcmp(magic, "NVWT", 4) != 0)
    throw FileError(path, "header", "not a navfeat weights file (magic NVWT expected)");
  const uint32_t version = r.U32("header");
  if (version < 1 || version > kWeightsVersion) {
    throw FileError(path, "header",
                    "version " + std::to_string(version) + ", this build reads 1 to " +
                        std::to_string(kWeightsVersion));
  }
  Parsed p;
  p.description = r.Str("architecture");
  if (version >= 2) {
    const std::string kind = r.Str("model kind");
    const std::optional<ModelKind> k = ParseModelKind(kind);
    if (!k) {
      throw FileError(path, "model kind",
                      "\"" + kind + "\", expected laser, map, combined or unknown");
    }
    p.model = *k;
  }
  if (version >= 3) p.thresholds = ReadThresholds(r, path, "thresholds");
  if (version >= 4) p.frame_thresholds = ReadThresholds(r, path, "frame thresholds");
  if (version >= 4) p.record = r.Str("training record");
  const uint32_t count = r.U32("tensor count");
  for (uint32_t i = 0; i < count; ++i) p.tensors.push_back(ReadNamedTensor(r, i));
  const size_t body = r.pos;
  const uint32_t crc = r.U32("checksum");
  if (r.pos != bytes.size()) throw FileError(path, "checksum", "trailing bytes after the checksum");
  const uint32_t want = common::Crc32(bytes.data(), body);
  if (crc != want) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "checksum mismatch (stored %08x, computed %08x): file corrupt",
                  crc, want);
    throw FileError(path, "checksum", buf);
  }
  return p;
}

}  // namespace

const char* ModelKindName(ModelKind kind) {
  switch (kind) {
    case ModelKind::kLaser:
      return "laser";
    case ModelKind::kMap:
      return "map";
    case ModelKind::kCombined:
      return "combined";
    case ModelKind::kUnknown:
      break;
  }
  return "unknown";
}

std::optional<ModelKind> ParseModelKind(const std::string& text) {
  for (ModelKind k :
       {ModelKind::kUnknown, ModelKind::kLaser, ModelKind::kMap, ModelKind::kCombined})
    if (text == ModelKindName(k)) return k;
  return std::nullopt;
}

int BranchesOf(ModelKind kind) {
  return kind == ModelKind::kCombined ? 2 : (kind == ModelKind::kUnknown ? 0 : 1);
}

void SaveWeights(const std::string& path, Network& net, ModelKind model,
                 const std::optional<ClassThresholds>& thresholds, const std::string& record,
                 const std::optional<ClassThresholds>& frame_thresholds) {
  CheckThresholds(path, thresholds);
  CheckThresholds(path, frame_thresholds);
  if (model != ModelKind::kUnknown && BranchesOf(model) != net.config().branches) {
    throw Error("SaveWeights: a " + std::string(ModelKindName(model)) + " model needs " +
                std::to_string(BranchesOf(model)) + " branches, the network has " +
                std::to_string(net.config().branches));
  }
  std::string s = "NVWT";
  PutU32(s, kWeightsVersion);
  const std::string desc = net.config().Describe();
  PutU32(s, static_cast<uint32_t>(desc.size()));
  s += desc;
  const std::string kind = ModelKindName(model);
  PutU32(s, static_cast<uint32_t>(kind.size()));
  s += kind;
  PutThresholds(s, thresholds);
  PutThresholds(s, frame_thresholds);
  PutU32(s, static_cast<uint32_t>(record.size()));
  s += record;
  const auto state = net.StateTensors();
  PutU32(s, static_cast<uint32_t>(state.size()));
  for (const auto& [name, t] : state) PutNamedTensor(s, name, *t);
  PutU32(s, common::Crc32(s.data(), s.size()));
  common::WriteFileAtomically(path, s);
}

void LoadWeights(const std::string& path, Network& net) {
  Parsed p = Parse(path);
  const std::string mine = net.config().Describe();
  if (p.description != mine) {
    throw FileError(path, "architecture",
                    "file holds \"" + p.description + "\", the network is \"" + mine + "\"");
  }
  const auto state = net.StateTensors();
  if (p.tensors.size() != state.size()) {
    throw FileError(path, "tensor count",
                    std::to_string(p.tensors.size()) + " tensors, the network has " +
                        std::to_string(state.size()));
  }
  for (size_t i = 0; i < state.size(); ++i) {
    const auto& [name, t] = p.tensors[i];
    const std::string where = "tensor " + std::to_string(i) + " (" + name + ")";
    if (name != state[i].first) throw FileError(path, where, "expected tensor " + state[i].first);
    if (!(t.shape() == state[i].second->shape())) {
      throw FileError(path, where,
                      "shape " + t.shape().ToString() + ", the network expects " +
                          state[i].second->shape().ToString());
    }
  }
  for (size_t i = 0; i < state.size(); ++i) *state[i].second = p.tensors[i].second;
}

std::vector<std::string> LoadWeightsAcrossStride(const std::string& path, Network& net) {
  Parsed p = Parse(path);
  NetworkConfig theirs;
  try {
    theirs = ParseDescription(p.description);
  } catch (const Error& e) {
    throw FileError(path, "architecture", e.what());
  }
  NetworkConfig mine = net.config();
  theirs.trunk_last_stride = mine.trunk_last_stride;
  if (!(theirs == mine)) {
    throw FileError(path, "architecture",
                    "file holds \"" + p.description + "\", the network is \"" + mine.Describe() +
                        "\": only the last trunk stride may differ");
  }
  std::map<std::string, const Tensor*> by_name;
  for (const auto& [name, t] : p.tensors) by_name[name] = &t;
  const auto state = net.StateTensors();
  for (const auto& [name, t] : state) {
    const auto it = by_name.find(name);
    if (it == by_name.end()) throw FileError(path, "tensors", "no tensor " + name);
    if (!(it->second->shape() == t->shape())) {
      throw FileError(path, "tensor " + name,
                      "shape " + it->second->shape().ToString() + ", the network expects " +
                          t->shape().ToString());
    }
  }
  std::vector<std::string> left;
  for (const auto& [name, t] : state) {
    *t = *by_name.at(name);
    by_name.erase(name);
  }
  for (const auto& [name, t] : by_name) left.push_back(name);
  return left;
}

NetworkConfig ReadWeightsConfig(const std::string& path) {
  const std::string desc = Parse(path).description;
  try {
    return ParseDescription(desc);
  } catch (const Error& e) {
    throw FileError(path, "architecture", e.what());
  }
}

ModelKind ReadWeightsModel(const std::string& path) { return Parse(path).model; }

std::optional<ClassThresholds> ReadWeightsThresholds(const std::string& path) {
  return Parse(path).thresholds;
}

std::string ReadWeightsRecord(const std::string& path) { return Parse(path).record; }

std::optional<ClassThresholds> ReadWeightsFrameThresholds(const std::string& path) {
  return Parse(path).frame_thresholds;
}

NetworkConfig ParseDescription(const std::string& text) {
  NetworkConfig c;
  int n = 0;
  const int got = std::sscanf(text.c_str(),
                              "navfeat-rbnet branches=%d input=%d branch=%d,%d,%d trunk=%d,%d "
                              "head=%d outputs=%d%n",
                              &c.branches, &c.input_size, &c.branch_widths[0], &c.branch_widths[1],
                              &c.branch_widths[2], &c.trunk_widths[0], &c.trunk_widths[1],
                              &c.head_kernel, &c.outputs, &n);
  int tail = 0;
  if (got == 9 && n < static_cast<int>(text.size()) &&
      std::sscanf(text.c_str() + n, " last-stride=%d%n", &c.trunk_last_stride, &tail) == 1)
    n += tail;
  if (got != 9 || n != static_cast<int>(text.size()) || c.Describe() != text ||
      (c.trunk_last_stride != 1 && c.trunk_last_stride != 2)) {
    throw Error("malformed architecture description \"" + text + "\"");
  }
  return c;
}

}  // namespace navfeat::nn
