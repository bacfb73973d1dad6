// Conversions between float colour/depth and the buffers' unsigned
// normalised formats, in one place, as Mesa llvmpipe does them
// (MESA_RULES.md sections 6, 8, 11, 13).
#pragma once

#include <cmath>
#include <cstdint>

#include "surface.h"

namespace gfx {

inline float clamp_unit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Fragment colour to unorm8: min(c, 1) with NaN taken as 1 (minps), the
// float product with 255 rounded to nearest even, saturated to 0..255.
inline uint8_t float_to_unorm8(float c) {
  const float m = c < 1.0f ? c : 1.0f;
  const float v = std::nearbyint(m * 255.0f);
  return static_cast<uint8_t>(v > 0.0f ? v : 0.0f);
}

// Window z to the 24-bit depth buffer: clamp to [0, 1], float product with
// 2^24 - 1 (exact in float), round to nearest even.
inline uint32_t float_to_depth24(float z) {
  return static_cast<uint32_t>(std::nearbyint(clamp_unit(z) * 16777215.0f));
}

// glClearDepth's value (already clamped to [0, 1]) in double, as
// util_pack_mask_z.
inline uint32_t clear_depth24(double d) {
  return d >= 1.0 ? kDepthMax : static_cast<uint32_t>(std::nearbyint(d * kDepthMax));
}

// x * y / 255 for 8-bit unorms, rounded as llvmpipe's lp_build_mul_norm.
inline uint32_t mul_unorm8(uint32_t x, uint32_t y) {
  const uint32_t t = x * y;
  return (t + (t >> 8) + 128) >> 8;
}

}  // namespace gfx
