// The triangle algorithms of raster.algorithm on hand-computed triangles
// (exact pixel sets, fill-convention ties, slivers, one-pixel and empty
// triangles, the small table's box boundary and fallback) and on random
// triangles against the brute force, for several table shapes; the
// table's memory against its formula.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster_alg_util.h"

namespace gfx::rtest {
namespace {

std::string name(RasterAlgorithm a) { return raster_algorithm_name(a); }

class EveryAlgorithm : public ::testing::TestWithParam<RasterAlgorithm> {
 protected:
  // The pixels of triangle (a, b, c) in both windings, which must agree.
  std::vector<Pixel> cover(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                           FillConvention fill = FillConvention::BottomLeft) {
    PrimitiveSetup setup({-64, -64, 64, 64}, fill);
    RasterEngine e = engine(GetParam(), fill);
    SetupTriangle t;
    std::vector<Pixel> first;
    for (int winding = 0; winding < 2; ++winding) {
      const bool drawn = winding == 0 ? setup.triangle(a, b, c, t) : setup.triangle(a, c, b, t);
      if (!drawn) return {};
      const Emitted out = emitted(e, t);
      EXPECT_TRUE(out.clean()) << "misaligned " << out.misaligned << " empty " << out.empty << " outside "
                               << out.outside_bounds << " doubles " << out.doubles;
      if (winding == 0) first = out.pixels;
      else EXPECT_EQ(out.pixels, first) << "the winding changed the coverage";
    }
    return first;
  }
};

// Legs on pixel samples: x = 0 (interior at larger x) owns its samples, the
// hypotenuse x + y = 4 does not; the top edge y = 0 (interior below on
// screen) belongs to the triangle only under top_left.
TEST_P(EveryAlgorithm, RightTriangleOnSamples) {
  const auto a = pixel_vertex(0, 0), b = pixel_vertex(4, 0), c = pixel_vertex(0, 4);
  EXPECT_EQ(cover(a, b, c, FillConvention::BottomLeft), picture({"....", "###.", "##..", "#...", "...."}));
  EXPECT_EQ(cover(a, b, c, FillConvention::TopLeft), picture({"####", "###.", "##..", "#...", "...."}));
}

// Two triangles sharing the diagonal of an 8x8 square cover each pixel of
// the square once: columns 0..7 (left edge owned, right not) and rows 1..8
// under bottom_left (the bottom edge owned), 0..7 under top_left.
TEST_P(EveryAlgorithm, SharedDiagonalIsWatertight) {
  for (FillConvention fill : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    const auto p00 = pixel_vertex(0, 0), p80 = pixel_vertex(8, 0), p88 = pixel_vertex(8, 8), p08 = pixel_vertex(0, 8);
    std::vector<Pixel> all = cover(p00, p80, p88, fill);
    const std::vector<Pixel> lower = cover(p00, p88, p08, fill);
    all.insert(all.end(), lower.begin(), lower.end());
    std::sort(all.begin(), all.end());
    EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "a pixel of the diagonal drawn twice";
    std::vector<Pixel> square;
    const int y0 = fill == FillConvention::BottomLeft ? 1 : 0;
    for (int y = y0; y < y0 + 8; ++y)
      for (int x = 0; x < 8; ++x) square.push_back({x, y});
    EXPECT_EQ(all, square);
  }
}

// One row of samples: a sliver from (0, -1/2) and (0, 1/2) to (n, 0) covers
// pixels 0 .. n-1 of row 0 (its tip, on two unowned edges, is out).
TEST_P(EveryAlgorithm, HorizontalSlivers) {
  for (int n : {7, 12}) {  // inside an 8x8 table box, and wider than it
    const auto got = cover(fixed_vertex(0, -128), fixed_vertex(n * 256, 0), fixed_vertex(0, 128));
    std::vector<Pixel> row;
    for (int x = 0; x < n; ++x) row.push_back({x, 0});
    EXPECT_EQ(got, row) << n;
  }
}

// One column: from (-1/2, 0) and (1/2, 0) down to (0, 6): rows 1..5, and
// row 0 (on the horizontal edge) under top_left only.
TEST_P(EveryAlgorithm, VerticalSliver) {
  const auto a = fixed_vertex(-128, 0), b = fixed_vertex(128, 0), c = pixel_vertex(0, 6);
  EXPECT_EQ(cover(a, b, c, FillConvention::BottomLeft), picture({".", "#", "#", "#", "#", "#", "."}));
  EXPECT_EQ(cover(a, b, c, FillConvention::TopLeft), picture({"#", "#", "#", "#", "#", "#", "."}));
}

// A sliver between the samples, whose bounding box holds two of them.
TEST_P(EveryAlgorithm, SliverBetweenSamplesCoversNothing) {
  PrimitiveSetup setup({-64, -64, 64, 64});
  SetupTriangle t;
  ASSERT_TRUE(setup.triangle(fixed_vertex(1000, 1040), fixed_vertex(1020, 1040), fixed_vertex(1300, 1340), t));
  ASSERT_FALSE(t.bounds.empty());
  RasterEngine e = engine(GetParam());
  const Emitted out = emitted(e, t);
  EXPECT_TRUE(out.pixels.empty());
  EXPECT_EQ(out.blocks, 0u) << "an empty block was emitted";
}

// A triangle of 1/2 pixel around the sample of pixel (5, 5) covers it alone.
TEST_P(EveryAlgorithm, OnePixelTriangle) {
  EXPECT_EQ(cover(fixed_vertex(1280 - 64, 1280 - 64), fixed_vertex(1280 + 64, 1280 - 64), fixed_vertex(1280, 1280 + 64)),
            (std::vector<Pixel>{{5, 5}}));
}

// Draw rectangles cut the coverage (viewport, scissor): triangles across
// the border of a rectangle at an odd negative origin.
TEST_P(EveryAlgorithm, ClippedToTheDrawRectangle) {
  PrimitiveSetup setup({-3, -5, 2, 3});
  RasterEngine e = engine(GetParam());
  SetupTriangle t;
  int n = 0;
  for (int dx = -10; dx <= 4; dx += 2)
    for (int dy = -10; dy <= 4; dy += 3) {
      if (!setup.triangle(fixed_vertex(dx * 256 + 37, dy * 256 - 11), fixed_vertex(dx * 256 + 1900, dy * 256 + 300),
                          fixed_vertex(dx * 256 + 500, dy * 256 + 1700), t))
        continue;
      ++n;
      const Emitted out = emitted(e, t);
      EXPECT_TRUE(out.clean());
      EXPECT_EQ(out.pixels, brute_force(t)) << dx << "," << dy;
    }
  EXPECT_GT(n, 20);
}

// At the guard band's edge (|window x|, |y| up to 2^21 pixels, setup_core.h)
// the edge values reach 2^61: the steppers of edge_equation and edge_walk
// must not overflow, and the coverage inside a small draw rectangle is
// still the brute force's.
TEST_P(EveryAlgorithm, VerticesAtTheGuardBand) {
  const int64_t far = (int64_t{1} << 21) * 256 - 1;
  PrimitiveSetup setup({-40, -30, 50, 60});
  RasterEngine e = engine(GetParam());
  const WindowVertex corners[] = {fixed_vertex(-far, -far), fixed_vertex(far, -far), fixed_vertex(far, far),
                                  fixed_vertex(-far, far), fixed_vertex(0, -far), fixed_vertex(far, 3 * 256 + 17)};
  int n = 0;
  for (const auto& a : corners)
    for (const auto& b : corners)
      for (const auto& c : corners) {
        SetupTriangle t;
        if (!setup.triangle(a, b, c, t)) continue;
        ++n;
        const Emitted out = emitted(e, t);
        EXPECT_TRUE(out.clean());
        EXPECT_EQ(out.pixels, brute_force(t)) << "(" << a.fx << "," << a.fy << ") (" << b.fx << "," << b.fy << ") ("
                                              << c.fx << "," << c.fy << ")";
      }
  EXPECT_GT(n, 50);
}

INSTANTIATE_TEST_SUITE_P(Raster, EveryAlgorithm, ::testing::ValuesIn(kTriangleAlgorithms),
                         [](const auto& info) { return name(info.param); });

// ---- random triangles against the brute force ----

struct Shape {
  SmallTableShape table;
  const char* label;
};

class RandomTriangles : public ::testing::TestWithParam<Shape> {};

// Triangles from 1/8 to 100 px (log-uniform, most of them small, as in real
// traces), on and off the 1/256 grid's pixel samples, both fill
// conventions: every algorithm equals the brute force, pixel for pixel.
TEST_P(RandomTriangles, EveryAlgorithmEqualsTheBruteForce) {
  const SmallTableShape shape = GetParam().table;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const PixelRect draw{-21, -13, 90, 77};
  int drawn = 0, failures = 0;
  uint64_t table_hits = 0, fallbacks = 0;
  for (FillConvention fill : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    PrimitiveSetup setup(draw, fill);
    std::vector<RasterEngine> engines;
    for (RasterAlgorithm a : kTriangleAlgorithms) engines.push_back(engine(a, fill, shape));
    for (int i = 0; i < 2500 && failures < 5; ++i) {
      const double size = 0.125 * std::pow(800.0, unit(rng) * unit(rng));
      const double cx = draw.x0 - 5 + unit(rng) * 120, cy = draw.y0 - 5 + unit(rng) * 100;
      const bool on_samples = i % 5 == 0;
      const auto vtx = [&] {
        const double ang = unit(rng) * 2 * M_PI, r = size * (0.2 + 0.8 * unit(rng));
        const double x = cx + r * std::cos(ang), y = cy + r * std::sin(ang);
        return on_samples ? pixel_vertex(std::llround(x), std::llround(y))
                          : fixed_vertex(std::llround(x * 256), std::llround(y * 256));
      };
      SetupTriangle t;
      if (!setup.triangle(vtx(), vtx(), vtx(), t)) continue;
      ++drawn;
      const std::vector<Pixel> ref = brute_force(t);
      for (size_t k = 0; k < engines.size(); ++k) {
        const Emitted out = emitted(engines[k], t);
        const bool ok = out.clean() && out.pixels == ref;
        EXPECT_TRUE(ok) << name(kTriangleAlgorithms[k]) << " triangle " << i << " bounds [" << t.bounds.x0 << ","
                        << t.bounds.x1 << ")x[" << t.bounds.y0 << "," << t.bounds.y1 << ") pixels " << out.pixels.size()
                        << " vs " << ref.size();
        failures += !ok;
      }
    }
    const SmallTableStats& s = engines[3].work().small_table;
    table_hits += s.lookups;
    fallbacks += s.fallbacks;
  }
  EXPECT_GT(drawn, 1200);  // most tiny ones miss every sample and die at setup
  // The sizes span the box: both paths of the small table are exercised.
  EXPECT_GT(table_hits, 200u);
  EXPECT_GT(fallbacks, 200u);
}

INSTANTIATE_TEST_SUITE_P(
    Raster, RandomTriangles,
    ::testing::Values(Shape{{8, 8, 1, false}, "box8x8_bits1_edge"}, Shape{{8, 8, 0, true}, "box8x8_bits0_triangle"},
                      Shape{{4, 4, 2, false}, "box4x4_bits2_edge"}, Shape{{3, 5, 1, false}, "box3x5_bits1_edge"},
                      Shape{{1, 1, 0, false}, "box1x1_bits0_edge"}),
    [](const auto& info) { return std::string(info.param.label); });

// ---- the small table ----

SetupTriangle set_up(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
  PrimitiveSetup setup({-64, -64, 64, 64});
  SetupTriangle t;
  EXPECT_TRUE(setup.triangle(a, b, c, t));
  return t;
}

// The box holds a triangle when the pixel samples inside its vertices'
// extent span at most w columns and h rows, whatever its size in 1/256.
TEST(SmallTable, FitsTheBoxByItsSamples) {
  RasterEngine e = engine(RasterAlgorithm::SmallTable);  // 8 x 8
  uint64_t fallback_pixels = 0;
  const auto fits = [&](const SetupTriangle& t) {
    const uint64_t before = e.work().small_table.lookups;
    const Emitted out = emitted(e, t);
    EXPECT_EQ(out.pixels, brute_force(t));
    const bool hit = e.work().small_table.lookups > before;
    if (!hit) fallback_pixels += out.pixels.size();
    return hit;
  };
  // Samples 0..7 in both axes: fits.
  EXPECT_TRUE(fits(set_up(pixel_vertex(0, 0), pixel_vertex(7, 0), pixel_vertex(0, 7))));
  // 0..8: nine columns or rows, falls back.
  EXPECT_FALSE(fits(set_up(pixel_vertex(0, 0), pixel_vertex(8, 0), pixel_vertex(0, 7))));
  EXPECT_FALSE(fits(set_up(pixel_vertex(0, 0), pixel_vertex(7, 0), pixel_vertex(0, 8))));
  // 8.4 pixels wide but only the samples 1..8 inside: fits.
  EXPECT_TRUE(fits(set_up(fixed_vertex(128, 128), fixed_vertex(8 * 256 + 100, 128), fixed_vertex(128, 8 * 256 + 100))));
  // Negative coordinates: samples -7..-1.
  EXPECT_TRUE(fits(set_up(fixed_vertex(-8 * 256 + 1, -8 * 256 + 1), fixed_vertex(-1, -8 * 256 + 1),
                          fixed_vertex(-8 * 256 + 1, -1))));
  const SmallTableStats& s = e.work().small_table;
  EXPECT_EQ(s.lookups, 3u);
  EXPECT_EQ(s.fallbacks, 2u);
  EXPECT_GT(fallback_pixels, 0u);
  EXPECT_EQ(e.work().tiled.fragments, fallback_pixels) << "the fallbacks, and only they, were walked tiled";
}

// Each table-resolved triangle reads three edge entries (edge layout) or
// one (triangle layout), each 2 masks of w*h bits rounded up to bytes.
TEST(SmallTable, ReadsAndFixUpsAreCounted) {
  for (const bool per_triangle : {false, true}) {
    RasterEngine e = engine(RasterAlgorithm::SmallTable, FillConvention::BottomLeft, {8, 8, 1, per_triangle});
    uint64_t fragments = 0;
    for (int i = 0; i < 5; ++i)
      fragments += emitted(e, set_up(fixed_vertex(i * 77, 5), fixed_vertex(1500, i * 50), fixed_vertex(300, 1700)))
                       .pixels.size();
    const SmallTableStats& s = e.work().small_table;
    EXPECT_EQ(s.lookups, 5u);
    EXPECT_EQ(s.fallbacks, 0u);
    EXPECT_EQ(s.reads, per_triangle ? 5u : 15u);
    EXPECT_EQ(s.bytes_read, s.reads * 16u);
    EXPECT_EQ(s.out.fragments, fragments);
    EXPECT_GE(s.lookups, s.exact);
    // Vertices off the cell grid leave the pixels near edges to the fix-up.
    EXPECT_GT(s.fixup_blocks, 0u);
    EXPECT_GT(s.uncertain_pixels, 0u);
    EXPECT_EQ(e.stats().fragments, fragments);
  }
}

// With 1/4-pixel cells and no sample near an edge, the table alone
// resolves the triangle.
TEST(SmallTable, SomeTrianglesNeedNoFixUp) {
  RasterEngine e = engine(RasterAlgorithm::SmallTable, FillConvention::BottomLeft, {8, 8, 2, false});
  // (1/2, 1/2), (7, 1/2), (1/2, 7): the samples (x, y), x, y >= 1, x + y <= 7
  // are 1/2 pixel inside the hypotenuse x + y = 7.5, the others 1/2 outside,
  // farther than a 1/4-pixel cell can move an edge.
  const Emitted out = emitted(e, set_up(fixed_vertex(128, 128), fixed_vertex(7 * 256, 128), fixed_vertex(128, 7 * 256)));
  const SmallTableStats& s = e.work().small_table;
  EXPECT_EQ(s.lookups, 1u);
  EXPECT_EQ(s.exact, 1u) << "uncertain pixels " << s.uncertain_pixels;
  EXPECT_EQ(s.fixup_blocks, 0u);
  EXPECT_EQ(out.pixels, picture({"......", ".######", ".#####", ".####", ".###", ".##", ".#"}));
}

// Memory: cells per axis (w + 1) << bits; entries cells^2 (edge) or
// cells^3 (triangle); 2 * ceil(w * h / 8) bytes each.
TEST(SmallTable, MemoryIsTheFormula) {
  struct Case {
    SmallTableShape s;
    uint64_t edge_bytes, triangle_bytes;
  };
  const Case cases[] = {
      {{8, 8, 1, false}, 324ull * 324 * 16, 324ull * 324 * 324 * 16},  // 1,679,616 and 544,195,584 B
      {{4, 4, 0, false}, 625ull * 4, 15625ull * 4},
      {{3, 5, 2, false}, 384ull * 384 * 4, 384ull * 384 * 384 * 4},  // cells 16 x 24
      {{8, 8, 0, false}, 81ull * 81 * 16, 81ull * 81 * 81 * 16},
  };
  for (const Case& c : cases) {
    const SmallTable t(c.s);
    EXPECT_EQ(t.memory_bytes(false), c.edge_bytes) << c.s.w << "x" << c.s.h << " bits " << c.s.index_bits;
    EXPECT_EQ(t.memory_bytes(true), c.triangle_bytes) << c.s.w << "x" << c.s.h << " bits " << c.s.index_bits;
  }
  // The engine reports the memory of the layout it models.
  for (const bool per_triangle : {false, true}) {
    RasterEngine e = engine(RasterAlgorithm::SmallTable, FillConvention::BottomLeft, {8, 8, 1, per_triangle});
    uint64_t bytes = 0, entries = 0;
    for (const RasterCounter& k : e.counters()) {
      if (k.key == "raster.table_bytes") bytes = k.value;
      if (k.key == "raster.table_entries") entries = k.value;
    }
    EXPECT_EQ(bytes, per_triangle ? 544195584u : 1679616u);
    EXPECT_EQ(entries, per_triangle ? 324ull * 324 * 324 : 324ull * 324);
  }
}

// The table's masks are what every position in the cells gives: recovering
// the vertices from the edge functions is exact, in both fill conventions.
TEST(SmallTable, VerticesRecoveredFromTheEdges) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int64_t> pos(-5000, 5000);
  int n = 0;
  for (FillConvention fill : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    PrimitiveSetup setup({-64, -64, 64, 64}, fill);
    for (int i = 0; i < 2000; ++i) {
      const int64_t x[3] = {pos(rng), pos(rng), i % 3 ? pos(rng) : 0}, y[3] = {pos(rng), i % 4 ? pos(rng) : 0, 0};
      SetupTriangle t;
      if (!setup.triangle(fixed_vertex(x[0], y[0]), fixed_vertex(x[1], y[1]), fixed_vertex(x[2], y[2]), t)) continue;
      int64_t gx[3], gy[3];
      ASSERT_TRUE(triangle_vertices(t, gx, gy));
      std::vector<std::pair<int64_t, int64_t>> want, got;
      for (int k = 0; k < 3; ++k) {
        want.emplace_back(x[k], y[k]);
        got.emplace_back(gx[k], gy[k]);
      }
      std::sort(want.begin(), want.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want);
      ++n;
    }
  }
  EXPECT_GT(n, 500);
}

}  // namespace
}  // namespace gfx::rtest
