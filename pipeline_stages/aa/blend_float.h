// GL 1.x blending and colour masks on float colours in [0, 1], for the
// deferred modes, which keep colour as functions along a line rather than
// as 8-bit samples (the same factors and equations as rop_core.cpp).
#pragma once

#include <algorithm>

#include "common/render_state.h"

namespace gfx {

inline float blend_factor(GLenum f, int i, const float* s, const float* d, const Vec4& k) {
  const float kc[4] = {k.x, k.y, k.z, k.w};
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 1;
    case GL_SRC_COLOR: return s[i];
    case GL_ONE_MINUS_SRC_COLOR: return 1 - s[i];
    case GL_DST_COLOR: return d[i];
    case GL_ONE_MINUS_DST_COLOR: return 1 - d[i];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1 - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1 - d[3];
    case GL_CONSTANT_COLOR: return kc[i];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1 - kc[i];
    case GL_CONSTANT_ALPHA: return kc[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1 - kc[3];
    case GL_SRC_ALPHA_SATURATE: return i == 3 ? 1 : std::min(s[3], 1 - d[3]);
    default: return 1;
  }
}

// d = blend(s, d) under `b`, channels outside the colour mask kept.
inline void blend_float(const BlendState& b, const float* s, float* d) {
  float out[4];
  for (int i = 0; i < 4; ++i) {
    if (!b.enabled) {
      out[i] = s[i];
      continue;
    }
    const float x = s[i] * blend_factor(b.src, i, s, d, b.constant);
    const float y = d[i] * blend_factor(b.dst, i, s, d, b.constant);
    float r;
    switch (b.equation) {
      case GL_FUNC_SUBTRACT: r = x - y; break;
      case GL_FUNC_REVERSE_SUBTRACT: r = y - x; break;
      case GL_MIN: r = std::min(s[i], d[i]); break;
      case GL_MAX: r = std::max(s[i], d[i]); break;
      default: r = x + y; break;
    }
    out[i] = std::clamp(r, 0.0f, 1.0f);
  }
  for (int i = 0; i < 4; ++i)
    if (b.color_mask[i]) d[i] = out[i];
}

}  // namespace gfx
