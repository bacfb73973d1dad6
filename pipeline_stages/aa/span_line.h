// Exact visibility along one line (a scanline or a pixel column): the
// spans of the line where one surface is visible, as a scanline renderer
// keeps them. Primitives and clears are inserted in draw order, each as the
// interval where it crosses the line, with depth linear along the line, so
// the depth test splits an existing span at most once (where the two depth
// functions cross); blending and colour masks combine the new colour with
// the old one. Each span remembers how steep the boundary that starts it
// is against the line (sin^2 of the angle between the line and the
// boundary: a primitive edge, a clip rectangle's side, or the line where
// two surfaces intersect, found from their depth gradients, which is the
// screen projection of the cross product of their plane normals).
//
// Simplified: a span whose colour comes from blending or a partial colour
// mask is kept linear between its end values (exact when both colours are
// constant or the blend is linear in them along the span). Depth compares
// continuous values with a tolerance of 2^-26 (below the 24-bit buffer's
// step) instead of quantised 24-bit values.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "aa/aa_stats.h"
#include "common/render_state.h"

namespace gfx {

// Colour along the line: channel i at u is (a[i] + b[i] u) / (c + d u).
struct LineColor {
  float a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
  float c = 1, d = 0;
  void at(double u, float* rgba) const;
  static LineColor constant(const float* rgba);
  static LineColor linear(double u0, const float* v0, double u1, const float* v1);
};

struct Span {
  double u0;            // start; the span ends where the next one starts
  uint32_t color_id;    // neighbours with the same colour and depth ids are one span
  uint32_t depth_id;
  float w;              // sin^2 of the starting boundary's angle to the line
  double z0, dz;        // depth z0 + dz u
  float gu, gv;         // the surface's screen depth gradient along and across the line
  LineColor color;
};

// A primitive or a clear where it crosses the line.
struct LineCrossing {
  double lo, hi;                // [lo, hi)
  float w_lo = 1, w_hi = 1;     // sin^2 of its boundaries at lo and hi
  uint32_t content = 0;         // id of its own colour and depth
  LineColor color;
  double z0 = 1, dz = 0;
  float gu = 0, gv = 0;
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool writes_depth = false;
  bool writes_color = true;
  bool combine = false;  // blend with the old colour under `blend` (blending or a partial colour mask)
  BlendState blend;
};

class SpanLine {
 public:
  // An empty line over [begin, end): colour 0, depth 1 (GL's initial buffers).
  void reset(double begin, double end);
  // `next_id` gives ids to colours derived from blending or partial writes.
  void insert(const LineCrossing& c, uint32_t& next_id, AaStats& stats);
  const std::vector<Span>& spans() const { return spans_; }
  double begin() const { return begin_; }
  double end() const { return end_; }
  double span_end(size_t i) const { return i + 1 < spans_.size() ? spans_[i + 1].u0 : end_; }

 private:
  void emit(const LineCrossing& c, const Span& old, double q0, double q1, bool pass, float w, uint32_t& next_id);
  std::vector<Span> spans_, pieces_;
  double begin_ = 0, end_ = 0;
};

}  // namespace gfx
