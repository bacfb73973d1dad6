// Rasterizer core for lines and points (non-antialiased).
//
// Fidelity note: lines follow GL's diamond-exit rule for width 1 (GL 1.5
// section 3.4.1): an x-major line produces one fragment per pixel column
// whose centre lies in the half-open span [start, end) along the major
// axis, in the row whose centre is nearest the line there; wider lines
// extend the run to `width` pixels along the minor axis, centred, as GL
// specifies for aliased wide lines. Because spans are half-open, connected
// strips and loops hit each shared endpoint once. Points of size s cover the
// pixels whose centres lie in the half-open square [x-s/2, x+s/2) x
// [y-s/2, y+s/2). Attributes are interpolated linearly along the major axis
// (depth) and perspective-correct through 1/w (colour).
#pragma once

#include <cmath>
#include <cstdint>

#include "common/vertex.h"
#include "setup/setup_core.h"

namespace gfx {

struct LineStats {
  uint64_t lines = 0;
  uint64_t points = 0;
  uint64_t fragments = 0;
};

// One fragment of a line or point.
struct LineFragment {
  int x, y;
  float z;
  Vec4 color;
};

class LineRaster {
 public:
  // Calls emit(const LineFragment&) for each fragment inside `rect`.
  template <class Emit>
  void line(const WindowVertex& a, const WindowVertex& b, const Vec4* flat_color, float width,
            const PixelRect& rect, Emit&& emit);
  template <class Emit>
  void point(const WindowVertex& a, float size, const PixelRect& rect, Emit&& emit);

  LineStats& stats() { return stats_; }
  const LineStats& stats() const { return stats_; }

 private:
  LineStats stats_;
};

template <class Emit>
void LineRaster::line(const WindowVertex& a, const WindowVertex& b, const Vec4* flat_color,
                      float width, const PixelRect& rect, Emit&& emit) {
  ++stats_.lines;
  const float dx = b.x - a.x, dy = b.y - a.y;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const float major_a = x_major ? a.x : a.y, major_b = x_major ? b.x : b.y;
  const float minor_a = x_major ? a.y : a.x, minor_b = x_major ? b.y : b.x;
  const float len = major_b - major_a;
  if (len == 0.0f || !std::isfinite(len)) return;
  const int w = std::max(1, static_cast<int>(std::lround(width)));
  // Pixel centres c + 0.5 in [start, end) walking from a to b.
  const bool forward = len > 0.0f;
  const float lo = forward ? major_a : major_b, hi = forward ? major_b : major_a;
  int first = static_cast<int>(std::ceil(lo - 0.5f));
  int last = static_cast<int>(std::ceil(hi - 0.5f)) - 1;  // exclusive end
  if (!forward) {  // half-open at the start vertex a, which is now `hi`
    first = static_cast<int>(std::floor(lo - 0.5f)) + 1;
    last = static_cast<int>(std::floor(hi - 0.5f));
  }
  const int major_lo = x_major ? rect.x0 : rect.y0, major_hi = x_major ? rect.x1 : rect.y1;
  first = std::max(first, major_lo);
  last = std::min(last, major_hi - 1);
  for (int c = first; c <= last; ++c) {
    const float t = ((c + 0.5f) - major_a) / len;
    const float minor = minor_a + (minor_b - minor_a) * t;
    const int row0 = static_cast<int>(std::floor(minor - 0.5f * (w - 1)));
    const float z = a.z + (b.z - a.z) * t;
    Vec4 color;
    if (flat_color) {
      color = *flat_color;
    } else {
      const float iw = a.inv_w + (b.inv_w - a.inv_w) * t;
      for (int k = 0; k < 4; ++k)
        color[k] = (a.front_color[k] * a.inv_w + (b.front_color[k] * b.inv_w - a.front_color[k] * a.inv_w) * t) / iw;
    }
    for (int r = row0; r < row0 + w; ++r) {
      const int x = x_major ? c : r, y = x_major ? r : c;
      if (x < rect.x0 || x >= rect.x1 || y < rect.y0 || y >= rect.y1) continue;
      ++stats_.fragments;
      emit(LineFragment{x, y, z, color});
    }
  }
}

template <class Emit>
void LineRaster::point(const WindowVertex& a, float size, const PixelRect& rect, Emit&& emit) {
  ++stats_.points;
  const float half = std::max(1.0f, std::round(size)) * 0.5f;
  const int x0 = std::max(rect.x0, static_cast<int>(std::ceil(a.x - half - 0.5f)));
  const int x1 = std::min(rect.x1, static_cast<int>(std::ceil(a.x + half - 0.5f)));
  const int y0 = std::max(rect.y0, static_cast<int>(std::ceil(a.y - half - 0.5f)));
  const int y1 = std::min(rect.y1, static_cast<int>(std::ceil(a.y + half - 0.5f)));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      ++stats_.fragments;
      emit(LineFragment{x, y, a.z, a.front_color});
    }
}

}  // namespace gfx
