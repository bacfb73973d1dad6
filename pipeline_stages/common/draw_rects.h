// Where fragments may land, in device coordinates (y down): GL's viewport
// and scissor rectangles (origin bottom-left, y up) intersected with the
// surface.
#pragma once

#include <algorithm>

#include "common/render_state.h"
#include "setup/setup_core.h"

namespace gfx {

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// A GL window rectangle in device coordinates.
inline PixelRect device_rect(int x, int y, int w, int h, int surface_height) {
  return {x, surface_height - (y + h), x + w, surface_height - y};
}

// The scissor rectangle, or the whole surface with the test off.
inline PixelRect scissor_rect(const RasterState& r, int width, int height) {
  const PixelRect all{0, 0, width, height};
  if (!r.scissor_enabled) return all;
  return intersect(all, device_rect(r.scissor_x, r.scissor_y, r.scissor_w, r.scissor_h, height));
}

// Triangles land in viewport, scissor and surface.
inline PixelRect triangle_rect(const RenderState& s, int width, int height) {
  const ViewportState& vp = s.viewport;
  return intersect(scissor_rect(s.raster, width, height), device_rect(vp.x, vp.y, vp.width, vp.height, height));
}

}  // namespace gfx
