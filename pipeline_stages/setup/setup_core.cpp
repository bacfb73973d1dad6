#include "setup_core.h"

#include <algorithm>
#include <cmath>

namespace gfx {
namespace {

// Floor and ceiling of a fixed-point value divided by 256.
int64_t floor_fixed(int64_t v) { return v >> kSubpixelBits; }
int64_t ceil_fixed(int64_t v) { return -((-v) >> kSubpixelBits); }

// llvmpipe's coefficient setup (lp_state_setup.c), operation for operation.
struct PlaneSetup {
  float x0c, y0c, dx01o, dy01o, dx20o, dy20o;
  AttribPlane operator()(float a0, float a1, float a2) const {
    const float da01 = a0 - a1, da20 = a2 - a0;
    AttribPlane p;
    p.dadx = da01 * dy20o - da20 * dy01o;
    p.dady = da20 * dx01o - da01 * dx20o;
    p.a0 = a0 - (p.dadx * x0c + p.dady * y0c);
    return p;
  }
};

}  // namespace

void SetupCore::set_state(const RenderState& s, const PixelRect& draw_rect) {
  state_ = &s;
  draw_rect_ = draw_rect;
}

bool SetupCore::setup(const WindowVertex& w0, const WindowVertex& w1, const WindowVertex& w2,
                      const WindowVertex& provoking, SetupTriangle& out) {
  ++stats_.triangles_in;
  if (!w0.finite || !w1.finite || !w2.finite) {
    ++stats_.out_of_range;
    return false;
  }
  const WindowVertex* v[3] = {&w0, &w1, &w2};
  int64_t area = (w0.fx - w1.fx) * (w2.fy - w0.fy) - (w2.fx - w0.fx) * (w0.fy - w1.fy);
  if (area == 0) {
    ++stats_.zero_area;
    return false;
  }
  const RasterState& rs = state_->raster;
  // In device (y-down) coordinates a positive area is counter-clockwise in
  // GL's window coordinates.
  const bool ccw = area > 0;
  const bool front = (rs.front_face == GL_CCW) == ccw;
  if (rs.cull_enabled &&
      (rs.cull_face == GL_FRONT_AND_BACK || (rs.cull_face == GL_FRONT) == front)) {
    ++stats_.culled;
    return false;
  }
  if (area < 0) {
    std::swap(v[0], v[1]);
    area = -area;
  }
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& p = *v[i];
    const WindowVertex& q = *v[(i + 1) % 3];
    const int64_t dcdx = p.fy - q.fy, dcdy = p.fx - q.fx;
    int64_t c = dcdx * p.fx - dcdy * p.fy;
    const bool owned = dcdx < 0 || (dcdx == 0 && (fill_ == FillConvention::BottomLeft ? dcdy < 0 : dcdy > 0));
    if (owned) ++c;
    // Inside is c + dcdy*Y - dcdx*X > 0, i.e. E >= 0 with E one less.
    out.edge[i] = {-dcdx, dcdy, c - 1};
  }
  const int64_t min_x = std::min({w0.fx, w1.fx, w2.fx}), max_x = std::max({w0.fx, w1.fx, w2.fx});
  const int64_t min_y = std::min({w0.fy, w1.fy, w2.fy}), max_y = std::max({w0.fy, w1.fy, w2.fy});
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

  const WindowVertex &a = *v[0], &bv = *v[1], &cv = *v[2];
  const float dx01 = a.x - bv.x, dy01 = a.y - bv.y, dx20 = cv.x - a.x, dy20 = cv.y - a.y;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const PlaneSetup plane{a.x - 0.5f, a.y - 0.5f, dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa};
  out.z = plane(a.z, bv.z, cv.z);
  out.flat = rs.shade_model == GL_FLAT;
  const bool back_colors = state_->lighting.enabled && state_->lighting.two_side && !front;
  if (out.flat) {
    out.flat_color = back_colors ? provoking.back_color : provoking.front_color;
  } else {
    out.inv_w = plane(a.inv_w, bv.inv_w, cv.inv_w);
    const auto color = [&](const WindowVertex& w) -> const Vec4& {
      return back_colors ? w.back_color : w.front_color;
    };
    for (int ch = 0; ch < 4; ++ch)
      out.color_over_w[ch] = plane(color(a)[ch] * a.inv_w, color(bv)[ch] * bv.inv_w, color(cv)[ch] * cv.inv_w);
  }
  ++stats_.triangles_out;
  return true;
}

}  // namespace gfx
