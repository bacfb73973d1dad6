#include "clear_core.h"

#include <algorithm>
#include <cstring>

#include "common/draw_rects.h"
#include "common/unorm.h"

namespace gfx {

void clear_surfaces(const ClearCommand& c, const ColorSurface& color, const DepthSurface& depth, ClearStats& stats) {
  if (!color.valid()) return;
  ++stats.clears;
  const RenderState& s = *c.state;
  const PixelRect r = scissor_rect(s.raster, color.width, color.height);
  if (r.empty()) return;
  const uint64_t pixels = static_cast<uint64_t>(r.x1 - r.x0) * (r.y1 - r.y0);
  const auto& cm = s.blend.color_mask;
  if ((c.mask & GL_COLOR_BUFFER_BIT) && (cm[0] || cm[1] || cm[2] || cm[3])) {
    const uint8_t v[4] = {float_to_unorm8(c.color.x), float_to_unorm8(c.color.y), float_to_unorm8(c.color.z),
                          float_to_unorm8(c.color.w)};
    if (cm[0] && cm[1] && cm[2] && cm[3]) {
      uint32_t packed;
      std::memcpy(&packed, v, 4);
      for (int y = r.y0; y < r.y1; ++y) {
        uint8_t* row = color.pixel(r.x0, y);
        for (int x = 0; x < r.x1 - r.x0; ++x) std::memcpy(row + 4 * x, &packed, 4);
      }
    } else {
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          uint8_t* p = color.pixel(x, y);
          for (int i = 0; i < 4; ++i)
            if (cm[i]) p[i] = v[i];
        }
    }
    stats.color_pixels += pixels;
  }
  if ((c.mask & GL_DEPTH_BUFFER_BIT) && s.depth.write_mask && depth.valid()) {
    const uint32_t d = clear_depth24(c.depth);
    for (int y = r.y0; y < r.y1; ++y) std::fill(depth.word(r.x0, y), depth.word(r.x0, y) + (r.x1 - r.x0), d);
    stats.depth_pixels += pixels;
  }
}

}  // namespace gfx
