#include "nn/fixture.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::nn {

using common::FileError;

Fixture Fixture::Load(const std::string& path) {
  const std::string bytes = common::ReadFile(path);
  size_t pos = 0;
  auto take = [&](void* dst, size_t n, const std::string& where) {
    if (pos + n > bytes.size()) throw FileError(path, where, "file truncated");
    std::memcpy(dst, bytes.data() + pos, n);
    pos += n;
  };
  char magic[4];
  take(magic, 4, "header");
  if (std::memcmp(magic, "NVFX", 4) != 0) throw FileError(path, "header", "expected magic NVFX");
  uint32_t version, count;
  take(&version, 4, "header");
  if (version != kVersion) {
    throw FileError(
        path, "header",
        "version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
  }
  take(&count, 4, "header");
  Fixture f;
  f.path_ = path;
  for (uint32_t i = 0; i < count; ++i) {
    const std::string where = "tensor " + std::to_string(i);
    uint32_t len, rank;
    take(&len, 4, where);
    if (len > 4096) throw FileError(path, where, "name length " + std::to_string(len));
    std::string name(len, '\0');
    take(name.data(), len, where);
    take(&rank, 4, where + " (" + name + ")");
    if (rank != 4) throw FileError(path, where + " (" + name + ")", "expected rank 4");
    int32_t dims[4];
    take(dims, sizeof dims, where + " (" + name + ")");
    for (int32_t d : dims)
      if (d < 0) throw FileError(path, where + " (" + name + ")", "negative dimension");
    Tensor t(Shape{dims[0], dims[1], dims[2], dims[3]});
    take(t.data(), sizeof(float) * t.size(), where + " (" + name + ")");
    f.tensors_[name] = std::move(t);
  }
  if (pos != bytes.size()) throw FileError(path, "end", "trailing bytes after the last tensor");
  return f;
}

const Tensor& Fixture::at(const std::string& name) const {
  auto it = tensors_.find(name);
  if (it == tensors_.end()) throw FileError(path_, name, "no such tensor in the fixture");
  return it->second;
}

Diff Compare(const std::string& label, const Tensor& got, const Tensor& want, double atol,
             double rtol) {
  Diff d;
  if (got.size() != want.size()) {
    d.shape_ok = d.within = false;
    std::printf("%-40s shape %s != expected %s\n", label.c_str(), got.shape().ToString().c_str(),
                want.shape().ToString().c_str());
    return d;
  }
  for (int64_t i = 0; i < want.size(); ++i) {
    const double e = std::fabs(double{got[i]} - want[i]);
    if (!(e <= atol + rtol * std::fabs(want[i]))) d.within = false;  // NaN fails too
    d.max_abs = std::max(d.max_abs, e);
    d.max_rel = std::max(d.max_rel, e / std::max(std::fabs(double{want[i]}), 1e-3));
  }
  std::printf("%-40s max abs %.2e  rel %.2e%s\n", label.c_str(), d.max_abs, d.max_rel,
              d.within ? "" : "  <-- beyond tolerance");
  return d;
}

}  // namespace navfeat::nn
