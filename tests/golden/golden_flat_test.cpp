// Unlit, aliased primitives against Mesa llvmpipe. Flat-coloured triangles
// and polygons: zero differing pixels over many seeds and window sizes (the
// rules gfxsim implements were measured to be llvmpipe's, MESA_RULES.md).
// Lines and points: exact with float colours, the tolerance stated below
// with byte colours. Tests DISABLED_ here wait for a fix in gfxsim; each
// says what differs.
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

// With colours that are exact floats, lines and points match bit for bit:
// coverage (diamond exit, wide lines, point squares) and smooth colour.
TEST_F(GoldenFlat, LinesAndPointsWithFloatColours) { expect_exact("lines_points_float"); }

// With glColor3ub colours, smooth lines differ by 1 in a few pixels, all
// from the byte-to-float conversion: Mesa computes u / 255.0f, gfxsim
// u * (1.0f / 255.0f), which differ for 191 of the 256 bytes; a pixel whose
// interpolated value sits on a rounding tie then flips (measured: the same
// scenes with the colours sent as glColor3f(u / 255.0f) give 0 differences).
// Measured by gfx_golden_table lines_points: 620 of 929651 pixels (0.067%),
// all off by exactly 1; at most 0.25% in one trace (97x83).
constexpr int kLinesPointsMaxDiff = 1;
constexpr double kLinesPointsMaxFraction = 0.001;  // over the group

TEST_F(GoldenFlat, LinesAndPointsWithinStatedTolerance) {
  const GoldenGroup group = golden_group("lines_points");
  ASSERT_EQ(group.tolerance, Tolerance::LinesPoints);
  const auto outcomes = run_group(renderer_, group);
  for (const auto& o : outcomes) {
    expect_meaningful(o);
    EXPECT_LE(o.result.diff.max_abs_diff, kLinesPointsMaxDiff) << o.label << ": " << o.result.diff.describe();
  }
  const SceneDiff total = total_of(outcomes);
  EXPECT_LT(total.differing_fraction(), kLinesPointsMaxFraction) << total.describe();
  record_figures(group.name, total);
}

// DISABLED until the front end converts unsigned bytes as Mesa does
// (u / 255.0f; model/gl_frontend.cpp and vertex/vertex_fetch.cpp multiply by
// 1.0f / 255.0f). Then it must pass exactly, like the float-colour test.
TEST_F(GoldenFlat, DISABLED_LinesAndPointsExactWithByteColours) {
  const GoldenGroup group = golden_group("lines_points");
  const auto outcomes = run_group(renderer_, group);
  for (const auto& o : outcomes) {
    expect_meaningful(o);
    EXPECT_EQ(o.result.diff.differing_pixels, 0u) << o.label << ": " << o.result.diff.describe();
  }
  record_figures(group.name, total_of(outcomes));
}

// Smooth-shaded unlit polygons of every mode, one draw per glBegin/glEnd:
// MESA_RULES.md says bit exact. DISABLED because of three mismatches found
// by these scenes (each confirmed by patching a scratch copy of gfxsim: with
// all three fixed, both groups give 0 differing pixels):
// - unclipped triangles reach setup as (v1, v2, v0): ClipStage::triangle
//   fans every triangle as (p[i-1], p[i], p[0]), where llvmpipe keeps
//   (v0, v1, v2) for a triangle with no clip bit; the float plane setup is
//   not symmetric, so near-tie pixels differ by 1 (~0.01% of the pixels);
// - GL_QUAD_STRIP in a draw with a clipped vertex: llvmpipe's pipeline path
//   emits (c, a, d) before (a, b, d), gfxsim the other way round, so pixels
//   on a clipped shared diagonal come from the other triangle (up to 207/255
//   off, 11.6% of the pixels of a smooth quad-strip scene);
// - glColor3ub colours as in the lines test above.
TEST_F(GoldenFlat, DISABLED_EveryPolygonModeSmoothWithByteColours) { expect_exact("polygons_smooth"); }
TEST_F(GoldenFlat, DISABLED_EveryPolygonModeSmoothWithFloatColours) { expect_exact("polygons_smooth_float"); }

// Mesa merges consecutive glBegin/glEnd pairs of one mode with no state
// change between them into one draw, and a clipped vertex anywhere in that
// draw makes smooth GL_QUADS split on b-d (MESA_RULES.md sections 5 and 7).
// DISABLED: gfxsim decides per glBegin/glEnd (measured: 58.7% of the pixels
// of such a quads scene differ; with a state change between the batches, 0
// beyond the off-by-one of the test above).
TEST_F(GoldenFlat, DISABLED_SmoothQuadsInMergedDraws) { expect_exact("quads_merged"); }

}  // namespace
}  // namespace gfx::golden::testing
