// raster.line_algorithm = dda: the midpoint/DDA rule lights one pixel per
// column of an x-major line (one per row of a y-major one, w of them for a
// line w pixels wide), the one nearest the line at the column's centre,
// over the columns between the line's set-up ends; hand-computed lines and
// random ones against the exact line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster_alg_util.h"

namespace gfx::rtest {
namespace {

// A window vertex at float window position (x, y) (pixel centres at .5).
WindowVertex at(float x, float y) {
  WindowVertex v = fixed_vertex(0, 0);
  v.x = x;
  v.y = y;
  v.fx = std::llround((x - 0.5) * 256);
  v.fy = std::llround((y - 0.5) * 256);
  return v;
}

const PixelRect kRect{-40, -40, 200, 200};

Emitted dda_line(RasterEngine& e, const WindowVertex& a, const WindowVertex& b, float width, bool* drawn = nullptr,
                 FillConvention fill = FillConvention::BottomLeft) {
  PrimitiveSetup setup(kRect, fill);
  SetupTriangle t;
  const bool ok = setup.line(a, b, width, kRect, t);
  if (drawn) *drawn = ok;
  if (!ok) return {};
  return emitted(e, t);
}

RasterEngine dda_engine(FillConvention fill = FillConvention::BottomLeft) {
  return engine(RasterAlgorithm::Tiled, fill, {}, LineAlgorithm::Dda);
}

// From the centre of pixel (0, 0) to that of (8, 3): columns 0..7 (the end
// pixel is GL's diamond-exit end, left out), row round(3 x / 8) with halves
// rounded down: x = 4 gives 1.5, row 1.
TEST(Dda, HandComputedXMajorLine) {
  RasterEngine e = dda_engine();
  const Emitted out = dda_line(e, at(0.5f, 0.5f), at(8.5f, 3.5f), 1.0f);
  EXPECT_TRUE(out.clean());
  // rows: x=0:0 1:0.375->0 2:0.75->1 3:1.125->1 4:1.5->1 5:1.875->2 6:2.25->2 7:2.625->3
  EXPECT_EQ(out.pixels, picture({"##......", "..###...", ".....##.", ".......#"}));
  EXPECT_EQ(e.work().dda.lines, 1u);
  EXPECT_EQ(e.work().tiled.fragments, 0u) << "the line went to the GL rule";
  // GL's parallelogram gives the tie at x = 4 to the larger row (its edge
  // ownership), the one pixel where the two rules differ on this line.
  RasterEngine gl = engine(RasterAlgorithm::Tiled);
  EXPECT_EQ(dda_line(gl, at(0.5f, 0.5f), at(8.5f, 3.5f), 1.0f).pixels,
            picture({"##......", "..##....", "....###.", ".......#"}));
}

// A horizontal line 3 pixels wide lights three rows per column, and a
// vertical one three columns per row. Their parallelograms have horizontal
// edges, whose fill bias depends on the convention: the DDA finds their
// corners (and so draws them itself) under both.
TEST(Dda, WideHorizontalAndVerticalLines) {
  for (FillConvention fill : {FillConvention::BottomLeft, FillConvention::TopLeft}) {
    RasterEngine e = dda_engine(fill);
    const Emitted h = dda_line(e, at(2.5f, 10.5f), at(7.5f, 10.5f), 3.0f, nullptr, fill);
    EXPECT_TRUE(h.clean());
    EXPECT_EQ(h.pixels, picture({"#####", "#####", "#####"}, 2, 9));
    const Emitted v = dda_line(e, at(20.5f, 3.5f), at(20.5f, 7.5f), 3.0f, nullptr, fill);
    EXPECT_TRUE(v.clean());
    EXPECT_EQ(v.pixels, picture({"###", "###", "###", "###"}, 19, 3));
    EXPECT_EQ(e.work().dda.lines, 2u);
    EXPECT_EQ(e.work().dda.fallbacks, 0u) << "left to the GL rule";
    EXPECT_EQ(e.work().tiled.fragments, 0u);
  }
}

// Random lines, x-major and y-major, 1 and 3 pixels wide: w pixels per
// major-axis step, on consecutive minor-axis positions, centred within half
// a pixel on the exact line, over consecutive steps.
TEST(Dda, OnePixelPerColumnOfAnXMajorLine) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> pos(-20.0f, 180.0f);
  RasterEngine e = dda_engine();
  int x_major = 0, y_major = 0;
  for (int i = 0; i < 600; ++i) {
    const float x1 = pos(rng), y1 = pos(rng), x2 = pos(rng), y2 = pos(rng);
    const int width = i % 3 == 0 ? 3 : 1;
    bool drawn = false;
    const Emitted out = dda_line(e, at(x1, y1), at(x2, y2), static_cast<float>(width), &drawn);
    if (!drawn) continue;
    EXPECT_TRUE(out.clean());
    const bool xm = std::fabs(x2 - x1) >= std::fabs(y2 - y1);
    (xm ? x_major : y_major)++;
    std::map<int, std::vector<int>> per_step;  // major coordinate -> minor coordinates
    for (const Pixel& p : out.pixels) per_step[xm ? p.x : p.y].push_back(xm ? p.y : p.x);
    int previous = 0;
    bool first = true;
    for (auto& [u, vs] : per_step) {
      if (!first) {
        EXPECT_EQ(u, previous + 1) << "a gap in the steps of line " << i;
      }
      first = false;
      previous = u;
      // Inside the rectangle every step has its w pixels, unless clipped.
      std::sort(vs.begin(), vs.end());
      const bool clipped = vs.front() == (xm ? kRect.y0 : kRect.x0) || vs.back() == (xm ? kRect.y1 : kRect.x1) - 1;
      if (!clipped) {
        EXPECT_EQ(vs.size(), static_cast<size_t>(width)) << "line " << i << " step " << u;
      }
      for (size_t k = 1; k < vs.size(); ++k) EXPECT_EQ(vs[k], vs[k - 1] + 1);
      // The middle of the w pixels is within 1/2 pixel of the line at the
      // step's centre (plus the 1/256 the snap may move the ends).
      const double t = ((u + 0.5) - (xm ? x1 : y1)) / ((xm ? x2 : y2) - (xm ? x1 : y1));
      const double minor = (xm ? y1 : x1) + t * ((xm ? y2 : x2) - (xm ? y1 : x1)) - 0.5;
      if (!clipped) {
        const double centre = vs.front() + (width - 1) / 2.0;
        EXPECT_LE(std::fabs(centre - minor), 0.5 + 2.0 / 256) << "line " << i << " step " << u;
      }
    }
  }
  EXPECT_GT(x_major, 200);
  EXPECT_GT(y_major, 200);
  EXPECT_EQ(e.work().dda.fallbacks, 0u);
}

// The DDA and GL's diamond-exit lines agree away from ties: random float
// ends almost never tie, so the pixels of one rule that the other lacks
// are at most 1 in 1000 (0 of 20,938 when this was written).
TEST(Dda, MostlyAgreesWithTheGlRule) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<float> pos(0.0f, 150.0f);
  RasterEngine dda = dda_engine(), gl = engine(RasterAlgorithm::Tiled);
  uint64_t total = 0, differ = 0;
  for (int i = 0; i < 300; ++i) {
    const WindowVertex a = at(pos(rng), pos(rng)), b = at(pos(rng), pos(rng));
    bool drawn = false;
    const Emitted d = dda_line(dda, a, b, 1.0f, &drawn);
    if (!drawn) continue;
    const Emitted g = dda_line(gl, a, b, 1.0f);
    std::vector<Pixel> sym;
    std::set_symmetric_difference(d.pixels.begin(), d.pixels.end(), g.pixels.begin(), g.pixels.end(),
                                  std::back_inserter(sym));
    total += g.pixels.size();
    differ += sym.size();
  }
  EXPECT_GT(total, 10000u);
  EXPECT_LE(static_cast<double>(differ), 0.001 * static_cast<double>(total)) << differ << " of " << total;
  RecordProperty("gl_pixels", static_cast<int>(total));
  RecordProperty("pixels_in_one_rule_only", static_cast<int>(differ));
}

}  // namespace
}  // namespace gfx::rtest
