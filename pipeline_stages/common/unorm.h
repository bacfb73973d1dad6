// Conversions between float colour/depth and the buffers' unsigned
// normalised formats, in one place so that they match Mesa llvmpipe's.
#pragma once

#include <cmath>
#include <cstdint>

#include "surface.h"

namespace gfx {

inline float clamp_unit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Float colour to unorm8: clamp, scale by 255, round to nearest.
inline uint8_t float_to_unorm8(float v) {
  return static_cast<uint8_t>(clamp_unit(v) * 255.0f + 0.5f);
}

// Window z in [0, 1] to the 24-bit depth buffer.
inline uint32_t float_to_depth24(float z) {
  return static_cast<uint32_t>(static_cast<double>(clamp_unit(z)) * kDepthMax + 0.5);
}

// x * y / 255 rounded, exact for all 8-bit x, y (the blend multiply).
inline uint32_t mul_unorm8(uint32_t x, uint32_t y) {
  const uint32_t t = x * y + 128;
  return (t + (t >> 8)) >> 8;
}

}  // namespace gfx
