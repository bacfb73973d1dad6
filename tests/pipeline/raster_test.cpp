// RasterCore: the 64 -> 16 -> 4 tile descent with trivial accept/reject
// gives exactly the coverage of evaluating every edge function at every
// pixel, for thousands of random triangles of every size (sub-pixel to
// larger than a 64x64 tile), across tile borders, in draw rectangles at
// negative and odd offsets; it never emits a pixel outside the bounds or
// twice, and its counters agree with what it emitted.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "pipeline_test_util.h"

namespace gfx::ptest {
namespace {

// Hits of one primitive on a grid over `area`, and a brute-force reference
// that ignores the set-up bounds (so bounds that cut coverage are caught).
struct Grid {
  PixelRect area;
  std::vector<uint8_t> n;
  explicit Grid(const PixelRect& a) : area(a), n(static_cast<size_t>(a.x1 - a.x0) * (a.y1 - a.y0), 0) {}
  bool contains(int x, int y) const { return x >= area.x0 && x < area.x1 && y >= area.y0 && y < area.y1; }
  uint8_t& at(int x, int y) { return n[static_cast<size_t>(y - area.y0) * (area.x1 - area.x0) + (x - area.x0)]; }
};

struct Outcome {
  uint64_t emitted_blocks = 0, emitted_pixels = 0;
  int outside_area = 0, outside_bounds = 0, doubles = 0, misaligned = 0;
};

Outcome rasterize_into(const SetupTriangle& t, RasterCore& r, Grid& g) {
  Outcome o;
  r.rasterize(t, [&](int x, int y, CoverageMask m) {
    ++o.emitted_blocks;
    if ((x & 3) != 0 || (y & 3) != 0) ++o.misaligned;
    for (int k = 0; k < 16; ++k) {
      if (!(m & (1u << k))) continue;
      const int px = x + (k & 3), py = y + (k >> 2);
      ++o.emitted_pixels;
      if (px < t.bounds.x0 || px >= t.bounds.x1 || py < t.bounds.y0 || py >= t.bounds.y1) ++o.outside_bounds;
      if (!g.contains(px, py)) {
        ++o.outside_area;
        continue;
      }
      if (++g.at(px, py) > 1) ++o.doubles;
    }
  });
  return o;
}

// Every pixel of `draw` within the primitive's vertex bounding box (+2 px):
// inside iff every edge function is >= 0 (points: the bounds are the square).
Grid brute_force(const SetupTriangle& t, const PixelRect& draw, const PixelRect& vbox) {
  const PixelRect a{std::max(draw.x0, vbox.x0 - 2), std::max(draw.y0, vbox.y0 - 2), std::min(draw.x1, vbox.x1 + 2),
                    std::min(draw.y1, vbox.y1 + 2)};
  Grid g(a.empty() ? PixelRect{0, 0, 0, 0} : a);
  if (a.empty()) return g;
  for (int y = a.y0; y < a.y1; ++y)
    for (int x = a.x0; x < a.x1; ++x) {
      bool in = true;
      if (t.num_edges == 0) in = x >= t.bounds.x0 && x < t.bounds.x1 && y >= t.bounds.y0 && y < t.bounds.y1;
      for (int k = 0; k < t.num_edges && in; ++k) in = t.edge[k].at(x, y) >= 0;
      g.at(x, y) = in;
    }
  return g;
}

PixelRect vertex_box(std::initializer_list<WindowVertex> vs) {
  int64_t x0 = INT64_MAX, y0 = INT64_MAX, x1 = INT64_MIN, y1 = INT64_MIN;
  for (const auto& v : vs) {
    x0 = std::min(x0, v.fx >> 8);
    y0 = std::min(y0, v.fy >> 8);
    x1 = std::max(x1, (v.fx >> 8) + 1);
    y1 = std::max(y1, (v.fy >> 8) + 1);
  }
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1), static_cast<int>(y1)};
}

class RasterVsBruteForce : public ::testing::Test {
 protected:
  // Rasterizes `t` and compares with the brute force over the same area;
  // returns the covered pixel count.
  uint64_t check(const SetupTriangle& t, const PixelRect& draw, const PixelRect& vbox, const std::string& what) {
    const RasterStats before = raster_.stats();
    Grid ref = brute_force(t, draw, vbox);
    Grid got(ref.area);
    const Outcome o = rasterize_into(t, raster_, got);
    const RasterStats& after = raster_.stats();
    EXPECT_EQ(o.misaligned, 0) << what;
    EXPECT_EQ(o.outside_bounds, 0) << what;
    EXPECT_EQ(o.outside_area, 0) << what;
    EXPECT_EQ(o.doubles, 0) << what;
    EXPECT_EQ(after.fragments - before.fragments, o.emitted_pixels) << what;
    EXPECT_EQ(after.blocks4 - before.blocks4, o.emitted_blocks) << what;
    uint64_t diff = 0, covered = 0;
    for (size_t i = 0; i < ref.n.size(); ++i) {
      diff += ref.n[i] != got.n[i];
      covered += ref.n[i];
    }
    EXPECT_EQ(diff, 0u) << what;
    if (diff != 0) ++failures_;
    return covered;
  }
  RasterCore raster_;
  int failures_ = 0;
};

std::string describe(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, const PixelRect& r) {
  std::ostringstream s;
  s << "fixed (" << a.fx << "," << a.fy << ") (" << b.fx << "," << b.fy << ") (" << c.fx << "," << c.fy
    << ") rect [" << r.x0 << "," << r.x1 << ")x[" << r.y0 << "," << r.y1 << ")";
  return s.str();
}

// 8000 random triangles (about half land in the rectangle): sizes log-uniform from 1/8 px to 400 px, anywhere
// in (and partly outside) a draw rectangle whose origin is at a random
// negative or odd offset, both fill conventions.
TEST_F(RasterVsBruteForce, RandomTriangles) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto state = default_state();
  SetupCore setup;
  uint64_t drawn = 0, pixels = 0, big = 0;
  for (int i = 0; i < 8000 && failures_ < 5; ++i) {
    const int ox = static_cast<int>(unit(rng) * 600) - 300, oy = static_cast<int>(unit(rng) * 600) - 300;
    const int w = 1 + static_cast<int>(unit(rng) * 300), h = 1 + static_cast<int>(unit(rng) * 300);
    const PixelRect draw{ox, oy, ox + w, oy + h};
    setup.set_state(*state, draw);
    setup.set_fill_convention(i % 2 ? FillConvention::TopLeft : FillConvention::BottomLeft);
    const double size = 0.125 * std::pow(3200.0, unit(rng));
    const double cx = ox - 20 + unit(rng) * (w + 40), cy = oy - 20 + unit(rng) * (h + 40);
    const auto vtx = [&] {
      const double a = unit(rng) * 2 * M_PI, r = size * (0.3 + 0.7 * unit(rng));
      return fixed_vertex(std::llround((cx + r * std::cos(a)) * 256), std::llround((cy + r * std::sin(a)) * 256));
    };
    const WindowVertex a = vtx(), b = vtx(), c = vtx();
    SetupTriangle t;
    if (!setup.setup(a, b, c, c, t)) continue;
    ++drawn;
    big += (t.bounds.x1 - t.bounds.x0) > 64 || (t.bounds.y1 - t.bounds.y0) > 64;
    pixels += check(t, draw, vertex_box({a, b, c}), describe(a, b, c, draw));
  }
  EXPECT_GT(drawn, 3500u);
  EXPECT_GT(big, 200u);  // many span more than a tile
  EXPECT_GT(pixels, 1000000u);
  RecordProperty("triangles", static_cast<int>(drawn));
}

// Axis-aligned and tile-aligned edges: every sample of a tile border lies
// exactly on an edge, where trivial accept/reject must agree with the rule.
TEST_F(RasterVsBruteForce, EdgesOnTileBorders) {
  const auto state = default_state();
  SetupCore setup;
  const PixelRect draw{-130, -130, 200, 200};
  setup.set_state(*state, draw);
  const int coords[] = {-129, -128, -65, -64, -63, -1, 0, 1, 15, 16, 17, 63, 64, 65, 127, 128, 129};
  int n = 0;
  for (FillConvention f : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    setup.set_fill_convention(f);
    for (int x0 : coords)
      for (int x1 : coords)
        for (int y0 : {-64, 0, 16, 63}) {
          if (x1 <= x0) continue;
          // Right triangles with legs on tile borders, in both windings.
          const int y1 = y0 + (x1 - x0);
          const WindowVertex a = pixel_vertex(x0, y0), b = pixel_vertex(x1, y0), c = pixel_vertex(x0, y1),
                             d = pixel_vertex(x1, y1);
          SetupTriangle t;
          for (const auto& tri : {std::array<WindowVertex, 3>{a, b, c}, std::array<WindowVertex, 3>{a, c, b},
                                  std::array<WindowVertex, 3>{b, d, c}, std::array<WindowVertex, 3>{d, b, c}}) {
            if (!setup.setup(tri[0], tri[1], tri[2], tri[2], t)) continue;
            check(t, draw, vertex_box({tri[0], tri[1], tri[2]}), describe(tri[0], tri[1], tri[2], draw));
            ++n;
          }
        }
  }
  EXPECT_GT(n, 1000);
}

// Lines (4-edge parallelograms) and points (no edges: the bounds are the
// coverage) go through the same traversal.
TEST_F(RasterVsBruteForce, RandomLinesAndPoints) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto state = default_state();
  SetupCore setup;
  const PixelRect rect{-37, -101, 203, 151};
  setup.set_state(*state, rect);
  int lines = 0, points = 0;
  for (int i = 0; i < 1500; ++i) {
    const auto at = [&] {
      WindowVertex v = fixed_vertex(0, 0);
      v.x = static_cast<float>(-60 + unit(rng) * 300);
      v.y = static_cast<float>(-120 + unit(rng) * 300);
      v.fx = std::llround((v.x - 0.5) * 256);
      v.fy = std::llround((v.y - 0.5) * 256);
      return v;
    };
    const WindowVertex a = at(), b = at();
    const float width = static_cast<float>(1 + std::floor(unit(rng) * 8) * 0.5);
    SetupTriangle t;
    if (setup.setup_line(a, b, width, rect, t)) {
      const int pad = static_cast<int>(width) + 2;
      PixelRect box = vertex_box({a, b});
      box = {box.x0 - pad, box.y0 - pad, box.x1 + pad, box.y1 + pad};
      check(t, rect, box, "line");
      ++lines;
    }
    if (setup.setup_point(a, width * 3, rect, t)) {
      const int pad = static_cast<int>(width * 3) + 2;
      PixelRect box = vertex_box({a});
      box = {box.x0 - pad, box.y0 - pad, box.x1 + pad, box.y1 + pad};
      EXPECT_EQ(check(t, rect, box, "point"),
                static_cast<uint64_t>(t.bounds.x1 - t.bounds.x0) * (t.bounds.y1 - t.bounds.y0));
      ++points;
    }
  }
  EXPECT_GT(lines, 1000);
  EXPECT_GT(points, 1000);
}

// An empty tile costs nothing: a thin diagonal sliver across a 1024 x 1024
// rectangle visits far fewer 16x16 blocks than its bounding box holds.
TEST_F(RasterVsBruteForce, EmptyBlocksAreSkipped) {
  const auto state = default_state();
  SetupCore setup;
  const PixelRect draw{0, 0, 1024, 1024};
  setup.set_state(*state, draw);
  SetupTriangle t;
  ASSERT_TRUE(setup.setup(pixel_vertex(0, 0), pixel_vertex(1023, 1020), pixel_vertex(1020, 1023), pixel_vertex(0, 0), t));
  const uint64_t covered = check(t, draw, vertex_box({pixel_vertex(0, 0), pixel_vertex(1023, 1023)}), "sliver");
  EXPECT_GT(covered, 1000u);
  // The bounding box holds 64 * 64 = 4096 blocks of 16x16; the sliver
  // touches about 3 per diagonal step of 16 px: well under 400.
  EXPECT_LT(raster_.stats().blocks16, 400u);
  EXPECT_EQ(raster_.stats().tiles64, 256u);  // every tile of the box is classified
}

}  // namespace
}  // namespace gfx::ptest
