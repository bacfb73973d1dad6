// Coverage of known shapes, white on black, box filter: every mode's pixel
// values against areas computed by hand (in the comments). `analytic` must
// match to the 8-bit rounding; the sampled modes within what their sample
// count allows (a straight edge through an N x N grid is off by at most
// about 1/N of a pixel; line samples are exact for edges that end on a
// line sample's footprint boundary, as all of these do).
#include <gtest/gtest.h>

#include "aa_test_util.h"

namespace gfx::aa_test {
namespace {

struct Mode {
  const char* name;
  std::string args;
  double pixel_tol;  // per-pixel coverage tolerance
  double area_tol;   // tolerance of the summed coverage of the 16-pixel triangle
  double square_tol = 0;  // of the pixel-aligned square
};

std::vector<Mode> modes() {
  const double lsb = 0.5 / 255 + 1e-9;  // rounding to 8 bits
  return {
      {"analytic", mode_sets("analytic", 1), lsb, 0.1},
      {"ssaa256_ordered", mode_sets("ssaa", 256), 1.0 / 16 + lsb, 0.5},
      {"ssaa256_rotated", mode_sets("ssaa", 256, {"raster.aa_pattern=rotated"}), 1.0 / 16 + lsb, 0.5},
      {"ssaa16_ordered", mode_sets("ssaa", 16), 1.0 / 4 + lsb, 1.0},
      // The standard 16-sample pattern has samples at -8/16, on the pixel's
      // left and top borders: a pixel-aligned edge there is off by 1/16.
      {"msaa16", mode_sets("msaa", 16), 1.0 / 4 + lsb, 1.0, 1.0 / 16 + lsb},
      {"line", mode_sets("line", 1), 0.02, 0.5},
  };
}

class Coverage : public ::testing::TestWithParam<Mode> {
 protected:
  Image draw(const std::vector<std::vector<double>>& polys, int w, int h, const std::string& tag) {
    const fs::path trace = dir_ / (tag + ".gtr");
    write_file(trace, white_polygons_trace(w, h, polys));
    return render(trace, GetParam().args, dir_, tag);
  }
  TempDir dir_{"aa_cov"};
};

// The half-plane x < 4.25 (a quad far beyond the 8x8 window on the other
// sides): columns 0-3 fully covered, column 4 a quarter, the rest empty.
TEST_P(Coverage, VerticalHalfPlane) {
  const Image im = draw({{-100, -100, 4.25, -100, 4.25, 100, -100, 100}}, 8, 8, "vhalf");
  ASSERT_EQ(im.width, 8u);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_NEAR(coverage_at(im, x, y), 1.0, GetParam().pixel_tol) << x << "," << y;
    EXPECT_NEAR(coverage_at(im, 4, y), 0.25, GetParam().pixel_tol) << "4," << y;
    for (int x = 5; x < 8; ++x) EXPECT_NEAR(coverage_at(im, x, y), 0.0, GetParam().pixel_tol) << x << "," << y;
  }
}

// The half-plane below y = x/2 + 1. Pixel (0, 1) = [0,1]x[1,2]: the line
// rises from 1 to 1.5, covered area = mean of (y_line - 1) = 0.25; pixel
// (1, 1): line from 1.5 to 2, area 0.75; pixel (2, 2): 2 to 2.5, 0.25;
// (3, 2): 2.5 to 3, 0.75; pixel (0, 0) full, (0, 2) empty.
TEST_P(Coverage, SlopedHalfPlane) {
  const Image im = draw({{-100, -100, 100, -100, 100, 51, -100, -49}}, 8, 8, "shalf");
  ASSERT_EQ(im.width, 8u);
  const double tol = GetParam().pixel_tol;
  EXPECT_NEAR(coverage_at(im, 0, 1), 0.25, tol);
  EXPECT_NEAR(coverage_at(im, 1, 1), 0.75, tol);
  EXPECT_NEAR(coverage_at(im, 2, 2), 0.25, tol);
  EXPECT_NEAR(coverage_at(im, 3, 2), 0.75, tol);
  EXPECT_NEAR(coverage_at(im, 0, 0), 1.0, tol);
  EXPECT_NEAR(coverage_at(im, 0, 2), 0.0, tol);
}

// A pixel-aligned square [2,6) x [3,7): exactly 1 inside, 0 outside, in
// every mode but msaa 16 (no other sample position and no line-sample
// footprint straddles a pixel boundary).
TEST_P(Coverage, PixelAlignedSquare) {
  const Image im = draw({{2, 3, 6, 3, 6, 7, 2, 7}}, 8, 8, "square");
  ASSERT_EQ(im.width, 8u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool in = x >= 2 && x < 6 && y >= 3 && y < 7;
      EXPECT_NEAR(coverage_at(im, x, y), in ? 1.0 : 0.0, GetParam().square_tol) << x << "," << y;
    }
}

// Triangle A(0.5, 0.5) B(6.5, 2.5) C(2.5, 6.5): area |AB x AC| / 2 =
// (6*6 - 2*2) / 2 = 16. Pixel (3, 3) lies inside (x + y <= 8 < 9 = BC);
// BC (x + y = 9) halves pixel (4, 4); pixel (0, 0) holds the corner A with
// AB (slope 1/3) and AC (slope 3) leaving it at (1, 2/3) and (2/3, 1): the
// quadrilateral A, (1, 2/3), (1, 1), (2/3, 1) of area 1/6.
TEST_P(Coverage, TriangleOfKnownArea) {
  const Image im = draw({{0.5, 0.5, 6.5, 2.5, 2.5, 6.5}}, 8, 8, "tri");
  ASSERT_EQ(im.width, 8u);
  EXPECT_NEAR(total_coverage(im), 16.0, GetParam().area_tol);
  EXPECT_NEAR(coverage_at(im, 3, 3), 1.0, GetParam().pixel_tol);
  if (std::string(GetParam().name) == "analytic") {
    EXPECT_NEAR(coverage_at(im, 4, 4), 0.5, GetParam().pixel_tol);
    EXPECT_NEAR(coverage_at(im, 0, 0), 1.0 / 6, GetParam().pixel_tol);
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, Coverage, ::testing::ValuesIn(modes()),
                         [](const ::testing::TestParamInfo<Mode>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace gfx::aa_test
