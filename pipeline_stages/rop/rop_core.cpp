#include "rop_core.h"

#include <algorithm>
#include <cstring>

#include "common/unorm.h"
#include "raster/raster_core.h"

namespace gfx {
namespace {

// Factor for one channel `i` (3 = alpha) as an 8-bit unorm.
uint32_t factor(GLenum f, int i, const uint8_t* s, const uint8_t* d, const uint8_t* k) {
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: return s[i];
    case GL_ONE_MINUS_SRC_COLOR: return 255 - s[i];
    case GL_DST_COLOR: return d[i];
    case GL_ONE_MINUS_DST_COLOR: return 255 - d[i];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 255 - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 255 - d[3];
    case GL_CONSTANT_COLOR: return k[i];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255 - k[i];
    case GL_CONSTANT_ALPHA: return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255 - k[3];
    case GL_SRC_ALPHA_SATURATE:
      return i == 3 ? 255 : std::min<uint32_t>(s[3], 255 - d[3]);
    default: return 255;
  }
}

bool uses_destination(GLenum f) {
  return f == GL_DST_COLOR || f == GL_ONE_MINUS_DST_COLOR || f == GL_DST_ALPHA ||
         f == GL_ONE_MINUS_DST_ALPHA || f == GL_SRC_ALPHA_SATURATE;
}

}  // namespace

void RopCore::set_state(const BlendState& s) {
  state_ = s;
  const bool all_channels = s.color_mask[0] && s.color_mask[1] && s.color_mask[2] && s.color_mask[3];
  const bool blend_reads = s.enabled && (s.dst != GL_ZERO || uses_destination(s.src) ||
                                         s.equation == GL_MIN || s.equation == GL_MAX);
  reads_dst_ = blend_reads || !all_channels;
  plain_ = !s.enabled && all_channels;
  for (int i = 0; i < 4; ++i) constant_[i] = float_to_unorm8(s.constant[i]);
}

void RopCore::blend(const uint8_t* s, uint8_t* d) const {
  uint8_t out[4];
  for (int i = 0; i < 4; ++i) {
    const uint32_t sf = factor(state_.src, i, s, d, constant_);
    const uint32_t df = factor(state_.dst, i, s, d, constant_);
    const int32_t a = static_cast<int32_t>(mul_unorm8(s[i], sf));
    const int32_t b = static_cast<int32_t>(mul_unorm8(d[i], df));
    int32_t r;
    switch (state_.equation) {
      case GL_FUNC_SUBTRACT: r = a - b; break;
      case GL_FUNC_REVERSE_SUBTRACT: r = b - a; break;
      case GL_MIN: r = std::min(s[i], d[i]); break;
      case GL_MAX: r = std::max(s[i], d[i]); break;
      default: r = a + b; break;
    }
    out[i] = static_cast<uint8_t>(std::clamp(r, 0, 255));
  }
  for (int i = 0; i < 4; ++i)
    if (state_.color_mask[i]) d[i] = out[i];
}

void RopCore::write(const FragmentBlock& b, const ColorSurface& surface) {
  stats_.pixels_written += popcount16(b.mask);
  if (!plain_) {
    if (state_.enabled) stats_.pixels_blended += popcount16(b.mask);
    return write_masked(b, surface);
  }
  // Whole 32-bit pixels; a fully covered row of the block is one 16-byte store.
  for (int row = 0; row < 4; ++row) {
    const unsigned m = (b.mask >> (4 * row)) & 0xFu;
    if (m == 0) continue;
    uint8_t* d = surface.pixel(b.x, b.y + row);
    if (b.uniform) {
      uint32_t c;
      std::memcpy(&c, b.rgba[0], 4);
      if (m == 0xFu) {
        const uint32_t quad[4] = {c, c, c, c};
        std::memcpy(d, quad, 16);
        continue;
      }
      for (int i = 0; i < 4; ++i)
        if (m & (1u << i)) std::memcpy(d + 4 * i, &c, 4);
    } else if (m == 0xFu) {
      std::memcpy(d, b.rgba[4 * row], 16);
    } else {
      for (int i = 0; i < 4; ++i)
        if (m & (1u << i)) std::memcpy(d + 4 * i, b.rgba[4 * row + i], 4);
    }
  }
}

void RopCore::write_masked(const FragmentBlock& b, const ColorSurface& surface) const {
  for (int k = 0; k < 16; ++k) {
    if (!(b.mask & (1u << k))) continue;
    uint8_t* d = surface.pixel(b.x + (k & 3), b.y + (k >> 2));
    const uint8_t* s = b.rgba[b.uniform ? 0 : k];
    if (state_.enabled) {
      blend(s, d);
    } else {
      for (int i = 0; i < 4; ++i)
        if (state_.color_mask[i]) d[i] = s[i];
    }
  }
}

}  // namespace gfx
