// SetupCore: edge functions and the fill rule at the boundary, facing,
// culling and zero area (MESA_RULES.md sections 2 and 5). Every expected
// pixel set is worked out by hand below, in device coordinates (y down):
// pixel (px, py) samples at fixed point (256 px, 256 py).
#include <gtest/gtest.h>

#include <algorithm>

#include "pipeline_test_util.h"

namespace gfx::ptest {
namespace {

class SetupTest : public ::testing::Test {
 protected:
  void SetUp() override { set({-64, -64, 64, 64}); }
  void set(const PixelRect& r) {
    rect_ = r;
    setup_.set_state(*state_, rect_);
  }
  // Pixels lit by the triangle, or nothing if setup drops it.
  std::vector<Pixel> cover(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
    SetupTriangle t;
    if (!setup_.setup(a, b, c, c, t)) return {};
    last_ = t;
    const auto hits = raster_hits(t, raster_);
    EXPECT_EQ(pixels_of(hits), pixels_of(brute_hits(t, rect_)));
    return pixels_of(hits);
  }
  std::vector<Pixel> cover_px(int ax, int ay, int bx, int by, int cx, int cy) {
    return cover(pixel_vertex(ax, ay), pixel_vertex(bx, by), pixel_vertex(cx, cy));
  }

  std::shared_ptr<RenderState> state_ = default_state();
  PixelRect rect_;
  SetupCore setup_;
  RasterCore raster_;
  SetupTriangle last_;
};

std::vector<Pixel> sorted(std::vector<Pixel> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Triangle A = device (2,2), (6,2), (2,6) (pixel units).
// area = (X0-X1)(Y2-Y0) - (X2-X0)(Y0-Y1) = (-1024)(1024) - 0 = -1048576 < 0,
// so v0 and v1 swap: v0 = (6,2), v1 = (2,2), v2 = (2,6).
// Edge v0->v1: dcdx = Y0-Y1 = 0, dcdy = X0-X1 = 1024 > 0: horizontal, not
//   owned with bottom_edge_rule; E = 1024 (256 py - 512) > 0 iff py > 2.
//   (y = 2 is the TOP edge in GL terms: the interior is below it in device y.)
// Edge v1->v2: dcdx = 512-1536 < 0: owned (left edge); E = 1024 (256 px - 512),
//   px = 2 has E = 0 and is lit.
// Edge v2->v0: dcdx = 1024 > 0, not owned; E = 1024 (2048 - X - Y): lit iff
//   px + py < 8 (the hypotenuse's centres px + py = 8 are NOT lit).
// So A lights py = 3: px 2,3,4; py = 4: px 2,3; py = 5: px 2.
const std::vector<Pixel> kTriA = {{2, 3}, {3, 3}, {4, 3}, {2, 4}, {3, 4}, {2, 5}};
// Triangle B = (6,2), (6,6), (2,6), the other half of the square: right edge
// x = 6 not owned (px <= 5), bottom edge (GL bottom: device y = 6, interior
// above in GL) owned (py <= 6), hypotenuse owned (px + py >= 8):
// py = 3: px 5; py = 4: 4,5; py = 5: 3,4,5; py = 6: 2..5.
const std::vector<Pixel> kTriB = {{5, 3}, {4, 4}, {5, 4}, {3, 5}, {4, 5}, {5, 5},
                                  {2, 6}, {3, 6}, {4, 6}, {5, 6}};

TEST_F(SetupTest, HandComputedHalfSquaresBothWindings) {
  EXPECT_EQ(sorted(cover_px(2, 2, 6, 2, 2, 6)), sorted(kTriA));  // CW in GL
  EXPECT_EQ(sorted(cover_px(2, 2, 2, 6, 6, 2)), sorted(kTriA));  // CCW in GL
  EXPECT_EQ(sorted(cover_px(6, 2, 6, 6, 2, 6)), sorted(kTriB));
  EXPECT_EQ(sorted(cover_px(6, 2, 2, 6, 6, 6)), sorted(kTriB));
  // Rotations of the vertex order change nothing.
  EXPECT_EQ(sorted(cover_px(6, 2, 2, 6, 2, 2)), sorted(kTriA));
  EXPECT_EQ(sorted(cover_px(2, 6, 6, 2, 6, 6)), sorted(kTriB));
}

// The square x in [2, 6], y in [2, 6] (device, edges through sample points)
// as two triangles: columns 2..5 (left edge in, right out) and device rows
// 3..6 (device row 2 is the GL top edge: out; device row 6 the GL bottom: in),
// each pixel exactly once. MESA_RULES.md section 2 `fill_demo` says the same
// in GL terms: "left and bottom edges in, right and top edges out".
TEST_F(SetupTest, SquareOwnsLeftAndBottomEdgesBottomLeft) {
  std::map<Pixel, int> n;
  for (const auto& p : cover_px(2, 2, 6, 2, 2, 6)) ++n[p];
  for (const auto& p : cover_px(6, 2, 6, 6, 2, 6)) ++n[p];
  std::map<Pixel, int> want;
  for (int y = 3; y <= 6; ++y)
    for (int x = 2; x <= 5; ++x) want[{x, y}] = 1;
  EXPECT_EQ(n, want);
}

// TopLeft (D3D, a what-if): the horizontal edge owned is the other one.
// For A, edge v0->v1 (dcdx = 0, dcdy > 0) is now owned: py = 2 is lit for
// px + py < 8, px >= 2: px 2..5. For B, the bottom edge (dcdy < 0) is not:
// py = 6 drops out. The square becomes device rows 2..5.
TEST_F(SetupTest, SquareOwnsLeftAndTopEdgesTopLeft) {
  setup_.set_fill_convention(FillConvention::TopLeft);
  std::map<Pixel, int> n;
  const auto a = cover_px(2, 2, 6, 2, 2, 6);
  EXPECT_EQ(a.size(), 6u + 4u);
  for (const auto& p : a) ++n[p];
  for (const auto& p : cover_px(2, 6, 6, 6, 6, 2)) ++n[p];  // B, other winding
  std::map<Pixel, int> want;
  for (int y = 2; y <= 5; ++y)
    for (int x = 2; x <= 5; ++x) want[{x, y}] = 1;
  EXPECT_EQ(n, want);
}

// A sample exactly on a vertical edge: the triangle (0,-2),(0,2),(4,0) lies
// to the right of x = 0, so x = 0 is its LEFT edge and the samples (0,-1),
// (0,0), (0,1) (strictly inside the other two edges: x + 2|y| < 4) are lit;
// its mirror (0,-2),(0,2),(-4,0) has x = 0 as a RIGHT edge: not lit.
TEST_F(SetupTest, SampleOnVerticalEdge) {
  const auto right_of_line = cover_px(0, -2, 0, 2, 4, 0);
  const auto left_of_line = cover_px(0, -2, 0, 2, -4, 0);
  for (int y = -1; y <= 1; ++y) {
    EXPECT_NE(std::find(right_of_line.begin(), right_of_line.end(), Pixel{0, y}), right_of_line.end()) << y;
    EXPECT_EQ(std::find(left_of_line.begin(), left_of_line.end(), Pixel{0, y}), left_of_line.end()) << y;
  }
}

// Horizontal edge at device y = 0. Triangle (-2,0),(2,0),(0,4) lies BELOW it
// in device y, i.e. the edge is its GL top edge: samples (-1,0),(0,0),(1,0)
// are out. Triangle (-2,0),(2,0),(0,-4) lies above: the edge is its GL bottom
// edge: they are in. TopLeft swaps both.
TEST_F(SetupTest, SampleOnHorizontalEdge) {
  for (FillConvention f : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    setup_.set_fill_convention(f);
    const auto below = cover_px(-2, 0, 2, 0, 0, 4);
    const auto above = cover_px(-2, 0, 0, -4, 2, 0);
    const bool bl = f == FillConvention::BottomLeft;
    for (int x = -1; x <= 1; ++x) {
      const bool in_below = std::find(below.begin(), below.end(), Pixel{x, 0}) != below.end();
      const bool in_above = std::find(above.begin(), above.end(), Pixel{x, 0}) != above.end();
      EXPECT_EQ(in_below, !bl) << x;
      EXPECT_EQ(in_above, bl) << x;
    }
  }
}

// A sample one sub-pixel unit inside or outside an edge: the bias is exactly 1.
TEST_F(SetupTest, OneSubpixelFromTheEdge) {
  // Left edge at X = 1 (fixed): pixel 0 (X = 0) is outside, by one unit.
  SetupTriangle t;
  ASSERT_TRUE(setup_.setup(fixed_vertex(1, -512), fixed_vertex(1, 512), fixed_vertex(1025, 0), fixed_vertex(0, 0), t));
  EXPECT_TRUE(raster_hits(t, raster_).count({1, 0}));
  EXPECT_FALSE(raster_hits(t, raster_).count({0, 0}));
  // Right edge at X = -1 of the mirrored triangle: pixel 0 is outside.
  ASSERT_TRUE(setup_.setup(fixed_vertex(-1, -512), fixed_vertex(-1, 512), fixed_vertex(-1025, 0), fixed_vertex(0, 0), t));
  EXPECT_FALSE(raster_hits(t, raster_).count({0, 0}));
  EXPECT_TRUE(raster_hits(t, raster_).count({-1, 0}));
  // A right edge at X = +1 keeps pixel 0 (inside by one unit).
  ASSERT_TRUE(setup_.setup(fixed_vertex(1, -512), fixed_vertex(1, 512), fixed_vertex(-1023, 0), fixed_vertex(0, 0), t));
  EXPECT_TRUE(raster_hits(t, raster_).count({0, 0}));
}

// The edge functions at the vertices are exactly the bias: E = 0 - 1 + owned.
// For A (after the swap): edge 0 not owned -> E(v0) = -1; edge 1 owned -> 0;
// edge 2 not owned -> -1.
TEST_F(SetupTest, EdgeFunctionValuesAtVertices) {
  SetupTriangle t;
  ASSERT_TRUE(setup_.setup(pixel_vertex(2, 2), pixel_vertex(6, 2), pixel_vertex(2, 6), pixel_vertex(2, 6), t));
  EXPECT_EQ(t.num_edges, 3);
  EXPECT_EQ(t.edge[0].at(6, 2), -1);
  EXPECT_EQ(t.edge[0].at(2, 2), -1);
  EXPECT_EQ(t.edge[1].at(2, 2), 0);
  EXPECT_EQ(t.edge[1].at(2, 6), 0);
  EXPECT_EQ(t.edge[2].at(2, 6), -1);
  EXPECT_EQ(t.edge[2].at(6, 2), -1);
  // One pixel inside each edge: edge 0 at (3,3): 1024*(768-512) - 1 = 262143.
  EXPECT_EQ(t.edge[0].at(3, 3), 1024 * 256 - 1);
  // Twice the area in fixed-point units: 1024 * 1024.
  EXPECT_EQ(t.area2, 1024 * 1024);
  // Bounds: x in [ceil(512/256), floor(1536/256)] = [2, 6], y alike.
  EXPECT_EQ(t.bounds.x0, 2);
  EXPECT_EQ(t.bounds.x1, 7);
  EXPECT_EQ(t.bounds.y0, 2);
  EXPECT_EQ(t.bounds.y1, 7);
}

TEST_F(SetupTest, ZeroAreaAfterSnappingIsDropped) {
  SetupTriangle t;
  // Collinear in fixed point: (0,0), (256,256), (512,512): area = (-256)(512) - (512)(-256) = 0.
  EXPECT_FALSE(setup_.setup(fixed_vertex(0, 0), fixed_vertex(256, 256), fixed_vertex(512, 512), fixed_vertex(0, 0), t));
  // Repeated vertices.
  EXPECT_FALSE(setup_.setup(fixed_vertex(5, 7), fixed_vertex(5, 7), fixed_vertex(900, 3), fixed_vertex(0, 0), t));
  EXPECT_FALSE(setup_.setup(fixed_vertex(5, 7), fixed_vertex(5, 7), fixed_vertex(5, 7), fixed_vertex(0, 0), t));
  EXPECT_EQ(setup_.stats().zero_area, 3u);
  // Distinct float positions that snap to one point: the float area is not
  // zero, the snapped one is, and that is what counts.
  WindowVertex a = fixed_vertex(0, 0), b = a, c = a;
  b.x += 1.0f / 1024;
  c.y += 1.0f / 1024;
  EXPECT_FALSE(setup_.setup(a, b, c, c, t));
  EXPECT_EQ(setup_.stats().zero_area, 4u);
  // The smallest non-zero area: (0,0),(1,0),(0,1) in fixed units: area 1, no
  // sample inside except the owned-vertex sample (0,0)? E for the left edge
  // (0,1)->(0,0)... is owned and E = 0 at (0,0); the bottom edge (0,0)->(1,0)
  // is horizontal with the interior at larger device y (GL top edge): not owned,
  // so (0,0) is out and the triangle lights nothing, but it is set up.
  EXPECT_TRUE(setup_.setup(fixed_vertex(0, 0), fixed_vertex(1, 0), fixed_vertex(0, 1), fixed_vertex(0, 0), t));
  EXPECT_TRUE(raster_hits(t, raster_).empty());
  EXPECT_EQ(setup_.stats().triangles_in, 5u);
  EXPECT_EQ(setup_.stats().triangles_out, 1u);
}

TEST_F(SetupTest, NonFiniteVertexIsDropped) {
  SetupTriangle t;
  WindowVertex bad = pixel_vertex(1, 1);
  bad.finite = false;
  EXPECT_FALSE(setup_.setup(pixel_vertex(0, 0), bad, pixel_vertex(0, 5), pixel_vertex(0, 5), t));
  EXPECT_EQ(setup_.stats().out_of_range, 1u);
}

TEST_F(SetupTest, FacingFromSnappedArea) {
  SetupTriangle t;
  // Device (0,0),(0,4),(4,0): device area = (0-0)(0-0) - (4-0)(0-4)*... =
  // (X0-X1)(Y2-Y0) - (X2-X0)(Y0-Y1) = 0*0 - 1024*(-1024) > 0: CCW in GL
  // (flip y: (0,H),(0,H-4),(4,H) goes down then right-up: counter-clockwise).
  ASSERT_TRUE(setup_.setup(pixel_vertex(0, 0), pixel_vertex(0, 4), pixel_vertex(4, 0), pixel_vertex(4, 0), t));
  EXPECT_TRUE(t.front_facing);
  ASSERT_TRUE(setup_.setup(pixel_vertex(0, 0), pixel_vertex(4, 0), pixel_vertex(0, 4), pixel_vertex(0, 4), t));
  EXPECT_FALSE(t.front_facing);
  state_->raster.front_face = GL_CW;
  ASSERT_TRUE(setup_.setup(pixel_vertex(0, 0), pixel_vertex(4, 0), pixel_vertex(0, 4), pixel_vertex(0, 4), t));
  EXPECT_TRUE(t.front_facing);
  // A sliver whose float area is CW but whose snapped area is CCW is front
  // facing (llvmpipe decides on the snapped area): fixed (0,0),(0,1024),(1,512)
  // has area (0)(512) - (1)(-1024) = 1024 > 0 (CCW); its floats say otherwise.
  state_->raster.front_face = GL_CCW;
  WindowVertex a = fixed_vertex(0, 0), b = fixed_vertex(0, 1024), c = fixed_vertex(1, 512);
  c.x = a.x - 0.001f;  // float position on the other side
  ASSERT_TRUE(setup_.setup(a, b, c, c, t));
  EXPECT_TRUE(t.front_facing);
}

TEST_F(SetupTest, Culling) {
  SetupTriangle t;
  const WindowVertex p0 = pixel_vertex(0, 0), p1 = pixel_vertex(0, 4), p2 = pixel_vertex(4, 0);  // CCW = front
  state_->raster.cull_enabled = true;
  const struct {
    GLenum cull, front;
    bool ccw_drawn, cw_drawn;
  } cases[] = {
      {GL_BACK, GL_CCW, true, false},  {GL_FRONT, GL_CCW, false, true}, {GL_FRONT_AND_BACK, GL_CCW, false, false},
      {GL_BACK, GL_CW, false, true},   {GL_FRONT, GL_CW, true, false},  {GL_FRONT_AND_BACK, GL_CW, false, false},
  };
  uint64_t culled = 0;
  for (const auto& k : cases) {
    state_->raster.cull_face = k.cull;
    state_->raster.front_face = k.front;
    EXPECT_EQ(setup_.setup(p0, p1, p2, p2, t), k.ccw_drawn) << k.cull << " " << k.front;
    EXPECT_EQ(setup_.setup(p0, p2, p1, p1, t), k.cw_drawn) << k.cull << " " << k.front;
    culled += !k.ccw_drawn + !k.cw_drawn;
  }
  EXPECT_EQ(setup_.stats().culled, culled);
  // Disabled: both drawn whatever cull_face says.
  state_->raster.cull_enabled = false;
  state_->raster.cull_face = GL_FRONT_AND_BACK;
  EXPECT_TRUE(setup_.setup(p0, p1, p2, p2, t));
  EXPECT_TRUE(setup_.setup(p0, p2, p1, p1, t));
}

TEST_F(SetupTest, OutsideTheDrawRectIsDroppedAsEmptyBounds) {
  set({0, 0, 16, 16});
  SetupTriangle t;
  EXPECT_FALSE(setup_.setup(pixel_vertex(20, 0), pixel_vertex(20, 5), pixel_vertex(25, 0), pixel_vertex(25, 0), t));
  EXPECT_EQ(setup_.stats().empty_bounds, 1u);
  // Touching the rectangle's right border x = 16 only with its left edge: the
  // samples at px = 16 are outside the rect [0, 16).
  EXPECT_FALSE(setup_.setup(pixel_vertex(16, 0), pixel_vertex(16, 5), pixel_vertex(21, 0), pixel_vertex(21, 0), t));
  // Bounds are clipped to the rect.
  ASSERT_TRUE(setup_.setup(pixel_vertex(-10, -10), pixel_vertex(-10, 40), pixel_vertex(40, -10), pixel_vertex(0, 0), t));
  EXPECT_EQ(t.bounds.x0, 0);
  EXPECT_EQ(t.bounds.y0, 0);
  EXPECT_EQ(t.bounds.x1, 16);
  EXPECT_EQ(t.bounds.y1, 16);
}

// Flat colour comes from the provoking vertex, and the back colour is used
// for a back-facing triangle only with two-sided lighting on.
TEST_F(SetupTest, FlatAndTwoSidedColourSelection) {
  state_->raster.shade_model = GL_FLAT;
  WindowVertex p0 = pixel_vertex(0, 0), p1 = pixel_vertex(4, 0), p2 = pixel_vertex(0, 4);  // CW: back
  WindowVertex prov = p2;
  prov.front_color = {0.25f, 0.5f, 0.75f, 1};
  prov.back_color = {1, 0, 0, 1};
  SetupTriangle t;
  ASSERT_TRUE(setup_.setup(p0, p1, p2, prov, t));
  EXPECT_TRUE(t.flat);
  EXPECT_EQ(t.flat_color.x, 0.25f);
  state_->lighting.enabled = true;
  state_->lighting.two_side = true;
  ASSERT_TRUE(setup_.setup(p0, p1, p2, prov, t));
  EXPECT_EQ(t.flat_color.x, 1.0f);
  ASSERT_TRUE(setup_.setup(p0, p2, p1, prov, t));  // front: front colour
  EXPECT_EQ(t.flat_color.x, 0.25f);
}

// Attribute planes: a colour ramp red = device x / 8 over a right triangle;
// at pixel (px, py) the plane gives a0 + dadx px + dady py (the float
// positions carry the +0.5 pixel centre, the plane undoes it):
// red(px) = (px + 0.5 - 0.5) / 8 = px / 8 exactly.
TEST_F(SetupTest, LinearPlaneOnHandValues) {
  WindowVertex a = pixel_vertex(0, 0), b = pixel_vertex(8, 0), c = pixel_vertex(0, 8);
  a.front_color = {0, 0, 0, 1};
  b.front_color = {1, 0, 0, 1};
  c.front_color = {0, 0, 0, 1};
  a.z = 0.0f;
  b.z = 0.5f;
  c.z = 1.0f;
  SetupTriangle t;
  ASSERT_TRUE(setup_.setup(a, b, c, c, t));
  for (int px = 0; px < 8; ++px) {
    const float red = t.color_over_w[0].a0 + t.color_over_w[0].dadx * px;
    EXPECT_FLOAT_EQ(red, px / 8.0f) << px;
  }
  // z = x/16 + y/8: dz/dx = 1/16, dz/dy = 1/8, z(0,0) = 0.
  EXPECT_FLOAT_EQ(t.z.dadx, 1.0f / 16);
  EXPECT_FLOAT_EQ(t.z.dady, 1.0f / 8);
  EXPECT_NEAR(t.z.a0, 0.0f, 1e-7);
}

}  // namespace
}  // namespace gfx::ptest
