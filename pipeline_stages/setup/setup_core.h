// Triangle setup core: culls, and builds the edge functions and attribute
// plane equations the rasterizer and the fragment stage evaluate.
//
// Fidelity note (as Mesa llvmpipe, lp_setup_tri.c and lp_state_setup.c;
// measured in MESA_RULES.md sections 2, 3, 5, 6, 8), in device coordinates
// (y down): the clip stage has snapped x and y to 8 sub-pixel bits relative
// to the pixel centre, so pixel (px, py) is sampled at (256 px, 256 py).
// The snapped area gives facing and drops zero-area triangles; a negative
// area swaps v0 and v1. Edge functions are exact 64-bit integers. Samples
// exactly on an edge belong to the triangle only on an owned edge: edges
// with the interior at larger x always, and among horizontal edges the one
// with the interior above in GL's y-up terms (llvmpipe's bottom_edge_rule
// for window-system buffers: FillConvention::BottomLeft), or below
// (TopLeft, the D3D convention, a what-if). Either rule makes shared edges
// watertight: every sample of a mesh is covered exactly once. Attribute
// planes are float, computed from the unsnapped positions in llvmpipe's
// vertex order and operation order, evaluated at integer pixel positions
// with fused multiply-adds, so colours and depth match llvmpipe bit for
// bit (colours perspective-correct through 1/w, depth linear).
//
// Lines and points follow MESA_RULES.md sections 9 and 10: a line is one
// parallelogram whose ends are moved by the diamond-exit rule and snapped
// rounding half away from zero, its four edges owning samples as a
// triangle's do; a point is a square of whole pixels around its snapped
// position.
//
// Numeric limits: |window x|, |window y| <= kGuardBandPixels (2^21) after
// clipping, so snapped coordinates need 30 bits, edge deltas 31 bits and
// every product in an edge function < 2^61: no overflow in int64.
#pragma once

#include <cstdint>

#include "common/render_state.h"
#include "common/vertex.h"

namespace gfx {

inline constexpr int kSubpixelBits = 8;
inline constexpr int64_t kFixedOne = int64_t{1} << kSubpixelBits;

enum class FillConvention : uint8_t { BottomLeft, TopLeft };

// Pixel rectangle [x0, x1) x [y0, y1) in device coordinates (y down).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// E(X, Y) = a*X + b*Y + c with X, Y sample positions in fixed point
// (pixel index * 256); the sample is inside when E >= 0 (the fill
// convention's bias is folded into c).
struct EdgeFunction {
  int64_t a, b, c;
  int64_t at(int64_t px, int64_t py) const { return a * (px << kSubpixelBits) + b * (py << kSubpixelBits) + c; }
};

// value(px, py) = fma(dady, py, fma(dadx, px, a0)) at integer pixel (px, py):
// a0 already includes the half-pixel offset of the sample position.
struct AttribPlane {
  float a0 = 0, dadx = 0, dady = 0;
};

// A set-up primitive: a triangle (3 edges), a line's parallelogram (4
// edges) or a point's pixel square (no edges: its bounds are its coverage).
struct SetupTriangle {
  int num_edges = 3;
  EdgeFunction edge[4];
  PixelRect bounds;  // covered pixels lie inside (bounding box clipped to the draw rect)
  bool front_facing = true;
  bool flat = false;
  Vec4 flat_color;
  uint8_t flat_rgba[4] = {0, 0, 0, 0};  // flat_color as the colour buffer stores it
  AttribPlane z;
  AttribPlane inv_w;
  AttribPlane color_over_w[4];  // smooth shading: colour / w
  int64_t area2 = 0;            // twice the snapped area, in fixed-point units^2
};

struct SetupStats {
  uint64_t triangles_in = 0;
  uint64_t culled = 0;
  uint64_t zero_area = 0;
  uint64_t out_of_range = 0;  // non-finite or beyond the guard band window position
  uint64_t empty_bounds = 0;  // bounding box outside the draw rectangle
  uint64_t triangles_out = 0;
  // Lines and points dropped at setup are in - out (the counters above are triangles').
  uint64_t lines_in = 0, lines_out = 0;
  uint64_t points_in = 0, points_out = 0;
};

class SetupCore {
 public:
  void set_fill_convention(FillConvention f) { fill_ = f; }
  FillConvention fill_convention() const { return fill_; }
  // Antialiasing (aa/): bounds that hold every pixel whose square the
  // primitive touches, not only the pixels whose centre it may cover, so
  // that a primitive between pixel centres reaches the sample buffers.
  void set_conservative_bounds(bool on) { conservative_ = on; }
  // The rectangle fragments may land in: viewport, scissor and surface.
  void set_state(const RenderState& s, const PixelRect& draw_rect);

  // False when the triangle produces no fragments (culled, zero area or out
  // of bounds). `provoking` gives the colour for GL_FLAT shading.
  bool setup(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
             const WindowVertex& provoking, SetupTriangle& out);
  // A line from v1 to v2 of the given width (flat colour: v2's), clipped to
  // `rect` (the surface and scissor: wide lines may leave the viewport).
  bool setup_line(const WindowVertex& v1, const WindowVertex& v2, float width, const PixelRect& rect,
                  SetupTriangle& out);
  // A point of the given size, a square of whole pixels.
  bool setup_point(const WindowVertex& v, float size, const PixelRect& rect, SetupTriangle& out);

  SetupStats& stats() { return stats_; }
  const SetupStats& stats() const { return stats_; }

 private:
  const RenderState* state_ = nullptr;
  PixelRect draw_rect_;
  FillConvention fill_ = FillConvention::BottomLeft;
  bool conservative_ = false;
  SetupStats stats_;
};

}  // namespace gfx
