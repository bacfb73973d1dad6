// Triangle setup core: snaps vertices to fixed point, culls, and builds the
// edge functions and attribute plane equations the rasterizer and the
// fragment stage evaluate.
//
// Fidelity note (as Mesa llvmpipe, lp_setup_tri.c): window x and y are
// snapped once, rounding to nearest, to 8 sub-pixel bits relative to the
// pixel centre (x - 0.5), so a sample position is an integer multiple of
// 256. Edge functions are exact 64-bit integers. The fill convention is a
// parameter (top-left or bottom-left in GL's y-up window coordinates);
// samples exactly on an edge belong to the triangle only on an owned edge,
// which makes shared edges watertight: every sample of a mesh is covered
// exactly once. Zero-area triangles (after snapping) are dropped here.
// Attributes are interpolated with float plane equations of the unsnapped
// window positions, evaluated at pixel centres; colours perspective-correct
// (through 1/w), depth linear in window space.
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

enum class FillConvention : uint8_t { TopLeft, BottomLeft };

// Pixel rectangle [x0, x1) x [y0, y1) in GL window coordinates (y up).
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

// value(x, y) = a0 + dadx * x + dady * y at window position (x, y).
struct AttribPlane {
  float a0 = 0, dadx = 0, dady = 0;
  float at(float x, float y) const { return a0 + dadx * x + dady * y; }
};

struct SetupTriangle {
  EdgeFunction edge[3];
  PixelRect bounds;  // covered pixels lie inside (bounding box clipped to the draw rect)
  bool front_facing = true;
  bool flat = false;
  Vec4 flat_color;
  AttribPlane z;
  AttribPlane inv_w;
  AttribPlane color_over_w[4];  // smooth shading: colour / w
  int64_t area2 = 0;            // twice the snapped area, in fixed-point units^2
};

struct SetupStats {
  uint64_t triangles_in = 0;
  uint64_t culled = 0;
  uint64_t zero_area = 0;
  uint64_t out_of_range = 0;  // beyond the guard band (should not happen after clipping)
  uint64_t empty_bounds = 0;  // bounding box outside the draw rectangle
  uint64_t triangles_out = 0;
};

class SetupCore {
 public:
  void set_fill_convention(FillConvention f) { fill_ = f; }
  FillConvention fill_convention() const { return fill_; }
  // The rectangle fragments may land in: viewport, scissor and surface.
  void set_state(const RenderState& s, const PixelRect& draw_rect);

  // False when the triangle produces no fragments (culled, zero area or out
  // of bounds). `provoking` gives the colour for GL_FLAT shading.
  bool setup(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
             const WindowVertex& provoking, SetupTriangle& out);

  SetupStats& stats() { return stats_; }
  const SetupStats& stats() const { return stats_; }

  // Fixed-point snap of one window coordinate, relative to the pixel centre.
  static int64_t snap(float window_coord);
  // Whether samples exactly on the directed edge (dx, dy) of a
  // counter-clockwise triangle belong to it.
  bool owns_edge(int64_t dx, int64_t dy) const;

 private:
  const RenderState* state_ = nullptr;
  PixelRect draw_rect_;
  FillConvention fill_ = FillConvention::TopLeft;
  SetupStats stats_;
};

}  // namespace gfx
