#include "fragment_core.h"

#include "common/unorm.h"

namespace gfx {

void FragmentCore::compute_depth(const SetupTriangle& t, FragmentBlock& b) const {
  for (int k = 0; k < 16; ++k) {
    if (!(b.mask & (1u << k))) continue;
    const float x = b.x + (k & 3) + 0.5f, y = b.y + (k >> 2) + 0.5f;
    b.depth[k] = float_to_depth24(t.z.at(x, y));
  }
}

void FragmentCore::shade(const SetupTriangle& t, FragmentBlock& b) {
  ++stats_.blocks;
  stats_.fragments_shaded += popcount16(b.mask);
  if (t.flat) {
    uint8_t c[4];
    for (int i = 0; i < 4; ++i) c[i] = float_to_unorm8(t.flat_color[i]);
    for (int k = 0; k < 16; ++k)
      for (int i = 0; i < 4; ++i) b.rgba[k][i] = c[i];
    return;
  }
  for (int k = 0; k < 16; ++k) {
    if (!(b.mask & (1u << k))) continue;
    const float x = b.x + (k & 3) + 0.5f, y = b.y + (k >> 2) + 0.5f;
    const float w = 1.0f / t.inv_w.at(x, y);
    for (int i = 0; i < 4; ++i) b.rgba[k][i] = float_to_unorm8(t.color_over_w[i].at(x, y) * w);
  }
}

}  // namespace gfx
