#include "setup_core.h"

#include <algorithm>
#include <cmath>

#include "clip/clip_core.h"

namespace gfx {
namespace {

bool in_range(float v) { return std::fabs(v) <= kGuardBandPixels; }

// Floor and ceiling of a fixed-point value divided by 256.
int64_t floor_fixed(int64_t v) { return v >> kSubpixelBits; }
int64_t ceil_fixed(int64_t v) { return -((-v) >> kSubpixelBits); }

AttribPlane plane(float x0, float y0, float dx1, float dy1, float dx2, float dy2, float inv_det,
                  float a0, float a1, float a2) {
  const float da1 = a1 - a0, da2 = a2 - a0;
  AttribPlane p;
  p.dadx = (da1 * dy2 - da2 * dy1) * inv_det;
  p.dady = (da2 * dx1 - da1 * dx2) * inv_det;
  p.a0 = a0 - p.dadx * x0 - p.dady * y0;
  return p;
}

}  // namespace

int64_t SetupCore::snap(float c) { return static_cast<int64_t>(std::nearbyint((c - 0.5f) * 256.0f)); }

bool SetupCore::owns_edge(int64_t dx, int64_t dy) const {
  if (dy != 0) return dy < 0;  // left edges, in both conventions
  return fill_ == FillConvention::TopLeft ? dx < 0 : dx > 0;
}

void SetupCore::set_state(const RenderState& s, const PixelRect& draw_rect) {
  state_ = &s;
  draw_rect_ = draw_rect;
}

bool SetupCore::setup(const WindowVertex& w0, const WindowVertex& w1, const WindowVertex& w2,
                      const WindowVertex& provoking, SetupTriangle& out) {
  ++stats_.triangles_in;
  if (!in_range(w0.x) || !in_range(w0.y) || !in_range(w1.x) || !in_range(w1.y) ||
      !in_range(w2.x) || !in_range(w2.y)) {
    ++stats_.out_of_range;
    return false;
  }
  const WindowVertex* v[3] = {&w0, &w1, &w2};
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = snap(v[i]->x);
    Y[i] = snap(v[i]->y);
  }
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) {
    ++stats_.zero_area;
    return false;
  }
  const RasterState& rs = state_->raster;
  const bool ccw = area > 0;
  const bool front = (rs.front_face == GL_CCW) == ccw;
  if (rs.cull_enabled &&
      (rs.cull_face == GL_FRONT_AND_BACK || (rs.cull_face == GL_FRONT) == front)) {
    ++stats_.culled;
    return false;
  }
  // Orient counter-clockwise so that inside is E >= 0 for all three edges.
  if (!ccw) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    std::swap(v[1], v[2]);
    area = -area;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    EdgeFunction& e = out.edge[i];
    e.a = -dy;
    e.b = dx;
    e.c = dy * X[i] - dx * Y[i] - (owns_edge(dx, dy) ? 0 : 1);
  }
  const int64_t min_x = std::min({X[0], X[1], X[2]}), max_x = std::max({X[0], X[1], X[2]});
  const int64_t min_y = std::min({Y[0], Y[1], Y[2]}), max_y = std::max({Y[0], Y[1], Y[2]});
  PixelRect b;
  b.x0 = static_cast<int>(std::max<int64_t>(ceil_fixed(min_x), draw_rect_.x0));
  b.y0 = static_cast<int>(std::max<int64_t>(ceil_fixed(min_y), draw_rect_.y0));
  b.x1 = static_cast<int>(std::min<int64_t>(floor_fixed(max_x) + 1, draw_rect_.x1));
  b.y1 = static_cast<int>(std::min<int64_t>(floor_fixed(max_y) + 1, draw_rect_.y1));
  if (b.empty()) {
    ++stats_.empty_bounds;
    return false;
  }
  out.bounds = b;
  out.area2 = area;
  out.front_facing = front;

  const float x0 = v[0]->x, y0 = v[0]->y;
  const float dx1 = v[1]->x - x0, dy1 = v[1]->y - y0;
  const float dx2 = v[2]->x - x0, dy2 = v[2]->y - y0;
  const float det = dx1 * dy2 - dx2 * dy1;
  // The float area can be 0 (or of the other sign) for a sliver whose
  // snapped area is not: interpolate constants then.
  const float inv_det = det != 0.0f && std::isfinite(det) ? 1.0f / det : 0.0f;
  const auto mk = [&](float a0, float a1, float a2) {
    return plane(x0, y0, dx1, dy1, dx2, dy2, inv_det, a0, a1, a2);
  };
  out.z = mk(v[0]->z, v[1]->z, v[2]->z);
  out.flat = rs.shade_model == GL_FLAT;
  const bool back_colors = state_->lighting.enabled && state_->lighting.two_side && !front;
  if (out.flat) {
    out.flat_color = back_colors ? provoking.back_color : provoking.front_color;
  } else {
    out.inv_w = mk(v[0]->inv_w, v[1]->inv_w, v[2]->inv_w);
    const auto color = [&](int i) -> const Vec4& {
      return back_colors ? v[i]->back_color : v[i]->front_color;
    };
    for (int c = 0; c < 4; ++c)
      out.color_over_w[c] = mk(color(0)[c] * v[0]->inv_w, color(1)[c] * v[1]->inv_w,
                               color(2)[c] * v[2]->inv_w);
  }
  ++stats_.triangles_out;
  return true;
}

}  // namespace gfx
