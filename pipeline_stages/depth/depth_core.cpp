#include "depth_core.h"

#include "raster/raster_core.h"

namespace gfx {

bool DepthCore::compare(GLenum func, uint32_t in, uint32_t stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return in < stored;
    case GL_EQUAL: return in == stored;
    case GL_LEQUAL: return in <= stored;
    case GL_GREATER: return in > stored;
    case GL_NOTEQUAL: return in != stored;
    case GL_GEQUAL: return in >= stored;
    default: return true;  // GL_ALWAYS
  }
}

void DepthCore::test(FragmentBlock& b, const DepthSurface& s) {
  CoverageMask passed = 0;
  for (int k = 0; k < 16; ++k) {
    if (!(b.mask & (1u << k))) continue;
    ++stats_.tested;
    uint32_t* word = s.word(b.x + (k & 3), b.y + (k >> 2));
    const uint32_t stored = *word & kDepthMax;
    if (!compare(state_.func, b.depth[k], stored)) continue;
    passed |= 1u << k;
    ++stats_.passed;
    if (state_.write_mask) {
      *word = (*word & ~kDepthMax) | b.depth[k];
      ++stats_.writes;
    }
  }
  b.mask = passed;
}

}  // namespace gfx
