#include "aa/aa_prim.h"

#include "common/draw_rects.h"
#include "common/unorm.h"

namespace gfx {

AaPrim make_aa_prim(const SetupTriangle& t, const RenderState& s, int width, int height) {
  AaPrim p;
  p.t = t;
  // Points are whole pixels: their bounds are their coverage.
  p.rect = t.num_edges == 3 ? triangle_rect(s, width, height)
           : t.num_edges == 4 ? scissor_rect(s.raster, width, height)
                              : t.bounds;
  p.depth = s.depth;
  p.blend = s.blend;
  return p;
}

AaClear make_aa_clear(const ClearCommand& c, int width, int height) {
  const RenderState& s = *c.state;
  AaClear a;
  a.rect = scissor_rect(s.raster, width, height);
  const auto& cm = s.blend.color_mask;
  a.color = (c.mask & GL_COLOR_BUFFER_BIT) && (cm[0] || cm[1] || cm[2] || cm[3]);
  a.depth = (c.mask & GL_DEPTH_BUFFER_BIT) && s.depth.write_mask;
  for (int i = 0; i < 4; ++i) a.color_mask[i] = cm[i];
  a.rgba[0] = float_to_unorm8(c.color.x);
  a.rgba[1] = float_to_unorm8(c.color.y);
  a.rgba[2] = float_to_unorm8(c.color.z);
  a.rgba[3] = float_to_unorm8(c.color.w);
  a.depth24 = clear_depth24(c.depth);
  return a;
}

void AaFrame::add(const AaPrim& p) {
  if (p.depth.test_enabled && p.depth.write_mask) wrote_depth_ = true;
  commands_.emplace_back(p);
}

void AaFrame::add(const AaClear& c, int width, int height) {
  const bool whole = c.rect.x0 <= 0 && c.rect.y0 <= 0 && c.rect.x1 >= width && c.rect.y1 >= height;
  const bool all_channels = c.color_mask[0] && c.color_mask[1] && c.color_mask[2] && c.color_mask[3];
  if (whole && c.color && all_channels && (c.depth || !wrote_depth_)) {
    commands_.clear();
    wrote_depth_ = false;
  }
  if (c.color || c.depth) commands_.emplace_back(c);
}

bool AaFrame::painter_order_only() const {
  for (const Command& c : commands_) {
    const AaPrim* p = std::get_if<AaPrim>(&c);
    if (!p) continue;
    const auto& m = p->blend.color_mask;
    if (p->depth.test_enabled || p->blend.enabled || !(m[0] && m[1] && m[2] && m[3])) return false;
  }
  return true;
}

}  // namespace gfx
