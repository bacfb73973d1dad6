// Unlit, aliased primitives against Mesa llvmpipe: zero differing pixels,
// flat and smooth, triangles, every polygon mode, lines and points, over many
// seeds and window sizes (the rules gfxsim implements were measured to be
// llvmpipe's, MESA_RULES.md). A test DISABLED_ here waits for a fix in
// gfxsim and says what differs.
#include "golden_test_util.h"

namespace gfx::golden::testing {
namespace {

class GoldenFlat : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = skip_reason(renderer_); !why.empty()) GTEST_SKIP() << why;
  }

  // Every trace of the group must match llvmpipe bit for bit.
  void expect_exact(const std::string& name) {
    const GoldenGroup group = golden_group(name);
    ASSERT_EQ(group.tolerance, Tolerance::Exact);
    const auto outcomes = run_group(renderer_, group);
    for (const auto& o : outcomes) {
      expect_meaningful(o);
      EXPECT_EQ(o.result.diff.differing_pixels, 0u) << o.label << ": " << o.result.diff.describe();
    }
    record_figures(name, total_of(outcomes));
  }

  ref::ReferenceRenderer renderer_;
};

TEST_F(GoldenFlat, RandomTrianglesFortySeeds320x240) { expect_exact("random_320x240"); }
TEST_F(GoldenFlat, RandomTrianglesLargeAndOddWindowSizes) { expect_exact("random_sizes"); }
TEST_F(GoldenFlat, TinyTrianglesAroundPixelCentres) { expect_exact("tiny"); }
TEST_F(GoldenFlat, RadialStar) { expect_exact("radial"); }
TEST_F(GoldenFlat, Comb) { expect_exact("comb"); }
TEST_F(GoldenFlat, FullWindowQuads) { expect_exact("fill"); }
TEST_F(GoldenFlat, EveryPolygonModeFlatShaded) { expect_exact("polygons_flat"); }

// Lines and points: coverage (diamond exit, wide lines, point squares) and
// smooth colour, bit for bit; once with glColor3ub colours (the byte-to-float
// conversion u / 255.0f is part of it), once with exact float colours.
TEST_F(GoldenFlat, LinesAndPoints) { expect_exact("lines_points"); }
TEST_F(GoldenFlat, LinesAndPointsWithFloatColours) { expect_exact("lines_points_float"); }

// Smooth-shaded unlit polygons of every mode, one draw per glBegin/glEnd:
// the vertex order of each triangle reaches the float plane setup as in
// llvmpipe (untouched triangles keep (v0, v1, v2), clipped quad strips come
// in the draw pipeline's order), so near-tie pixels round alike.
TEST_F(GoldenFlat, EveryPolygonModeSmooth) { expect_exact("polygons_smooth"); }
TEST_F(GoldenFlat, EveryPolygonModeSmoothWithFloatColours) { expect_exact("polygons_smooth_float"); }

// Mesa merges consecutive glBegin/glEnd pairs of one mode with no state
// change between them into one draw, and a clipped vertex anywhere in that
// draw makes smooth GL_QUADS split on b-d (MESA_RULES.md sections 5 and 7).
// The same goes for the draw-pipeline order of quad strips. DISABLED: gfxsim
// decides per glBegin/glEnd (measured, gfx_golden_table quads_merged: 3.99%
// of the pixels differ, up to 245/255; the same modes with a state change
// between the batches, as in the polygon tests above: 0).
TEST_F(GoldenFlat, DISABLED_SmoothQuadsInMergedDraws) { expect_exact("quads_merged"); }

}  // namespace
}  // namespace gfx::golden::testing
