// Watertightness through the whole functional pipeline (GlFrontEnd +
// FunctionalPipeline, as `gfxsim run` drives them): meshes that tile a
// region are drawn with additive blending (GL_ONE, GL_ONE) of a flat colour
// of 1/255, so the red byte of each pixel counts its hits. Every pixel whose
// centre is inside the region must be hit exactly once, every pixel outside
// never, pixels on the outline (or within a tolerance of it where the
// vertices are not exactly representable) at most once.
//
// Meshes: star fans (GL_TRIANGLE_FAN and GL_TRIANGLES with random windings),
// convex polygons (GL_POLYGON), jittered grids (GL_QUADS, GL_TRIANGLES,
// GL_TRIANGLE_STRIP and GL_QUAD_STRIP rows), vertices on the 1/256 grid
// (exact reference) and off it, huge meshes whose vertices lie up to 1e7
// pixels outside the 128x128 viewport (through clipping, and through a
// guard band), and a perspective floor that crosses the eye plane. Both
// fill conventions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "frontend_test_util.h"
#include "region.h"

namespace gfx::ptest {
namespace {

using D = Pt<double>;
constexpr int kSize = 128;

struct Prim {
  GLenum mode;
  std::vector<D> v;
};

struct GlMesh {
  std::vector<Prim> prims;
  std::vector<D> outline;  // GL window coordinates, y up
  double band = 0;         // 0: exact reference
};

class GlMesher {
 public:
  explicit GlMesher(uint64_t seed) : rng_(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int inti(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool coin() { return inti(0, 1) == 1; }

  // A float coordinate, on the 1/256 grid when `grid` (and float allows).
  static double snap(double v, bool grid) {
    return static_cast<float>(grid ? std::round(v * 256.0) / 256.0 : v);
  }

  // Star-shaped fan around c (gaps < pi, and no needle triangles off the
  // grid, where a 1/512-pixel snap could fold one over its neighbour).
  bool star(D c, int n, double r0, double r1, bool grid, GlMesh& m) {
    std::vector<double> ang(n);
    for (double& a : ang) a = uni(0, 2 * M_PI);
    std::sort(ang.begin(), ang.end());
    std::vector<D> p;
    for (int i = 0; i < n; ++i) {
      const double gap = (i + 1 < n ? ang[i + 1] : ang[0] + 2 * M_PI) - ang[i];
      if (gap > M_PI - 0.05) return false;
      const double r = uni(r0, r1);
      p.push_back({snap(c.x + r * std::cos(ang[i]), grid), snap(c.y + r * std::sin(ang[i]), grid)});
    }
    for (int i = 0; i < n; ++i) {
      const D& a = p[i];
      const D& b = p[(i + 1) % n];
      const double o = orient(c, a, b);
      if (o <= 0) return false;
      if (!grid && o < 0.1 * std::hypot(a.x - c.x, a.y - c.y) * std::hypot(b.x - c.x, b.y - c.y)) return false;
      if (!grid && std::min(std::hypot(a.x - c.x, a.y - c.y), std::hypot(a.x - b.x, a.y - b.y)) < 0.5) return false;
    }
    m.outline = p;
    if (coin()) {
      Prim f{GL_TRIANGLE_FAN, {c}};
      for (const D& q : p) f.v.push_back(q);
      f.v.push_back(p[0]);
      m.prims.push_back(f);
    } else {
      Prim t{GL_TRIANGLES, {}};
      for (int i = 0; i < n; ++i) {
        D tri[3] = {c, p[i], p[(i + 1) % n]};
        if (coin()) std::swap(tri[1], tri[2]);
        const int r = inti(0, 2);
        for (int k = 0; k < 3; ++k) t.v.push_back(tri[(k + r) % 3]);
      }
      m.prims.push_back(t);
    }
    return true;
  }

  // Convex hull (counter-clockwise, strictly convex) of random points,
  // drawn as GL_POLYGON; off the grid only hulls whose turns are robust.
  bool convex(D c, double r, bool grid, GlMesh& m) {
    std::vector<D> pts;
    for (int k = inti(3, 40); k > 0; --k) {
      const double a = uni(0, 2 * M_PI), rr = r * std::sqrt(uni(0.05, 1));
      pts.push_back({snap(c.x + rr * std::cos(a), grid), snap(c.y + rr * 0.7 * std::sin(a), grid)});
    }
    std::sort(pts.begin(), pts.end(), [](const D& a, const D& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    std::vector<D> h;
    for (int pass = 0; pass < 2; ++pass) {
      const size_t base = h.size();
      for (const D& p : pts) {
        while (h.size() >= base + 2 && orient(h[h.size() - 2], h.back(), p) <= 0) h.pop_back();
        h.push_back(p);
      }
      h.pop_back();
      std::reverse(pts.begin(), pts.end());
    }
    if (h.size() < 3) return false;
    if (!grid)
      for (size_t i = 0; i < h.size(); ++i) {
        const D &a = h[i], &b = h[(i + 1) % h.size()], &d = h[(i + 2) % h.size()];
        const double e1 = std::hypot(b.x - a.x, b.y - a.y), e2 = std::hypot(d.x - b.x, d.y - b.y);
        if (e1 < 0.5 || orient(a, b, d) < 0.05 * e1 * e2) return false;
      }
    m.outline = h;
    const int start = inti(0, static_cast<int>(h.size()) - 1);
    Prim p{GL_POLYGON, {}};
    for (size_t k = 0; k < h.size(); ++k) p.v.push_back(h[(start + k) % h.size()]);
    if (coin()) std::reverse(p.v.begin(), p.v.end());
    m.prims.push_back(p);
    return true;
  }

  // nx x ny cells; interior vertices jittered by up to a fifth of a cell
  // (quads stay convex), boundary ones along the boundary.
  void grid(D o, int nx, int ny, double sx, double sy, bool on_grid, GlMesh& m) {
    std::vector<D> v((nx + 1) * (ny + 1));
    const auto at = [&](int i, int j) -> D& { return v[j * (nx + 1) + i]; };
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        D p{o.x + i * sx, o.y + j * sy};
        if (i > 0 && i < nx) p.x += uni(-0.2, 0.2) * sx;
        if (j > 0 && j < ny) p.y += uni(-0.2, 0.2) * sy;
        at(i, j) = {snap(p.x, on_grid), snap(p.y, on_grid)};
      }
    switch (inti(0, 3)) {
      case 0: {  // quads, counter-clockwise or clockwise
        Prim q{GL_QUADS, {}};
        const bool cw = coin();
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            D c[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
            if (cw) std::swap(c[1], c[3]);
            for (const D& p : c) q.v.push_back(p);
          }
        m.prims.push_back(q);
        break;
      }
      case 1: {  // triangles, random diagonal and winding
        Prim t{GL_TRIANGLES, {}};
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const D a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            const bool ac = coin();
            std::array<std::array<D, 3>, 2> two = ac ? std::array<std::array<D, 3>, 2>{{{a, b, c}, {a, c, d}}}
                                                     : std::array<std::array<D, 3>, 2>{{{a, b, d}, {b, c, d}}};
            for (auto& tr : two) {
              if (coin()) std::swap(tr[1], tr[2]);
              for (const D& p : tr) t.v.push_back(p);
            }
          }
        m.prims.push_back(t);
        break;
      }
      default: {  // one strip per row
        const GLenum mode = inti(0, 1) ? GL_TRIANGLE_STRIP : GL_QUAD_STRIP;
        for (int j = 0; j < ny; ++j) {
          Prim s{mode, {}};
          for (int i = 0; i <= nx; ++i) {
            s.v.push_back(at(i, j + 1));
            s.v.push_back(at(i, j));
          }
          m.prims.push_back(s);
        }
      }
    }
    m.outline.clear();
    for (int i = 0; i < nx; ++i) m.outline.push_back(at(i, 0));
    for (int j = 0; j < ny; ++j) m.outline.push_back(at(nx, j));
    for (int i = nx; i > 0; --i) m.outline.push_back(at(i, ny));
    for (int j = ny; j > 0; --j) m.outline.push_back(at(0, j));
  }

 private:
  std::mt19937_64 rng_;
};

bool inside_window(const GlMesh& m) {
  for (const Prim& p : m.prims)
    for (const D& v : p.v)
      if (v.x < 0 || v.x > kSize || v.y < 0 || v.y > kSize) return false;
  return true;
}

// A 128x128 window with additive, flat, 1/255 red, for each of the fill
// conventions (and a guard band what-if).
struct CountingRig {
  explicit CountingRig(FunctionalPipeline::Options o) : rig(o) {
    rig.pixel_ortho(kSize, kSize);
    rig.feed(CallId::glEnable, {GL_BLEND});
    rig.feed(CallId::glBlendFunc, {GL_ONE, GL_ONE});
    rig.feed(CallId::glShadeModel, {GL_FLAT});
    rig.feed(CallId::glColor3ub, {1, 0, 0});
  }
  void draw(const GlMesh& m) {
    rig.feed(CallId::glClear, {GL_COLOR_BUFFER_BIT});
    for (const Prim& p : m.prims) {
      rig.feed(CallId::glBegin, {double(p.mode)});
      for (const D& v : p.v) rig.feed(CallId::glVertex2f, {v.x, v.y});
      rig.feed(CallId::glEnd);
    }
  }
  int hits(int x, int y) const { return rig.red_dev(x, y); }
  GlRig rig;
};

FunctionalPipeline::Options options(FillConvention f, float guard_band = 1.0f) {
  FunctionalPipeline::Options o;
  o.fill = f;
  o.guard_band = guard_band;
  return o;
}

class PipelineWatertight : public ::testing::Test {
 protected:
  CoverageReport check(CountingRig& r, const GlMesh& m) {
    r.draw(m);
    RegionClassifier<double> region(m.outline, m.band);
    int row = -1;
    return compare_coverage(
        0, 0, kSize, kSize, [&](int x, int y) { return r.hits(x, y); },
        [&](int x, int y) {
          if (y != row) {
            region.set_row(kSize - y - 0.5);  // the centre of device row y, in GL y
            row = y;
          }
          return region.at(x + 0.5);
        });
  }
  void run(CountingRig& r, const GlMesh& m, const char* what, int i) {
    const CoverageReport rep = check(r, m);
    ++meshes_;
    ones_ += rep.ones;
    if (!rep.ok() && failures_++ < 5) ADD_FAILURE() << what << " mesh " << i << ": " << rep.text();
  }
  void TearDown() override {
    RecordProperty("meshes", static_cast<int>(meshes_));
    RecordProperty("covered", static_cast<int>(ones_));
    for (CountingRig* r : {&bl_, &tl_, &gb_})
      triangles_ += r->rig.pipe.stats().setup.triangles_in;
    RecordProperty("triangles", static_cast<int>(triangles_));
  }
  CountingRig& rig_for(int i) { return i % 2 ? tl_ : bl_; }

  CountingRig bl_{options(FillConvention::BottomLeft)};
  CountingRig tl_{options(FillConvention::TopLeft)};
  CountingRig gb_{options(FillConvention::BottomLeft, 1000.0f)};
  uint64_t meshes_ = 0, ones_ = 0, triangles_ = 0;
  int failures_ = 0;
};

// The reference sees a double draw and a missing triangle.
TEST_F(PipelineWatertight, ReferenceCatchesOverlapsAndHoles) {
  GlMesher g(10);
  GlMesh m;
  g.grid({10, 10}, 3, 3, 30, 30, true, m);
  EXPECT_TRUE(check(bl_, m).ok());
  GlMesh twice = m;
  twice.prims.push_back(m.prims[0]);
  EXPECT_GT(check(bl_, twice).doubles, 100u);
  GlMesh holed = m;
  holed.prims[0].v.resize(holed.prims[0].mode == GL_QUADS ? 4 : 3);  // the first cell (or part of it) only
  EXPECT_GT(check(bl_, holed).holes, 100u);
}

TEST_F(PipelineWatertight, StarFansAndPolygons) {
  GlMesher g(11);
  for (int i = 0, made = 0; made < 2000; ++i) {
    GlMesh m;
    const bool grid = i % 3 != 2;
    const D c{GlMesher::snap(g.uni(-10, kSize + 10), grid), GlMesher::snap(g.uni(-10, kSize + 10), grid)};
    const double r = std::pow(2.0, g.uni(-1, 7.5));
    const bool ok = i % 4 == 3 ? g.convex(c, r, grid, m) : g.star(c, g.inti(3, 30), 0.2 * r, r, grid, m);
    if (!ok) continue;
    m.band = grid && inside_window(m) ? 0.0 : 1.0 / 64;
    run(rig_for(i), m, i % 4 == 3 ? "convex polygon" : "star fan", i);
    ++made;
  }
  EXPECT_GT(ones_, 2500000u);
}

TEST_F(PipelineWatertight, JitteredGrids) {
  GlMesher g(12);
  for (int i = 0; i < 2000; ++i) {
    GlMesh m;
    const bool grid = i % 3 != 2;
    const int nx = g.inti(1, 12), ny = g.inti(1, 12);
    // Cells from 1/64 px (slivers, on the grid only) to 40 px.
    const double sx = GlMesher::snap(std::pow(2.0, g.uni(grid ? -6 : 0, 5.3)), grid);
    const double sy = GlMesher::snap(std::pow(2.0, g.uni(grid ? -6 : 0, 5.3)), grid);
    const D o{GlMesher::snap(g.uni(-20, kSize - 10), grid), GlMesher::snap(g.uni(-20, kSize - 10), grid)};
    g.grid(o, nx, ny, sx, sy, grid, m);
    m.band = grid && inside_window(m) ? 0.0 : 1.0 / 64;
    run(rig_for(i), m, "grid", i);
  }
  EXPECT_GT(ones_, 1000000u);
}

// Vertices from 1e3 to 1e7 pixels outside the viewport: clipped exactly at
// the viewport (the default, as Mesa), or by a guard band of 1000 viewports
// (then the setup sees window coordinates up to ~64000 px).
TEST_F(PipelineWatertight, HugeMeshesThroughClipping) {
  GlMesher g(13);
  int made = 0;
  for (int i = 0; made < 600; ++i) {
    GlMesh m;
    const bool grid = i % 2 == 0;
    if (i % 3 == 0) {
      const double half = std::pow(10.0, g.uni(3, 7));
      const int n = g.inti(1, 6);
      const D o{-half + g.uni(-100, 100), -half + g.uni(-100, 100)};
      g.grid(o, n, n, 2 * half / n, 2 * half / n, grid, m);
    } else {
      const D c{GlMesher::snap(g.uni(1, kSize - 1), grid), GlMesher::snap(g.uni(1, kSize - 1), grid)};
      const double r = std::pow(10.0, g.uni(3, 7));
      if (!g.star(c, g.inti(3, 16), 0.3 * r, r, grid, m)) continue;
    }
    m.band = 0.5;
    run(i % 5 == 0 ? gb_ : rig_for(i), m, "huge", i);
    ++made;
  }
  EXPECT_GT(ones_, 6000000u);
}

// A floor y = -1 under glFrustum(-1, 1, -1, 1, 1, 100), x in [-20, 20],
// z in [-50, 10]: part of it is behind the eye (w < 0) and is clipped at the
// near plane. Reference: the ray through each pixel centre hits the floor
// at s = -1/v (v the NDC y), inside the mesh for s in [1, 50] and
// |u s| <= 20; pixels where that changes within 0.6 px are tolerated.
TEST_F(PipelineWatertight, PerspectiveFloorThroughTheEyePlane) {
  GlMesher g(14);
  for (CountingRig* r : {&bl_, &tl_}) {
    r->rig.feed(CallId::glMatrixMode, {GL_PROJECTION});
    r->rig.feed(CallId::glLoadIdentity);
    r->rig.feed(CallId::glFrustum, {-1, 1, -1, 1, 1, 100});
    r->rig.feed(CallId::glMatrixMode, {GL_MODELVIEW});
  }
  const auto hit = [](double gx, double gy) {
    const double u = gx / 64 - 1, v = gy / 64 - 1;
    if (v >= 0) return false;
    const double s = -1 / v;
    return s >= 1 && s <= 50 && std::fabs(u * s) <= 20;
  };
  for (int i = 0; i < 300; ++i) {
    // The grid lies in the (x, z) plane; GlMesher works in 2D, so build it in
    // (x, z) and send (x, -1, z).
    GlMesh m;
    const int nx = g.inti(1, 10), nz = g.inti(1, 12);
    g.grid({-20, -50}, nx, nz, 40.0 / nx, 60.0 / nz, false, m);
    CountingRig& r = rig_for(i);
    r.rig.feed(CallId::glClear, {GL_COLOR_BUFFER_BIT});
    for (const Prim& p : m.prims) {
      r.rig.feed(CallId::glBegin, {double(p.mode)});
      for (const D& v : p.v) r.rig.feed(CallId::glVertex3f, {v.x, -1, v.y});
      r.rig.feed(CallId::glEnd);
    }
    const CoverageReport rep = compare_coverage(
        0, 0, kSize, kSize, [&](int x, int y) { return r.hits(x, y); },
        [&](int x, int y) {
          const double gx = x + 0.5, gy = kSize - y - 0.5;
          const bool c = hit(gx, gy);
          for (double dx : {-0.6, 0.0, 0.6})
            for (double dy : {-0.6, 0.0, 0.6})
              if (hit(gx + dx, gy + dy) != c) return Expect::Either;
          return c ? Expect::One : Expect::Zero;
        });
    ++meshes_;
    ones_ += rep.ones;
    if (!rep.ok() && failures_++ < 5) ADD_FAILURE() << "floor mesh " << i << ": " << rep.text();
  }
  EXPECT_GT(ones_, 300u * 5000);
  EXPECT_GT(bl_.rig.pipe.stats().clip.clipped, 0u);
}

}  // namespace
}  // namespace gfx::ptest
