#include "setup_core.h"

#include <algorithm>
#include <cmath>

#include "common/unorm.h"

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

// The edge from (xi, yi) to (xj, yj) as lp_setup_tri.c builds it.
EdgeFunction make_edge(int64_t xi, int64_t yi, int64_t xj, int64_t yj, FillConvention fill) {
  const int64_t dcdx = yi - yj, dcdy = xi - xj;
  int64_t c = dcdx * xi - dcdy * yi;
  const bool owned = dcdx < 0 || (dcdx == 0 && (fill == FillConvention::BottomLeft ? dcdy < 0 : dcdy > 0));
  if (owned) ++c;
  // Inside is c + dcdy*Y - dcdx*X > 0, i.e. E >= 0 with E one less.
  return {-dcdx, dcdy, c - 1};
}

// util_iround on x86-64: add or subtract one half, then truncate.
int64_t iround(float f) { return f >= 0.0f ? static_cast<int64_t>(f + 0.5f) : static_cast<int64_t>(f - 0.5f); }
bool finite_in_range(float f) { return std::isfinite(f) && std::fabs(f) < 4.0e6f; }

// Linear interpolation planes of a line (lp_setup_line.c setup_line_coefficients).
struct LinePlane {
  float dx_term, dy_term, ooa, x1c, y1c;
  AttribPlane operator()(float a1, float a2) const {
    const float da = a1 - a2;
    AttribPlane p;
    p.dadx = (da * dx_term) * ooa;
    p.dady = (da * dy_term) * ooa;
    p.a0 = a1 - (p.dadx * x1c + p.dady * y1c);
    return p;
  }
};

void set_flat_rgba(SetupTriangle& t) {
  for (int i = 0; i < 4; ++i) t.flat_rgba[i] = float_to_unorm8(t.flat_color[i]);
}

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
  out.num_edges = 3;
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& p = *v[i];
    const WindowVertex& q = *v[(i + 1) % 3];
    out.edge[i] = make_edge(p.fx, p.fy, q.fx, q.fy, fill_);
  }
  const int64_t min_x = std::min({w0.fx, w1.fx, w2.fx}), max_x = std::max({w0.fx, w1.fx, w2.fx});
  const int64_t min_y = std::min({w0.fy, w1.fy, w2.fy}), max_y = std::max({w0.fy, w1.fy, w2.fy});
  // Conservative: pixel squares reach half a pixel (128) beyond their centre.
  const int64_t grow = conservative_ ? kFixedOne / 2 : 0;
  PixelRect b;
  b.x0 = static_cast<int>(std::max<int64_t>(ceil_fixed(min_x - grow), draw_rect_.x0));
  b.y0 = static_cast<int>(std::max<int64_t>(ceil_fixed(min_y - grow), draw_rect_.y0));
  b.x1 = static_cast<int>(std::min<int64_t>(floor_fixed(max_x + grow) + 1, draw_rect_.x1));
  b.y1 = static_cast<int>(std::min<int64_t>(floor_fixed(max_y + grow) + 1, draw_rect_.y1));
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
  if (out.flat) set_flat_rgba(out);
  ++stats_.triangles_out;
  return true;
}

}  // namespace gfx

namespace gfx {

bool SetupCore::setup_line(const WindowVertex& v1, const WindowVertex& v2, float width, const PixelRect& rect,
                           SetupTriangle& out) {
  ++stats_.lines_in;
  float x1 = v1.x, y1 = v1.y, x2 = v2.x, y2 = v2.y;
  if (!finite_in_range(x1) || !finite_in_range(y1) || !finite_in_range(x2) || !finite_in_range(y2)) {
    return false;
  }
  const float dx = x1 - x2, dy = y1 - y2;
  if (dx * dx + dy * dy == 0.0f) {
    return false;
  }
  const int64_t w = iround(std::max(1.0f, width));
  const int64_t half = (w * 256) / 2;
  const auto rel = [](float f) { return (f - std::floor(f)) - 0.5f; };
  const auto pos = [](float f) { return f >= 0.0f; };
  float ex1 = rel(x1), ey1 = rel(y1), ex2 = rel(x2), ey2 = rel(y2);
  float ox1 = 0, oy1 = 0, ox2 = 0, oy2 = 0;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  float s;
  // Diamond-exit: does the line light the pixel of each end?
  if (x_major) {
    s = dy / dx;
    if (ey2 == -0.5f && dy < 0.0f) ey2 = 0.5f;
    bool start, end;
    if (std::fabs(ex1) + std::fabs(ey1) < 0.5f) start = true;
    else if (pos(ex1) == pos(-dx)) start = false;
    else if (pos(-ey1) != pos(dy)) start = true;
    else { const float t = (y1 - std::floor(y1)) + ex1 * s; start = 0.0f < t && t < 1.0f; }
    if (std::fabs(ex2) + std::fabs(ey2) < 0.5f) end = false;
    else if (pos(ex2) != pos(-dx)) end = false;
    else if (pos(-ey2) == pos(dy)) end = true;
    else { const float t = (y2 - std::floor(y2)) + ex2 * s; end = 0.0f < t && t < 1.0f; }
    const bool start0 = pos(-ex1) != pos(dx);
    const bool end0 = pos(ex2) == pos(-dx) || ex2 == 0.0f;
    if (dx < 0.0f) {
      std::swap(x1, x2);
      std::swap(y1, y2);
      if (start0 != start) { ox2 = -ex1 - 0.5f; oy2 = ox2 * s; }
      if (end0 != end) { ox1 = -ex2 - 0.5f; oy1 = ox1 * s; }
    } else {
      if (start0 != start) { ox1 = -ex1 + 0.5f; oy1 = ox1 * s; }
      if (end0 != end) { ox2 = -ex2 + 0.5f; oy2 = ox2 * s; }
    }
  } else {
    s = dx / dy;
    if (ex2 == -0.5f && dx < 0.0f) ex2 = 0.5f;
    bool start, end;
    if (std::fabs(ex1) + std::fabs(ey1) < 0.5f) start = true;
    else if (pos(-ey1) == pos(dy)) start = false;
    else if (pos(ex1) != pos(-dx)) start = true;
    else { const float t = (x1 - std::floor(x1)) + ey1 * s; start = 0.0f < t && t < 1.0f; }
    if (std::fabs(ex2) + std::fabs(ey2) < 0.5f) end = false;
    else if (pos(-ey2) != pos(dy)) end = false;
    else if (pos(ex2) == pos(-dx)) end = true;
    else { const float t = (x2 - std::floor(x2)) + ey2 * s; end = 0.0f <= t && t < 1.0f; }
    const bool start0 = pos(ey1) == pos(dy);
    const bool end0 = pos(-ey2) == pos(dy) || ey2 == 0.0f;
    if (dy > 0.0f) {
      std::swap(x1, x2);
      std::swap(y1, y2);
      if (start0 != start) { oy2 = -ey1 + 0.5f; ox2 = oy2 * s; }
      if (end0 != end) { oy1 = -ey2 + 0.5f; ox1 = oy1 * s; }
    } else {
      if (start0 != start) { oy1 = -ey1 - 0.5f; ox1 = oy1 * s; }
      if (end0 != end) { oy2 = -ey2 - 0.5f; ox2 = oy2 * s; }
    }
  }
  const auto snap = [](float f) { return iround(256.0f * f); };
  const int64_t X1 = snap(x1 + ox1 - 0.5f), X2 = snap(x2 + ox2 - 0.5f);
  const int64_t Y1 = snap(y1 + oy1 - 0.5f), Y2 = snap(y2 + oy2 - 0.5f);
  int64_t qx[4], qy[4];
  if (x_major) {
    qx[0] = X1; qy[0] = Y1 - half;
    qx[1] = X2; qy[1] = Y2 - half;
    qx[2] = X2; qy[2] = Y2 + half;
    qx[3] = X1; qy[3] = Y1 + half;
  } else {
    qx[0] = X1 - half; qy[0] = Y1;
    qx[1] = X2 - half; qy[1] = Y2;
    qx[2] = X2 + half; qy[2] = Y2;
    qx[3] = X1 + half; qy[3] = Y1;
  }
  const int64_t min_x = std::min({qx[0], qx[1], qx[2], qx[3]}), max_x = std::max({qx[0], qx[1], qx[2], qx[3]});
  const int64_t min_y = std::min({qy[0], qy[1], qy[2], qy[3]}), max_y = std::max({qy[0], qy[1], qy[2], qy[3]});
  const int64_t margin = conservative_ ? kFixedOne : 0;  // a pixel each side covers every touched square
  PixelRect b;
  b.x0 = static_cast<int>(std::max<int64_t>((min_x + 255 - margin) >> 8, rect.x0));
  b.x1 = static_cast<int>(std::min<int64_t>((max_x + 255 + margin) >> 8, rect.x1));
  b.y0 = static_cast<int>(std::max<int64_t>((min_y + 256 - margin) >> 8, rect.y0));
  b.y1 = static_cast<int>(std::min<int64_t>((max_y + 256 + margin) >> 8, rect.y1));
  if (b.empty()) {
    return false;
  }
  out.num_edges = 4;
  for (int i = 0; i < 4; ++i) out.edge[i] = make_edge(qx[i], qy[i], qx[(i + 1) % 4], qy[(i + 1) % 4], fill_);
  out.bounds = b;
  out.area2 = 0;
  out.front_facing = true;
  // Interpolation uses the original, unswapped ends.
  const float ooa = 1.0f / (dx * dx + dy * dy);
  const float grow = 1.0f + s * s;
  const LinePlane plane{x_major ? dx * grow : 0.0f, x_major ? 0.0f : dy * grow, ooa, v1.x - 0.5f, v1.y - 0.5f};
  out.z = plane(v1.z, v2.z);
  out.flat = state_->raster.shade_model == GL_FLAT;
  if (out.flat) {
    out.flat_color = v2.front_color;
  } else {
    out.inv_w = plane(v1.inv_w, v2.inv_w);
    for (int c = 0; c < 4; ++c)
      out.color_over_w[c] = plane(v1.front_color[c] * v1.inv_w, v2.front_color[c] * v2.inv_w);
  }
  if (out.flat) set_flat_rgba(out);
  ++stats_.lines_out;
  return true;
}

bool SetupCore::setup_point(const WindowVertex& v, float size, const PixelRect& rect, SetupTriangle& out) {
  ++stats_.points_in;
  if (!finite_in_range(v.x) || !finite_in_range(v.y)) {
    return false;
  }
  const float sz = std::clamp(size, 1.0f, 255.0f);
  const int64_t X = iround(256.0f * v.x), Y = iround(256.0f * v.y) - 1;
  const int64_t n = std::max<int64_t>(256, (iround(256.0f * sz) + 127) & ~int64_t{255}) >> 8;
  int64_t px0, py0;
  if (n == 1) {
    px0 = X >> 8;
    py0 = Y >> 8;
  } else if (n % 2 == 1) {
    px0 = (X >> 8) - (n - 1) / 2;
    py0 = (Y >> 8) - (n - 1) / 2;
  } else {
    px0 = ((X + 128) >> 8) - n / 2;
    py0 = ((Y + 128) >> 8) - n / 2;
  }
  PixelRect b;
  b.x0 = static_cast<int>(std::max<int64_t>(px0, rect.x0));
  b.y0 = static_cast<int>(std::max<int64_t>(py0, rect.y0));
  b.x1 = static_cast<int>(std::min<int64_t>(px0 + n, rect.x1));
  b.y1 = static_cast<int>(std::min<int64_t>(py0 + n, rect.y1));
  if (b.empty()) {
    return false;
  }
  out.num_edges = 0;
  out.bounds = b;
  out.area2 = 0;
  out.front_facing = true;
  out.z = {v.z, 0.0f, 0.0f};
  out.flat = true;
  out.flat_color = v.front_color;
  set_flat_rgba(out);
  ++stats_.points_out;
  return true;
}

}  // namespace gfx
