#include "fragment_core.h"

#include <cstring>

#include "common/cpu.h"
#include "common/unorm.h"

namespace gfx {
namespace {

template <bool kFused>
[[gnu::always_inline]] inline float madd(float a, float b, float c) {
  if constexpr (kFused) return __builtin_fmaf(a, b, c);
  return a * b + c;
}

template <bool kFused>
[[gnu::always_inline]] inline float eval(const AttribPlane& p, float px, float py) {
  return madd<kFused>(p.dady, py, madd<kFused>(p.dadx, px, p.a0));
}

template <bool kFused>
[[gnu::always_inline]] inline void depth_block(const SetupTriangle& t, FragmentBlock& b) {
  for (int k = 0; k < 16; ++k) {
    const float px = static_cast<float>(b.x + (k & 3)), py = static_cast<float>(b.y + (k >> 2));
    b.depth[k] = float_to_depth24(eval<kFused>(t.z, px, py));
  }
}

template <bool kFused>
[[gnu::always_inline]] inline void color_block(const SetupTriangle& t, FragmentBlock& b) {
  for (int k = 0; k < 16; ++k) {
    if (!(b.mask & (1u << k))) continue;
    const float px = static_cast<float>(b.x + (k & 3)), py = static_cast<float>(b.y + (k >> 2));
    const float rw = 1.0f / eval<kFused>(t.inv_w, px, py);
    for (int i = 0; i < 4; ++i) b.rgba[k][i] = float_to_unorm8(eval<kFused>(t.color_over_w[i], px, py) * rw);
  }
}

// The same loops compiled for FMA hardware, chosen at run time.
__attribute__((target("fma"))) void depth_block_fma(const SetupTriangle& t, FragmentBlock& b) {
  depth_block<true>(t, b);
}
__attribute__((target("fma"))) void color_block_fma(const SetupTriangle& t, FragmentBlock& b) {
  color_block<true>(t, b);
}

}  // namespace

FragmentCore::FragmentCore() : fused_(cpu_has_fma()) {}

void FragmentCore::compute_depth(const SetupTriangle& t, FragmentBlock& b) const {
  if (fused_)
    depth_block_fma(t, b);
  else
    depth_block<false>(t, b);
}

void FragmentCore::shade(const SetupTriangle& t, FragmentBlock& b) {
  ++stats_.blocks;
  stats_.fragments_shaded += popcount16(b.mask);
  b.uniform = t.flat;
  if (t.flat) {
    std::memcpy(b.rgba[0], t.flat_rgba, 4);
    return;
  }
  if (fused_)
    color_block_fma(t, b);
  else
    color_block<false>(t, b);
}

}  // namespace gfx
