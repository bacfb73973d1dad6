// Line-sample antialiasing (Jones & Perry, "Antialiasing with Line
// Samples", MERL, 2000): per pixel a horizontal and a vertical line
// sample, centred on the pixel and spanning the filter's footprint.
//
// 1. Visibility: the line samples of a row are pieces of one scanline (of
//    a column, one vertical line), so the exact visible spans along every
//    scanline and every column are found by a scanline renderer
//    (span_line.h): two passes over the frame's primitives, sorted into
//    rows (columns) with an active list, in draw order.
// 2. Filtering: each line sample is stretched perpendicular to itself and
//    filtered, which is the 1D marginal of the 2D filter applied along the
//    line through summed tables (aa_filter.h); edge slopes are ignored
//    here, as the seed says.
// 3. Weights: every span boundary inside a line sample is an edge crossing
//    and adds sin^2 of the angle between the edge and the sample, times
//    the colour change across it (line_color_weight) and the filter's
//    relative value there; for the boundary where two surfaces intersect,
//    the angle comes from their depth gradients (the projected cross
//    product of the normals).
// 4. Blending: t = W_h / (W_h + W_v) (t = 1/2 when neither sample crosses
//    an edge), s = Hermite ramp of t (line_blend), pixel = s H + (1 - s) V.
//
// Where the seed is vague, the choices are: the colour change is the mean
// absolute RGB difference; crossings of a wide filter are weighted by the
// filter's relative value; the Hermite ramp is smoothstep over a window of
// width line_blend_width around t = 1/2; the horizontal pass stores RGBA8
// and its weight, as a hardware intermediate buffer would; outside the
// surface the filter is renormalised over what remains.
#pragma once

#include <cstdint>
#include <vector>

#include "aa/aa_filter.h"
#include "aa/aa_options.h"
#include "aa/aa_prim.h"
#include "aa/aa_stats.h"
#include "aa/span_line.h"
#include "common/surface.h"

namespace gfx {

class LineSampler {
 public:
  void configure(const AaOptions& o);
  void resize(int width, int height);
  // Both passes over the recorded frame, then the blend into `out`.
  void render(const AaFrame& frame, const ColorSurface& out, AaStats& stats);
  // The work of each pass of the last render (the timing model charges
  // them as two passes).
  const AaStats& pass_stats(bool horizontal) const { return horizontal ? h_stats_ : v_stats_; }

  // A command crossing line `v` of a pass (horizontal: row v, u = x;
  // vertical: column v, u = y); false when it does not. Public for tests.
  static bool cross(const AaPrim& p, FillConvention fill, bool horizontal, int v, uint32_t content, LineCrossing& out);
  static bool cross(const AaClear& c, bool horizontal, int v, uint32_t content, LineCrossing& out);

 private:
  struct PassResult {
    float rgba[4];
    float weight;
  };
  void pass(const AaFrame& frame, bool horizontal, std::vector<PassResult>& result, AaStats& stats);
  void filter_line(const SpanLine& line, int count, PassResult* out, size_t stride, AaStats& stats) const;
  float blend_share(float t) const;

  AaOptions options_;
  LineFilterTable table_;
  int width_ = 0, height_ = 0;
  std::vector<PassResult> h_, v_;
  SpanLine line_;
  AaStats h_stats_, v_stats_;
};

}  // namespace gfx
