// Watertightness of SetupCore + RasterCore on snapped (fixed-point) meshes:
// thousands of random meshes that tile a region (star-shaped fans, jittered
// grids with random diagonals and windings, near-collinear sliver fans with
// repeated vertices, huge fans reaching the setup's 2^21-pixel limit), both
// fill conventions. Every sample strictly inside the region is hit exactly
// once, every sample outside never, samples on the outline at most once.
// Coordinates are exact integers, so the reference is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "pipeline_test_util.h"
#include "region.h"

namespace gfx::ptest {
namespace {

using P = Pt<int64_t>;

struct Mesh {
  std::vector<std::array<P, 3>> tris;
  std::vector<P> outline;
};

class Mesher {
 public:
  explicit Mesher(uint64_t seed) : rng_(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int64_t inti(int64_t a, int64_t b) { return std::uniform_int_distribution<int64_t>(a, b)(rng_); }
  bool coin() { return inti(0, 1) == 1; }

  // Random winding and rotation of a triangle's vertices.
  std::array<P, 3> shuffle(P a, P b, P c) {
    std::array<P, 3> t{a, b, c};
    if (coin()) std::swap(t[1], t[2]);
    std::rotate(t.begin(), t.begin() + inti(0, 2), t.end());
    return t;
  }

  // Star-shaped fan around c: spoke angles sorted with every gap < pi, so
  // each (c, p_i, p_i+1) turns the same way (checked exactly after rounding).
  bool fan(P c, int n, double r0, double r1, Mesh& m) {
    std::vector<double> ang(n);
    for (double& a : ang) a = uni(0, 2 * M_PI);
    std::sort(ang.begin(), ang.end());
    for (int i = 0; i < n; ++i) {
      const double gap = (i + 1 < n ? ang[i + 1] : ang[0] + 2 * M_PI) - ang[i];
      if (gap > M_PI - 0.05) return false;
    }
    m.outline.clear();
    for (double a : ang) {
      const double r = uni(r0, r1);
      m.outline.push_back({c.x + std::llround(r * std::cos(a)), c.y + std::llround(r * std::sin(a))});
    }
    for (int i = 0; i < n; ++i)
      if (orient(c, m.outline[i], m.outline[(i + 1) % n]) <= 0) return false;
    for (int i = 0; i < n; ++i) m.tris.push_back(shuffle(c, m.outline[i], m.outline[(i + 1) % n]));
    return true;
  }

  // nx x ny cells from `o`, cell (sx, sy) fixed units; interior vertices
  // jittered by up to a fifth of a cell (the quads stay convex), boundary
  // ones along the boundary only; each quad split on a random diagonal.
  void grid(P o, int nx, int ny, int64_t sx, int64_t sy, Mesh& m) {
    std::vector<P> v((nx + 1) * (ny + 1));
    const auto at = [&](int i, int j) -> P& { return v[j * (nx + 1) + i]; };
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        P p{o.x + i * sx, o.y + j * sy};
        if (i > 0 && i < nx) p.x += inti(-sx / 5, sx / 5);
        if (j > 0 && j < ny) p.y += inti(-sy / 5, sy / 5);
        at(i, j) = p;
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const P a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        if (coin()) {
          m.tris.push_back(shuffle(a, b, c));
          m.tris.push_back(shuffle(a, c, d));
        } else {
          m.tris.push_back(shuffle(a, b, d));
          m.tris.push_back(shuffle(b, c, d));
        }
      }
    m.outline.clear();
    for (int i = 0; i < nx; ++i) m.outline.push_back(at(i, 0));
    for (int j = 0; j < ny; ++j) m.outline.push_back(at(nx, j));
    for (int i = nx; i > 0; --i) m.outline.push_back(at(i, ny));
    for (int j = ny; j > 0; --j) m.outline.push_back(at(0, j));
  }

  // Slivers: a far apex c and a dense chain along a to b, each point a
  // random step (often 0: repeated vertices, zero-area triangles) along the
  // chain plus up to one unit off it; kept only where the fan still turns
  // one way, so the triangles tile the region c, p0 .. pn.
  void sliver_fan(P c, P a, P b, int n, Mesh& m) {
    std::vector<P> chain{a};
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      P p{a.x + std::llround(t * (b.x - a.x)) + inti(-1, 1), a.y + std::llround(t * (b.y - a.y)) + inti(-1, 1)};
      if (inti(0, 4) == 0) p = chain.back();  // a repeated vertex
      const P& last = chain.back();
      const bool same = p.x == last.x && p.y == last.y;
      if (!same && orient(c, last, p) <= 0) continue;
      chain.push_back(p);
    }
    for (size_t k = 0; k + 1 < chain.size(); ++k) m.tris.push_back(shuffle(c, chain[k], chain[k + 1]));
    m.outline.clear();
    m.outline.push_back(c);
    for (const P& p : chain)
      if (m.outline.back().x != p.x || m.outline.back().y != p.y) m.outline.push_back(p);
  }

 private:
  std::mt19937_64 rng_;
};

class CoreWatertight : public ::testing::Test {
 protected:
  // Rasterizes every triangle of the mesh into a hit grid over `rect` and
  // compares with the exact region reference.
  CoverageReport render(const Mesh& m, const PixelRect& rect, FillConvention fill) {
    setup_.set_state(*state_, rect);
    setup_.set_fill_convention(fill);
    const int w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    std::vector<uint16_t> hits(static_cast<size_t>(w) * h, 0);
    for (const auto& t : m.tris) {
      SetupTriangle s;
      ++triangles_;
      if (!setup_.setup(fixed_vertex(t[0].x, t[0].y), fixed_vertex(t[1].x, t[1].y), fixed_vertex(t[2].x, t[2].y),
                        fixed_vertex(t[2].x, t[2].y), s))
        continue;
      raster_.rasterize(s, [&](int x, int y, CoverageMask mask) {
        for (int k = 0; k < 16; ++k)
          if (mask & (1u << k)) {
            const int px = x + (k & 3) - rect.x0, py = y + (k >> 2) - rect.y0;
            if (px < 0 || py < 0 || px >= w || py >= h) ADD_FAILURE() << "pixel outside the draw rect";
            else ++hits[static_cast<size_t>(py) * w + px];
          }
      });
    }
    // A y-down device frame is a mirrored y-up one: the winding and on-outline
    // tests do not care.
    RegionClassifier<int64_t> region(m.outline);
    int row = INT32_MIN;
    return compare_coverage(
        rect.x0, rect.y0, rect.x1, rect.y1,
        [&](int x, int y) { return hits[static_cast<size_t>(y - rect.y0) * w + (x - rect.x0)]; },
        [&](int x, int y) {
          if (y != row) {
            region.set_row(y * int64_t{256});
            row = y;
          }
          return region.at(x * int64_t{256});
        });
  }
  void run(const Mesh& m, const PixelRect& rect, FillConvention fill, const char* kind, int i) {
    const CoverageReport r = render(m, rect, fill);
    ++meshes_;
    ones_ += r.ones;
    if (!r.ok() && failures_++ < 5) ADD_FAILURE() << kind << " mesh " << i << ": " << r.text();
  }
  void TearDown() override {
    RecordProperty("meshes", static_cast<int>(meshes_));
    RecordProperty("triangles", static_cast<int>(triangles_));
  }

  std::shared_ptr<RenderState> state_ = default_state();
  SetupCore setup_;
  RasterCore raster_;
  uint64_t meshes_ = 0, triangles_ = 0, ones_ = 0;
  int failures_ = 0;
};

FillConvention fill_of(int i) { return i % 2 ? FillConvention::TopLeft : FillConvention::BottomLeft; }

// The reference catches a crack: the same grid with one shared vertex
// moved by half a pixel in one of the triangles that use it.
TEST_F(CoreWatertight, ReferenceCatchesACrack) {
  Mesher g(9);
  Mesh m;
  g.grid({0, 0}, 4, 4, 20 * 256, 20 * 256, m);
  const PixelRect rect{-4, -4, 90, 90};
  EXPECT_TRUE(render(m, rect, FillConvention::BottomLeft).ok());
  Mesh cracked = m;
  const P shared = cracked.tris[10][0];
  for (P& p : cracked.tris[10])
    if (p.x == shared.x && p.y == shared.y) p.x += 128, p.y += 128;
  const CoverageReport r = render(cracked, rect, FillConvention::BottomLeft);
  EXPECT_GT(r.holes + r.doubles, 0u) << r.text();
}

TEST_F(CoreWatertight, StarFans) {
  Mesher g(1);
  int made = 0;
  for (int i = 0; made < 1500; ++i) {
    const PixelRect rect{-70 + static_cast<int>(g.inti(0, 9)), -33, 90, 101};
    // Radii from sub-pixel to twice the rectangle, vertices anywhere (1/256 px).
    const double r1 = 256.0 * std::pow(2.0, g.uni(-1, 7.5));
    Mesh m;
    const P c{g.inti(rect.x0 * 256, rect.x1 * 256), g.inti(rect.y0 * 256, rect.y1 * 256)};
    if (!g.fan(c, static_cast<int>(g.inti(3, 40)), r1 * 0.2, r1, m)) continue;
    run(m, rect, fill_of(i), "star fan", i);
    ++made;
  }
  EXPECT_GT(ones_, 1000000u);
}

TEST_F(CoreWatertight, JitteredGrids) {
  Mesher g(2);
  for (int i = 0; i < 1200; ++i) {
    const PixelRect rect{-40, -40, 150, 150};
    Mesh m;
    const int64_t sx = g.inti(16, 40 * 256), sy = g.inti(16, 40 * 256);
    const int nx = static_cast<int>(g.inti(1, 12)), ny = static_cast<int>(g.inti(1, 12));
    // On the pixel grid, on the 1/256 grid, or on half-pixel ties.
    P o{g.inti(-50 * 256, 50 * 256), g.inti(-50 * 256, 50 * 256)};
    if (i % 3 == 0) o = {o.x & ~int64_t{255}, o.y & ~int64_t{255}};
    if (i % 3 == 1) o = {(o.x & ~int64_t{255}) + 128, (o.y & ~int64_t{255}) + 128};
    g.grid(o, nx, ny, sx, sy, m);
    run(m, rect, fill_of(i), "grid", i);
  }
  EXPECT_GT(ones_, 1000000u);
}

TEST_F(CoreWatertight, SliverFans) {
  Mesher g(3);
  for (int i = 0; i < 1000; ++i) {
    const PixelRect rect{0, 0, 96, 96};
    Mesh m;
    // A long chain across the rectangle and an apex far to one side: the fan
    // triangles are needles, many of them with zero snapped area.
    const P a{g.inti(-10 * 256, 100 * 256), g.inti(-10 * 256, 100 * 256)};
    const P b{g.inti(-10 * 256, 100 * 256), g.inti(-10 * 256, 100 * 256)};
    const double len = std::hypot(double(b.x - a.x), double(b.y - a.y));
    if (len < 512) continue;
    // Apex on the left of a->b (the chain then turns counter-clockwise seen from it).
    const double nxv = -(b.y - a.y) / len, nyv = (b.x - a.x) / len, d = g.uni(2, 2000) * 256;
    const P c{(a.x + b.x) / 2 + std::llround(nxv * d), (a.y + b.y) / 2 + std::llround(nyv * d)};
    if (orient(c, a, b) <= 0) continue;
    g.sliver_fan(c, a, b, static_cast<int>(g.inti(10, 2000)), m);
    run(m, rect, fill_of(i), "sliver fan", i);
  }
  EXPECT_GT(triangles_, 400000u);
}

// Fans whose outer vertices reach 2^20 pixels (2^28 fixed units): the
// edge functions' products approach 2^58, still exact in 64 bits.
TEST_F(CoreWatertight, HugeFans) {
  Mesher g(4);
  int made = 0;
  for (int i = 0; made < 300; ++i) {
    const PixelRect rect{1000, -2000, 1160, -1840};
    Mesh m;
    const P c{g.inti(rect.x0 * 256, rect.x1 * 256), g.inti(rect.y0 * 256, rect.y1 * 256)};
    const double r1 = 256.0 * std::pow(2.0, g.uni(8, 20));
    if (!g.fan(c, static_cast<int>(g.inti(3, 12)), r1 * 0.5, r1, m)) continue;
    run(m, rect, fill_of(i), "huge fan", i);
    ++made;
  }
  EXPECT_GT(ones_, 3000000u);
}

}  // namespace
}  // namespace gfx::ptest
