// Properties of the 2D scenes: grid alignment, sizes, counts, windings, the
// shapes of the star, the comb and the fill quads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gen_test_util.h"

namespace gfx::gen::testing {
namespace {

bool on_grid(float v) {
  const double scaled = double(v) * 256.0;
  return scaled == std::floor(scaled) && std::fabs(scaled) < double(1 << 24);
}

struct Box {
  float x0, y0, x1, y1;
  float w() const { return x1 - x0; }
  float h() const { return y1 - y0; }
};
Box bbox(const Triangle2D& t) {
  Box b{t.v[0].x, t.v[0].y, t.v[0].x, t.v[0].y};
  for (const Vertex& v : t.v) {
    b.x0 = std::min(b.x0, v.x), b.x1 = std::max(b.x1, v.x);
    b.y0 = std::min(b.y0, v.y), b.y1 = std::max(b.y1, v.y);
  }
  return b;
}

TEST(RandomScene, RequestedCountOnTheGridWithRealSceneSizes) {
  GenOptions o = options("random", 7);
  o.count = 5000;
  o.frames = 2;
  const auto calls = record(o);
  const auto tris = triangles_2d(calls);
  ASSERT_EQ(tris.size(), 10000u);
  EXPECT_EQ(count_of(calls, CallId::glColor3ub), 10000u);  // one colour per triangle
  size_t ccw = 0, cw = 0, small = 0, large = 0, outside = 0;
  for (const auto& t : tris) {
    for (const Vertex& v : t.v) ASSERT_TRUE(on_grid(v.x) && on_grid(v.y)) << v.x << "," << v.y;
    const Box b = bbox(t);
    EXPECT_GE(b.w(), 1.0f);
    EXPECT_LE(b.w(), 256.0f);
    EXPECT_GE(b.h(), 1.0f);
    EXPECT_LE(b.h(), 256.0f);
    const double a = twice_area(t);
    ASSERT_NE(a, 0.0);
    (a > 0 ? ccw : cw)++;
    small += b.w() <= 16 && b.h() <= 16;
    large += b.w() > 128 || b.h() > 128;
    outside += b.x0 < 0 || b.y0 < 0 || b.x1 > 640 || b.y1 > 480;
    EXPECT_FALSE(t.rgb[0] < 48 && t.rgb[1] < 48 && t.rgb[2] < 48);  // visible on black
  }
  // Log-uniform sides: half of each side <= 16 px, so about a quarter of
  // boxes fit 16x16; an eighth of sides exceed 128 px.
  EXPECT_NEAR(double(small) / tris.size(), 0.25, 0.03);
  EXPECT_NEAR(double(large) / tris.size(), 1 - 0.875 * 0.875, 0.03);
  EXPECT_NEAR(double(ccw) / tris.size(), 0.5, 0.03);
  EXPECT_GT(cw, 0u);
  EXPECT_GT(outside, 0u);
}

TEST(RandomScene, FlatShadedOrthoInWindowCoordinates) {
  const auto calls = record(options("random"));
  bool flat = false, ortho = false;
  for (const Call& c : calls) {
    if (c.id == CallId::glShadeModel) flat = c[0].u == 0x1D00;  // GL_FLAT
    if (c.id == CallId::glOrtho)
      ortho = c[0].d == 0 && c[1].d == 640 && c[2].d == 0 && c[3].d == 480 && c[4].d == -1 &&
              c[5].d == 1;
    if (c.id == CallId::glEnable) ADD_FAILURE() << "random enables a capability";
  }
  EXPECT_TRUE(flat);
  EXPECT_TRUE(ortho);
}

TEST(RandomScene, FramesAreDifferentPictures) {
  GenOptions o = options("random");
  o.count = 10;
  o.frames = 2;
  const auto tris = triangles_2d(record(o));
  ASSERT_EQ(tris.size(), 20u);
  EXPECT_NE(std::memcmp(&tris[0], &tris[10], sizeof(Triangle2D)), 0);
}

TEST(TinyScene, TinyTrianglesOnCentresAndEdges) {
  GenOptions o = options("tiny", 3);
  const auto tris = triangles_2d(record(o));
  ASSERT_EQ(tris.size(), 2000u);
  std::map<int, size_t> fractions;  // grid steps within the pixel, x and y
  size_t subpixel = 0;
  for (const auto& t : tris) {
    ASSERT_NE(twice_area(t), 0.0);
    const Box b = bbox(t);
    EXPECT_LE(b.w(), 4.0f);
    EXPECT_LE(b.h(), 4.0f);
    subpixel += b.w() < 1 && b.h() < 1;
    for (const Vertex& v : t.v) {
      ASSERT_TRUE(on_grid(v.x) && on_grid(v.y));
      for (float c : {v.x, v.y}) fractions[int(std::lround(c * 256)) & 255]++;
    }
  }
  const size_t coords = tris.size() * 6;
  EXPECT_GT(fractions[128], coords / 10);  // on pixel centres
  EXPECT_GT(fractions[0], coords / 10);    // on pixel edges
  EXPECT_GT(fractions[127] + fractions[129] + fractions[1] + fractions[255], coords / 10);
  EXPECT_GT(subpixel, tris.size() / 10);
}

TEST(TinyScene, HoldsPiglitDiamondsAroundPixelCentres) {
  // Four triangles sharing one vertex within a grid step of a pixel centre,
  // each sharing an edge with the next.
  const auto tris = triangles_2d(record(options("tiny")));
  size_t diamonds = 0;
  for (size_t i = 0; i + 3 < tris.size(); ++i) {
    const Vertex c = tris[i].v[0];
    bool all = true;
    for (size_t q = 0; q < 4; ++q) {
      const auto& t = tris[i + q];
      all = all && t.v[0].x == c.x && t.v[0].y == c.y && twice_area(t) > 0;
      const auto& n = tris[i + (q + 1) % 4];
      all = all && t.v[2].x == n.v[1].x && t.v[2].y == n.v[1].y;
    }
    const double fx = c.x * 256 - std::floor(c.x) * 256, fy = c.y * 256 - std::floor(c.y) * 256;
    if (all && std::fabs(fx - 128) <= 1 && std::fabs(fy - 128) <= 1) ++diamonds, i += 3;
  }
  EXPECT_GT(diamonds, 50u);
}

TEST(RadialScene, SpokesAroundTheCentreAlternatingWithGaps) {
  GenOptions o = options("radial");
  const auto tris = triangles_2d(record(o));
  ASSERT_EQ(tris.size(), 64u);
  double covered = 0;
  for (const auto& t : tris) {
    EXPECT_EQ(t.v[0].x, 320.0f);
    EXPECT_EQ(t.v[0].y, 240.0f);
    EXPECT_GT(twice_area(t), 0.0);  // counter-clockwise
    for (const Vertex& v : t.v) EXPECT_TRUE(on_grid(v.x) && on_grid(v.y));
    EXPECT_EQ(t.rgb[0] & t.rgb[1] & t.rgb[2], 255);
    const double a0 = std::atan2(t.v[1].y - 240.0, t.v[1].x - 320.0);
    const double a1 = std::atan2(t.v[2].y - 240.0, t.v[2].x - 320.0);
    double span = a1 - a0;
    if (span < 0) span += 2 * M_PI;
    covered += span;
    EXPECT_NEAR(std::hypot(t.v[1].x - 320.0, t.v[1].y - 240.0), 480 * 0.45, 0.01);
  }
  EXPECT_NEAR(covered, M_PI, 1e-3);  // half the disc lit, half dark
}

TEST(RadialScene, TooManySpokesForTheWindowIsRejected) {
  GenOptions o = options("radial");
  o.count = radial_max_spokes(640, 480) + 1;
  EXPECT_THROW(validate(o), GenError);
  o.count = radial_max_spokes(640, 480);
  const auto tris = triangles_2d(record(o));
  for (const auto& t : tris) ASSERT_GT(twice_area(t), 0.0);
}

class CombCount : public ::testing::TestWithParam<uint64_t> {};

TEST_P(CombCount, TeethNarrowFromTwoPixelsToSubPixelWithoutTouching) {
  GenOptions o = options("comb");
  o.count = GetParam() ? GetParam() : max_count(o);
  const auto tris = triangles_2d(record(o));
  ASSERT_EQ(tris.size(), *o.count);
  float last_right = -1, last_width = 3;
  std::set<int> phases;  // the apex's position within its pixel
  for (const auto& t : tris) {
    const Box b = bbox(t);
    EXPECT_LE(b.w(), last_width);
    EXPECT_GE(b.x0, last_right + 1);  // at least a pixel apart
    EXPECT_NEAR(b.h(), 480 * 0.8, 1);  // long
    EXPECT_GT(twice_area(t), 0.0);
    for (const Vertex& v : t.v) EXPECT_TRUE(on_grid(v.x) && on_grid(v.y));
    phases.insert(int(std::lround(t.v[2].x * 256)) & 255);
    last_right = b.x1, last_width = b.w();
  }
  EXPECT_EQ(bbox(tris.front()).w(), 2.0f);
  EXPECT_NEAR(bbox(tris.back()).w(), 2.0 / double(*o.count), 1.0 / 256);  // 1/16 px for 32
  EXPECT_GT(phases.size(), tris.size() * 3 / 4);
}

INSTANTIATE_TEST_SUITE_P(Gen, CombCount, ::testing::Values(32, 1, 0 /* the most */));

TEST(FillScene, FullWindowQuadsInChangingColours) {
  GenOptions o = options("fill");
  o.count = 5;
  const auto calls = record(o);
  std::vector<std::array<uint8_t, 3>> colours;
  std::vector<Vertex> v;
  for (const Call& c : calls) {
    if (c.id == CallId::glBegin) { EXPECT_EQ(c[0].u, 7u); }  // GL_QUADS
    if (c.id == CallId::glColor3ub)
      colours.push_back({uint8_t(c[0].u), uint8_t(c[1].u), uint8_t(c[2].u)});
    if (c.id == CallId::glVertex2f) v.push_back({c[0].f, c[1].f});
  }
  ASSERT_EQ(colours.size(), 5u);
  ASSERT_EQ(v.size(), 20u);
  for (size_t i = 1; i < colours.size(); ++i) EXPECT_NE(colours[i], colours[i - 1]);
  for (size_t q = 0; q < 5; ++q) {
    EXPECT_EQ(v[4 * q].x, 0.0f);
    EXPECT_EQ(v[4 * q].y, 0.0f);
    EXPECT_EQ(v[4 * q + 2].x, 640.0f);
    EXPECT_EQ(v[4 * q + 2].y, 480.0f);
  }
}

}  // namespace
}  // namespace gfx::gen::testing
