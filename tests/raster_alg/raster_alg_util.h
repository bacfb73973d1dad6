// Shared by the rasterizer-algorithm tests: set-up triangles and lines from
// device fixed point, the pixels an engine covers (with the checks every
// algorithm's output must pass), and a brute-force reference that tests
// every edge function at every pixel, kept simple so that it is obviously
// right; the algorithms are tested against it and against hand-computed
// sets, never against their own output.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <ostream>
#include <memory>
#include <string>
#include <vector>

#include "../pipeline/pipeline_test_util.h"
#include "common/render_state.h"
#include "raster/raster_engine.h"
#include "setup/setup_core.h"

namespace gfx::ptest {
inline std::ostream& operator<<(std::ostream& s, const Pixel& p) { return s << "(" << p.x << "," << p.y << ")"; }
}  // namespace gfx::ptest

namespace gfx::rtest {

inline constexpr RasterAlgorithm kTriangleAlgorithms[] = {RasterAlgorithm::Tiled, RasterAlgorithm::EdgeEquation,
                                                          RasterAlgorithm::EdgeWalk, RasterAlgorithm::SmallTable};

// Window vertices from device fixed point and pixels, as the core tests have them.
using ptest::fixed_vertex;
using ptest::pixel_vertex;
using ptest::Pixel;

// A set-up core with GL's default state over `draw`.
class PrimitiveSetup {
 public:
  explicit PrimitiveSetup(const PixelRect& draw, FillConvention fill = FillConvention::BottomLeft)
      : state_(std::make_shared<RenderState>()) {
    core_.set_state(*state_, draw);
    core_.set_fill_convention(fill);
  }
  bool triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, SetupTriangle& t) {
    return core_.setup(a, b, c, c, t);
  }
  bool line(const WindowVertex& a, const WindowVertex& b, float width, const PixelRect& rect, SetupTriangle& t) {
    return core_.setup_line(a, b, width, rect, t);
  }
  FillConvention fill() const { return core_.fill_convention(); }

 private:
  std::shared_ptr<RenderState> state_;
  SetupCore core_;
};

// An engine running `a` with the default table shape unless given.
inline RasterEngine engine(RasterAlgorithm a, FillConvention fill = FillConvention::BottomLeft,
                           const SmallTableShape& table = {}, LineAlgorithm lines = LineAlgorithm::Gl) {
  RasterEngine e;
  RasterOptions o;
  o.algorithm = a;
  o.lines = lines;
  o.table = table;
  e.configure(o, fill);
  return e;
}

// What an engine emitted for one primitive, pixel by pixel, with the
// contract of raster_engine.h checked on the way: blocks 4-aligned,
// non-empty, inside the bounds, each pixel once.
struct Emitted {
  std::vector<Pixel> pixels;  // sorted
  uint64_t blocks = 0;
  int misaligned = 0, empty = 0, outside_bounds = 0, doubles = 0;
  bool clean() const { return misaligned == 0 && empty == 0 && outside_bounds == 0 && doubles == 0; }
};

inline Emitted emitted(RasterEngine& e, const SetupTriangle& t) {
  Emitted out;
  std::map<Pixel, int> hits;
  e.rasterize(t, [&](int x, int y, CoverageMask m) {
    ++out.blocks;
    if ((x & 3) != 0 || (y & 3) != 0) ++out.misaligned;
    if (m == 0) ++out.empty;
    for (int k = 0; k < 16; ++k) {
      if (!(m & (1u << k))) continue;
      const Pixel p{x + (k & 3), y + (k >> 2)};
      if (p.x < t.bounds.x0 || p.x >= t.bounds.x1 || p.y < t.bounds.y0 || p.y >= t.bounds.y1) ++out.outside_bounds;
      if (++hits[p] > 1) ++out.doubles;
    }
  });
  for (const auto& [p, n] : hits) out.pixels.push_back(p);
  return out;
}

// Every pixel of the bounds, every edge, E >= 0.
inline std::vector<Pixel> brute_force(const SetupTriangle& t) {
  std::vector<Pixel> v;
  for (int y = t.bounds.y0; y < t.bounds.y1; ++y)
    for (int x = t.bounds.x0; x < t.bounds.x1; ++x) {
      bool in = true;
      for (int k = 0; k < t.num_edges; ++k) in = in && t.edge[k].at(x, y) >= 0;
      if (in) v.push_back({x, y});
    }
  return v;
}

// Pixels drawn as rows of text, '#' covered and '.' not, over [x0, x1) x [y0, y1):
// hand-computed expectations read as pictures.
inline std::vector<Pixel> picture(const std::vector<std::string>& rows, int x0 = 0, int y0 = 0) {
  std::vector<Pixel> v;
  for (size_t j = 0; j < rows.size(); ++j)
    for (size_t i = 0; i < rows[j].size(); ++i)
      if (rows[j][i] == '#') v.push_back({x0 + static_cast<int>(i), y0 + static_cast<int>(j)});
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace gfx::rtest
