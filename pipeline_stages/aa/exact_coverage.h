// The analytic reference: every pixel's colour is the integral over the
// pixel square of the visible surface's colour (a box filter), with
// visibility solved exactly. Exact visibility here means painter's order:
// frames whose draws are all opaque replacements without depth test (the
// 2D scenes); the primitives are visited front to back (last drawn first)
// and each pixel keeps the part of its square not yet covered as convex
// polygons, which every primitive clips by its edges (double precision,
// so areas are exact to about 1e-12 of a pixel). A clear gives the rest of
// its rectangle its colour.
//
// Colour: a flat primitive's RGBA8 colour; a smooth one evaluated at the
// centroid of each visible piece, which is its exact mean where colour is
// affine in screen space (w constant) and an approximation otherwise.
#pragma once

#include <cstdint>
#include <vector>

#include "aa/aa_prim.h"
#include "aa/aa_stats.h"
#include "common/surface.h"

namespace gfx {

class ExactCoverage {
 public:
  // Renders a frame that AaFrame::painter_order_only() accepts.
  static void render(const AaFrame& frame, FillConvention fill, const ColorSurface& out, AaStats& stats);

  // Area of the pixel square (px, py) covered by the primitive (edges and
  // rectangle), in [0, 1]: the coverage the tests compare the modes with.
  static double pixel_coverage(const SetupTriangle& t, FillConvention fill, const PixelRect& rect, int px, int py);
};

}  // namespace gfx
