#include "nn/conv_kernels.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace navfeat::nn::conv_kernels {
namespace {

int Detect() {
  const char* env = std::getenv("NAVFEAT_NN_GENERIC");
  if (env != nullptr && std::strcmp(env, "1") == 0) return 0;
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return 2;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return 1;
  return 0;
}

std::atomic<int> g_path{-1};  // -1: not detected yet

}  // namespace

Path ActivePath() {
  int p = g_path.load(std::memory_order_relaxed);
  if (p < 0) {
    p = Detect();
    g_path.store(p, std::memory_order_relaxed);
  }
  return static_cast<Path>(p);
}

const char* PathName() {
  switch (ActivePath()) {
    case Path::kAvx512:
      return "avx512";
    case Path::kAvx2:
      return "avx2";
    default:
      return "generic";
  }
}

int VectorWidth() { return ActivePath() == Path::kAvx2 ? 8 : 16; }

void ForceGeneric(bool generic) { g_path.store(generic ? 0 : Detect(), std::memory_order_relaxed); }

void ForwardBlock(const BlockArgs& a) {
  switch (ActivePath()) {
    case Path::kAvx512:
      return ForwardBlockAvx512(a);
    case Path::kAvx2:
      return ForwardBlockAvx2(a);
    default:
      return ForwardBlockGeneric(a);
  }
}

void WeightsBlock(const WeightsArgs& a) {
  switch (ActivePath()) {
    case Path::kAvx512:
      return WeightsBlockAvx512(a);
    case Path::kAvx2:
      return WeightsBlockAvx2(a);
    default:
      return WeightsBlockGeneric(a);
  }
}

void ForwardBlockGeneric(const BlockArgs& a) {
  float acc[8][3][16] = {};
  const float* w = a.w;
  for (int ci = 0; ci < a.cin; ++ci) {
    const float* s = a.src + ci * a.src_cstride;
    for (int t = 0; t < a.ntaps; ++t, w += 8) {
      const float* st = s + a.tap_off[t];
      for (int j = 0; j < a.nv; ++j) {
        const float* v = st + j * a.src_vstride;
        for (int m = 0; m < a.mr; ++m) {
          for (int l = 0; l < a.lanes[j]; ++l) acc[m][j][l] += w[m] * v[l];
        }
      }
    }
  }
  for (int m = 0; m < a.mr; ++m) {
    for (int j = 0; j < a.nv; ++j) {
      float* o = a.out + m * a.out_cstride + j * a.out_vstride;
      const float* r = a.resid ? a.resid + m * a.out_cstride + j * a.out_vstride : nullptr;
      for (int l = 0; l < a.lanes[j]; ++l) {
        float x = acc[m][j][l];
        if (a.accumulate) x += o[l];
        if (a.bias) x += a.bias[m];
        if (r) x += r[l];
        if (a.relu && x < 0.0f) x = 0.0f;
        o[l] = x;
      }
    }
  }
}

void WeightsBlockGeneric(const WeightsArgs& a) {
  for (int m = 0; m < a.mr; ++m) {
    for (int t = 0; t < a.nt; ++t) {
      float lane[16] = {};
      for (int y = 0; y < a.rows; ++y) {
        const float* d = a.dy[m] + y * a.dy_rstride;
        const float* s = a.src[t] + y * a.src_rstride;
        for (int x = 0; x < a.wo; ++x) lane[x % 16] += d[x] * s[x];
      }
      float sum = 0.0f;
      for (float v : lane) sum += v;
      a.out[m * a.out_ld + t] += sum;
    }
  }
}

}  // namespace navfeat::nn::conv_kernels
