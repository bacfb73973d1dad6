// Hostile geometry through the whole functional pipeline (GlFrontEnd +
// FunctionalPipeline): vertices at +-1e6, 1e20, 3e38, FLT_MAX and beyond
// (Inf), NaN, denormals, w near zero and negative (triangles crossing the
// eye plane), degenerate and collinear triangles, repeated vertices, NaN
// and Inf in normals, colours and texture coordinates, viewports from empty
// to 16384 and a 16384 x 16384 window. Nothing may crash or trip the
// sanitizers (run this binary in the GFXSIM_SANITIZE build too), no pixel
// may be lit that an exact reference does not allow, well-conditioned
// triangles must light what the reference says they must, and every
// dropped primitive is counted in the stats.
//
// Reference: the clip-space triangle (the trace's numbers as the pipeline
// sees them: rounded to float, denormals zero) clipped in double against
// -w <= x, y, z <= w, projected to the viewport: a convex polygon. A pixel
// may be lit if the square of half-size kTol around its centre meets the
// polygon, and must be lit if the square lies inside it. With two or more
// vertices beyond 1e4 in clip space, float clipping (Mesa's and ours)
// computes the intersection of an edge between them with an error of the
// order of 6e-8 of their magnitude (a 1e6 edge: 0.06 NDC, over a pixel),
// so no per-pixel claim is made there.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "frontend_test_util.h"

namespace gfx::ptest {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct H {
  double x, y, z, w;
};

struct Viewport {
  double x, y, w, h;
};

bool finite(const H& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w); }

// The trace's doubles reach the pipeline as floats (1e39 is Inf), and the
// pipeline reads denormals as zero (DAZ); the reference sees the same.
double f32(double v) { return static_cast<float>(v); }
double flush(double v) { return std::fabs(f32(v)) < FLT_MIN ? 0.0 : f32(v); }
H flush(H p) { return {flush(p.x), flush(p.y), flush(p.z), flush(p.w)}; }

constexpr double kTol = 1.0 / 32;  // pixels: snapping moves an edge by at most 1/256

bool far(const H& p) { return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z), std::fabs(p.w)}) > 1e4; }

// What a frame of the triangle may and must light, pixel (x, y) in device rows.
class Reference {
 public:
  Reference(const H& a, const H& b, const H& c, const Viewport& vp, int height) : height_(height) {
    const H v[3] = {flush(a), flush(b), flush(c)};
    usable_ = finite(v[0]) && finite(v[1]) && finite(v[2]) && far(v[0]) + far(v[1]) + far(v[2]) <= 1;
    if (!usable_) return;
    std::vector<H> poly(v, v + 3);
    for (int plane = 0; plane < 6 && !poly.empty(); ++plane) poly = clip(poly, plane);
    for (const H& p : poly) {
      if (!(p.w > 0)) {  // touches the eye point: no projection
        usable_ = false;
        return;
      }
      pts_.push_back({vp.x + (p.x / p.w + 1) * vp.w / 2, vp.y + (p.y / p.w + 1) * vp.h / 2});
    }
    double area = 0;
    for (size_t i = 0; i < pts_.size(); ++i) area += cross(pts_[i], pts_[(i + 1) % pts_.size()]);
    if (area < 0) std::reverse(pts_.begin(), pts_.end());
    solid_ = std::fabs(area) > 1e-9;
  }
  bool usable() const { return usable_; }
  // The square of half-size kTol around the pixel centre meets the polygon.
  bool may(int x, int y) const {
    if (!usable_) return true;
    if (pts_.empty()) return false;
    const double gx = x + 0.5, gy = height_ - y - 0.5;
    double x0 = pts_[0].x, x1 = x0, y0 = pts_[0].y, y1 = y0;
    for (const auto& p : pts_) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    if (gx + kTol < x0 || gx - kTol > x1 || gy + kTol < y0 || gy - kTol > y1) return false;
    for (size_t i = 0; i < pts_.size(); ++i) {
      const P2 &a = pts_[i], &b = pts_[(i + 1) % pts_.size()];
      // The square lies entirely on the outer side of this edge's line?
      const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
      if (len == 0) continue;
      const double d = (ex * (gy - a.y) - ey * (gx - a.x)) / len;  // > 0: inner side
      const double reach = kTol * (std::fabs(ex) + std::fabs(ey)) / len;
      if (solid_ && d < -reach) return false;
      if (!solid_ && std::fabs(d) > reach) return false;  // a segment: both sides are outside
    }
    return true;
  }
  // The square lies inside the polygon.
  bool must(int x, int y) const {
    if (!usable_ || !solid_) return false;
    const double gx = x + 0.5, gy = height_ - y - 0.5;
    for (size_t i = 0; i < pts_.size(); ++i) {
      const P2 &a = pts_[i], &b = pts_[(i + 1) % pts_.size()];
      const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
      if (len == 0) continue;
      const double d = (ex * (gy - a.y) - ey * (gx - a.x)) / len;
      if (d < kTol * (std::fabs(ex) + std::fabs(ey)) / len) return false;
    }
    return true;
  }

 private:
  struct P2 {
    double x, y;
  };
  static double cross(const P2& a, const P2& b) { return a.x * b.y - a.y * b.x; }
  // Distance to plane k of: x <= w, -w <= x, y <= w, -w <= y, -w <= z, z <= w.
  static double dist(const H& p, int k) {
    switch (k) {
      case 0: return p.w - p.x;
      case 1: return p.w + p.x;
      case 2: return p.w - p.y;
      case 3: return p.w + p.y;
      case 4: return p.w + p.z;
      default: return p.w - p.z;
    }
  }
  static std::vector<H> clip(const std::vector<H>& in, int k) {
    std::vector<H> out;
    for (size_t i = 0; i < in.size(); ++i) {
      const H &p = in[i], &q = in[(i + 1) % in.size()];
      const double dp = dist(p, k), dq = dist(q, k);
      if (dp >= 0) out.push_back(p);
      if ((dp >= 0) != (dq >= 0)) {
        // From the endpoint nearer the plane, for accuracy.
        const bool from_p = std::fabs(dp) <= std::fabs(dq);
        const H &s = from_p ? p : q, &e = from_p ? q : p;
        const double t = (from_p ? dp : dq) / ((from_p ? dp : dq) - (from_p ? dq : dp));
        out.push_back({s.x + t * (e.x - s.x), s.y + t * (e.y - s.y), s.z + t * (e.z - s.z), s.w + t * (e.w - s.w)});
      }
    }
    return out;
  }

  int height_;
  bool usable_ = false, solid_ = false;
  std::vector<P2> pts_;
};

struct Verdict {
  int lit = 0, stray = 0, missing = 0, must = 0;
  std::string first;
};

// A rig drawing single white triangles on black, checked against the reference.
class HostileRig {
 public:
  // `ortho`: glOrtho(0, w, 0, h, -1, 1) (object coordinates are pixels);
  // otherwise identity matrices (glVertex4d gives clip coordinates).
  HostileRig(int w, int h, bool ortho = false) : w_(w), h_(h) {
    if (ortho) rig.pixel_ortho(w, h);
    else rig.window(w, h);
    rig.feed(CallId::glColor3f, {1, 1, 1});
  }
  void viewport(double x, double y, double w, double h) {
    rig.feed(CallId::glViewport, {x, y, w, h});
    vp_ = {x, y, std::min(w, 16384.0), std::min(h, 16384.0)};
  }
  // Draws `mode` with the given vertices (glVertex4d) after a clear.
  void draw(GLenum mode, const std::vector<H>& v) {
    rig.feed(CallId::glClear, {GL_COLOR_BUFFER_BIT});
    rig.feed(CallId::glBegin, {double(mode)});
    for (const H& p : v) rig.feed(CallId::glVertex4d, {p.x, p.y, p.z, p.w});
    rig.feed(CallId::glEnd);
  }
  bool lit(int x, int y) const { return rig.red_dev(x, y) != 0; }
  bool lit_green(int x, int y) const { return rig.pipe.color().pixel(x, y)[1] != 0; }
  // Lit pixels against the clip-space triangle (a, b, c).
  Verdict judge(const H& a, const H& b, const H& c, bool check_must) const {
    const Reference ref(a, b, c, vp_, h_);
    Verdict v;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const bool on = lit(x, y);
        v.lit += on;
        if (on && !ref.may(x, y)) {  // unusable references allow anything
          if (v.stray++ == 0) v.first = "stray at (" + std::to_string(x) + "," + std::to_string(y) + ")";
        } else if (check_must && ref.must(x, y)) {
          ++v.must;
          if (!on && v.missing++ == 0) v.first = "missing at (" + std::to_string(x) + "," + std::to_string(y) + ")";
        }
      }
    return v;
  }
  const PipelineStats stats() const { return rig.pipe.stats(); }

  GlRig rig;

 private:
  int w_, h_;
  Viewport vp_{0, 0, 0, 0};
};

std::string text(const H& p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ", " << p.z << ", " << p.w << ")";
  return s.str();
}

// Every triangle the assembly makes is accepted, rejected or clipped once;
// every triangle setup sees is drawn or counted as dropped for one reason.
void expect_conservation(const PipelineStats& s) {
  EXPECT_EQ(s.assembly.triangles, s.clip.trivially_accepted + s.clip.trivially_rejected + s.clip.clipped);
  EXPECT_LE(s.clip.dropped_nonfinite + s.clip.dropped_degenerate, s.clip.clipped);
  EXPECT_EQ(s.setup.triangles_in, s.setup.triangles_out + s.setup.culled + s.setup.zero_area +
                                      s.setup.out_of_range + s.setup.empty_bounds);
}

// Identity matrices: glVertex4d gives clip coordinates directly. Each
// coordinate is, with some probability, replaced by a hostile value. Not
// here: magnitudes whose ratio to another coordinate of the triangle
// underflows float (see HugeWClipUnderflowLightsOutsideTheVolume).
TEST(Hostile, RandomClipCoordinates) {
  HostileRig r(48, 40);
  r.viewport(0, 0, 48, 40);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  const double hostile[] = {kNaN, kInf, -kInf, 1e39, -1e39, 0.0, -0.0, 1e-40, -1e-40, 1e-38, -1e-38,
                            1e-3, -1e-3, 1e6, -1e6, 1e12, -1e12, 1e20, -1e20};
  int strays = 0, missing = 0, checked_must = 0, drawn = 0, judged = 0;
  for (int i = 0; i < 6000; ++i) {
    const double p = i < 1000 ? 0.0 : 0.25;  // the first thousand are tame
    H v[3];
    for (H& q : v) {
      q = {uni(rng) * 6 - 3, uni(rng) * 6 - 3, uni(rng) * 3 - 1.5, uni(rng) * 2.5 - 0.5};
      for (double* c : {&q.x, &q.y, &q.z, &q.w})
        if (uni(rng) < p) *c = hostile[static_cast<size_t>(uni(rng) * std::size(hostile))];
    }
    r.draw(GL_TRIANGLES, {v[0], v[1], v[2]});
    judged += Reference(v[0], v[1], v[2], {0, 0, 48, 40}, 40).usable();
    const Verdict ver = r.judge(v[0], v[1], v[2], true);
    drawn += ver.lit > 0;
    checked_must += ver.must;
    if ((ver.stray || ver.missing) && strays + missing < 5)
      ADD_FAILURE() << "triangle " << i << " " << text(v[0]) << " " << text(v[1]) << " " << text(v[2]) << ": "
                    << ver.lit << " lit, " << ver.stray << " stray, " << ver.missing << " missing; " << ver.first;
    strays += ver.stray;
    missing += ver.missing;
  }
  EXPECT_EQ(strays, 0);
  EXPECT_EQ(missing, 0);
  EXPECT_GT(drawn, 1500);
  EXPECT_GT(judged, 2500);
  EXPECT_GT(checked_must, 100000);
  const PipelineStats s = r.stats();
  expect_conservation(s);
  EXPECT_GT(s.clip.dropped_nonfinite, 500u);
  EXPECT_GT(s.clip.trivially_rejected, 500u);
  EXPECT_GT(s.clip.clipped, 1000u);
  EXPECT_GT(s.setup.out_of_range + s.setup.zero_area, 0u);
}

// A vertex with w = 3e38 next to one behind the eye: the clipper's
// t = dp / (dp - dp_far) is about 1e-39, a denormal, which FTZ flushes to 0,
// so the "intersection" is the outside vertex itself (w < 0). The polygon
// then holds vertices outside the clip volume, whose window positions are
// mirrored: of 631 pixels lit, 629 lie outside the clipped triangle, and 325
// pixels well inside it stay dark. Mesa's draw module does the same computation
// (MESA_RULES.md section 4); the issue asks for no stray pixels. Fixed by
// clipping such a triangle again in double precision (clip_core.cpp).
TEST(Hostile, HugeWClipUnderflowLightsOutsideTheVolume) {
  HostileRig r(48, 40);
  r.viewport(0, 0, 48, 40);
  const H a{0, -1.5, 0, 3e38}, b{-0.25, -0.5, 0, -0.125}, c{-2.75, -0.375, 1.25, 0.875};
  r.draw(GL_TRIANGLES, {a, b, c});
  const Verdict v = r.judge(a, b, c, true);
  EXPECT_EQ(v.stray, 0) << v.lit << " lit; " << v.first;
  EXPECT_EQ(v.missing, 0) << v.first;
}

// Object coordinates through glOrtho(0, 64, 0, 64): x_clip = x/32 - 1, w = 1,
// so no vertex is ever behind the eye. Far vertices up to FLT_MAX and Inf.
// Must-light only up to 1e20: beyond, an inside vertex within a few pixels
// of a clip plane gives a t that underflows (as in Mesa), which drops or
// shrinks the triangle (holes, never strays).
TEST(Hostile, HugeObjectCoordinates) {
  HostileRig r(64, 64, true);
  r.viewport(0, 0, 64, 64);
  const double far_values[] = {1e6, -1e6, 1e20, -1e20, 3e38, -3e38, FLT_MAX, -FLT_MAX, 1e39, -1e39, kInf, -kInf, kNaN};
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> uni(0, 1);
  int bad = 0, lit_total = 0, must = 0;
  for (int i = 0; i < 2000; ++i) {
    H o[3];
    for (H& q : o) q = {uni(rng) * 64, uni(rng) * 64, 0, 1};
    // One or two vertices pushed far away, along one or both axes.
    for (int k = 0; k < 1 + i % 2; ++k) {
      H& q = o[k];
      const double f = far_values[static_cast<size_t>(uni(rng) * std::size(far_values))];
      if (i % 3 != 1) q.x = f;
      if (i % 3 != 0) q.y = (i % 5 == 0) ? -f : f;
    }
    r.draw(GL_TRIANGLES, {o[0], o[1], o[2]});
    const auto clip = [](const H& q) { return H{f32(q.x) / 32 - 1, f32(q.y) / 32 - 1, 0, 1}; };
    bool tame = true;
    for (const H& q : o) tame = tame && std::fabs(q.x) <= 1e20 && std::fabs(q.y) <= 1e20;
    const Verdict v = r.judge(clip(o[0]), clip(o[1]), clip(o[2]), tame);
    lit_total += v.lit;
    must += v.must;
    if ((v.stray || v.missing) && bad++ < 5)
      ADD_FAILURE() << "triangle " << i << " " << text(o[0]) << " " << text(o[1]) << " " << text(o[2]) << ": "
                    << v.lit << " lit, " << v.stray << " stray, " << v.missing << " missing; " << v.first;
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(lit_total, 100000);
  EXPECT_GT(must, 50000);
  expect_conservation(r.stats());
  EXPECT_GT(r.stats().clip.dropped_nonfinite, 100u);
}

// glFrustum(-1, 1, -1, 1, 1, 10): clip = (x, y, -11/9 z - 20/9, -z). Triangles
// with z in [-12, 5] cross the near plane and the eye plane (w = -z <= 0).
TEST(Hostile, TrianglesCrossingTheEyePlane) {
  HostileRig r(64, 64);
  r.viewport(0, 0, 64, 64);
  r.rig.feed(CallId::glMatrixMode, {GL_PROJECTION});
  r.rig.feed(CallId::glFrustum, {-1, 1, -1, 1, 1, 10});
  r.rig.feed(CallId::glMatrixMode, {GL_MODELVIEW});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0, 1);
  int bad = 0, must = 0, behind = 0;
  for (int i = 0; i < 3000; ++i) {
    H o[3];
    for (H& q : o) {
      q = {uni(rng) * 16 - 8, uni(rng) * 16 - 8, uni(rng) * 17 - 12, 1};
      if (i % 7 == 0) q.z = 1e-7 * (uni(rng) - 0.5);  // w = -z within 1e-7 of zero
    }
    behind += o[0].z > 0 || o[1].z > 0 || o[2].z > 0;
    r.draw(GL_TRIANGLES, {o[0], o[1], o[2]});
    const auto clip = [](const H& q) { return H{q.x, q.y, -11.0 / 9 * q.z - 20.0 / 9, -q.z}; };
    const Verdict v = r.judge(clip(o[0]), clip(o[1]), clip(o[2]), true);
    must += v.must;
    if ((v.stray || v.missing) && bad++ < 5)
      ADD_FAILURE() << "triangle " << i << " " << text(o[0]) << " " << text(o[1]) << " " << text(o[2]) << ": "
                    << v.lit << " lit, " << v.stray << " stray, " << v.missing << " missing; " << v.first;
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(behind, 1500);
  EXPECT_GT(must, 200000);
  expect_conservation(r.stats());
}

// Degenerate triangles light nothing and are counted: repeated vertices,
// exactly collinear vertices on the 1/256 grid (zero snapped area), and
// collinear vertices off the grid (a sliver within 1/512 px of the line at
// most, so nothing farther than 0.01 px from the segment).
TEST(Hostile, DegenerateAndCollinear) {
  HostileRig r(64, 64, true);
  r.viewport(0, 0, 64, 64);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> uni(0, 1);
  for (int i = 0; i < 1000; ++i) {
    // Inside the window (no clipping): a in [16, 48], c = a + k d, |k d| <= 15.
    const double ax = std::round((16 + uni(rng) * 32) * 256) / 256, ay = std::round((16 + uni(rng) * 32) * 256) / 256;
    const double dx = std::round((uni(rng) - 0.5) * 10 * 256) / 256, dy = std::round((uni(rng) - 0.5) * 10 * 256) / 256;
    const int k = 1 + static_cast<int>(uni(rng) * 3);
    const H a{ax, ay, 0, 1}, b{ax + dx, ay + dy, 0, 1}, c{ax + k * dx, ay + k * dy, 0, 1};
    const uint64_t before = r.stats().setup.zero_area;
    r.draw(GL_TRIANGLES, {a, b, c});
    r.draw(GL_TRIANGLES, {a, a, c});
    r.draw(GL_TRIANGLES, {b, b, b});
    int lit = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) lit += r.lit(x, y);
    EXPECT_EQ(lit, 0) << i;
    EXPECT_EQ(r.stats().setup.zero_area - before, 3u) << i;
  }
  // Off the grid: lit pixels lie on the segment (their centre within 0.01 px).
  int lit_total = 0;
  for (int i = 0; i < 1000; ++i) {
    const double ax = uni(rng) * 64, ay = uni(rng) * 64, dx = (uni(rng) - 0.5) * 30, dy = (uni(rng) - 0.5) * 30;
    const double t = uni(rng);
    const H a{ax, ay, 0, 1}, b{ax + t * dx, ay + t * dy, 0, 1}, c{ax + dx, ay + dy, 0, 1};
    r.draw(GL_TRIANGLE_FAN, {a, b, c, a});
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        if (!r.lit(x, y)) continue;
        ++lit_total;
        const double gx = x + 0.5, gy = 63.5 - y;
        const double len2 = dx * dx + dy * dy;
        const double s = std::clamp(((gx - ax) * dx + (gy - ay) * dy) / len2, 0.0, 1.0);
        const double dist = std::hypot(ax + s * dx - gx, ay + s * dy - gy);
        EXPECT_LT(dist, 0.01) << "triangle " << i << " pixel " << x << "," << y;
      }
  }
  RecordProperty("collinear_off_grid_lit", lit_total);
  expect_conservation(r.stats());
}

// NaN and Inf in the normal, colour and texture coordinate leave the
// coverage unchanged (the depth buffer shows it, whatever the colour
// became), lit or not, clipped or not.
TEST(Hostile, NonFiniteAttributes) {
  HostileRig r(64, 64, true);
  r.viewport(0, 0, 64, 64);
  r.rig.feed(CallId::glEnable, {GL_DEPTH_TEST});
  r.rig.feed(CallId::glDepthFunc, {GL_ALWAYS});
  const auto depth_image = [&] { return std::vector<uint32_t>(r.rig.pipe.depth().data, r.rig.pipe.depth().data + 64 * 64); };
  const double bad[] = {kNaN, kInf, -kInf, 1e39, -1e39, 3e38};
  const std::vector<H> tris[] = {{{5, 5, 0, 1}, {60, 9, 0, 1}, {20, 58, 0, 1}},
                                 {{-40, 5, 0.5, 1}, {90, 20, -0.5, 1}, {30, 100, 0, 1}}};  // clipped
  for (int lighting = 0; lighting < 2; ++lighting) {
    r.rig.feed(lighting ? CallId::glEnable : CallId::glDisable, {GL_LIGHTING});
    r.rig.feed(CallId::glEnable, {GL_LIGHT0});
    r.rig.feed(CallId::glLightModeli, {GL_LIGHT_MODEL_TWO_SIDE, double(lighting)});
    r.rig.feed(lighting ? CallId::glEnable : CallId::glDisable, {GL_COLOR_MATERIAL});
    for (const auto& tri : tris) {
      r.rig.feed(CallId::glClear, {GL_DEPTH_BUFFER_BIT});
      r.rig.feed(CallId::glNormal3f, {0, 0, 1});
      r.rig.feed(CallId::glColor4f, {1, 1, 1, 1});
      r.rig.feed(CallId::glTexCoord4f, {0, 0, 0, 1});
      r.draw(GL_TRIANGLES, tri);
      const std::vector<uint32_t> clean = depth_image();
      int covered = 0;
      for (uint32_t d : clean) covered += d != kDepthMax;
      ASSERT_GT(covered, 500);
      for (double x : bad) {
        for (int attr = 0; attr < 3; ++attr) {
          r.rig.feed(CallId::glClear, {GL_DEPTH_BUFFER_BIT});
          r.rig.feed(CallId::glNormal3f, {0, 0, 1});
          r.rig.feed(CallId::glColor4f, {1, 1, 1, 1});
          r.rig.feed(CallId::glTexCoord4f, {0, 0, 0, 1});
          r.rig.feed(CallId::glClear, {GL_COLOR_BUFFER_BIT});
          r.rig.feed(CallId::glBegin, {GL_TRIANGLES});
          for (size_t k = 0; k < 3; ++k) {
            if (k == 1) {
              if (attr == 0) r.rig.feed(CallId::glNormal3f, {x, 0, x});
              if (attr == 1) r.rig.feed(CallId::glColor4f, {x, -x, x, x});
              if (attr == 2) r.rig.feed(CallId::glTexCoord4f, {x, x, x, x});
            }
            r.rig.feed(CallId::glVertex4d, {tri[k].x, tri[k].y, tri[k].z, tri[k].w});
          }
          r.rig.feed(CallId::glEnd);
          EXPECT_EQ(depth_image(), clean) << "lighting " << lighting << " attribute " << attr << " value " << x;
        }
      }
    }
  }
  expect_conservation(r.stats());
}

// Empty, tiny and huge viewports, and viewports off the window.
TEST(Hostile, Viewports) {
  const H big[3] = {{-3, -3, 0, 1}, {5, -3, 0, 1}, {-3, 5, 0, 1}};  // covers all of NDC [-1, 1]^2
  {
    HostileRig r(16, 16);
    r.viewport(5, 7, 1, 1);  // one pixel: GL (5, 7) = device (5, 8)
    r.draw(GL_TRIANGLES, {big[0], big[1], big[2]});
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) EXPECT_EQ(r.lit(x, y), x == 5 && y == 8) << x << "," << y;
    for (const auto& [w, h] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 9}}) {
      r.viewport(3, 3, w, h);
      r.draw(GL_TRIANGLES, {big[0], big[1], big[2]});
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) EXPECT_FALSE(r.lit(x, y)) << w << "x" << h << " " << x << "," << y;
    }
    // Partly and entirely off the window.
    for (const auto& [vx, vy] : {std::pair{-10, -10}, std::pair{10, 12}, std::pair{-100, 3}, std::pair{40, 40}}) {
      r.viewport(vx, vy, 20, 20);
      r.draw(GL_TRIANGLES, {big[0], big[1], big[2]});
      const Verdict v = r.judge(big[0], big[1], big[2], true);
      EXPECT_EQ(v.stray + v.missing, 0) << vx << "," << vy << ": " << v.first;
    }
    expect_conservation(r.stats());
  }
  // The largest viewport (16384) on a small window, at offsets that put the
  // window in its middle, near its corner, and past it (the llvmpipe
  // single-tile overflow case of MESA_RULES.md section 3 among them: one
  // vertex in the first tile, the others thousands of pixels off).
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(0, 1);
  HostileRig r(256, 192);
  int bad = 0, must = 0;
  for (const auto& [vx, vy] : {std::pair{0, 0}, std::pair{-8000, -8000}, std::pair{-16000, 100}, std::pair{-8100, -16300},
                               std::pair{-30, -16190}}) {
    r.viewport(vx, vy, 20000, 16384);  // clamped to 16384 by the front end
    for (int i = 0; i < 40; ++i) {
      // NDC of the window's corner (0, 0) and of (256, 192).
      const double u0 = 2.0 * (0 - vx) / 16384 - 1, v0 = 2.0 * (0 - vy) / 16384 - 1;
      const double u1 = 2.0 * (256 - vx) / 16384 - 1, v1 = 2.0 * (192 - vy) / 16384 - 1;
      H t[3];
      t[0] = {u0 + uni(rng) * (u1 - u0) * 0.25, v0 + uni(rng) * (v1 - v0) * 0.25, 0, 1};  // in the first tile area
      for (int k = 1; k < 3; ++k) t[k] = {uni(rng) * 2 - 1, uni(rng) * 2 - 1, 0, 1};    // anywhere in the viewport
      r.draw(GL_TRIANGLES, {t[0], t[1], t[2]});
      const Verdict v = r.judge(t[0], t[1], t[2], true);
      must += v.must;
      if ((v.stray || v.missing) && bad++ < 5)
        ADD_FAILURE() << "viewport " << vx << "," << vy << " triangle " << text(t[0]) << text(t[1]) << text(t[2])
                      << ": " << v.lit << " lit " << v.stray << " stray " << v.missing << " missing; " << v.first;
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(must, 50000);
}

// A 16384 x 16384 window (the largest, GL_MAX_VIEWPORT_DIMS; 2 GiB of
// colour and depth): small red triangles at its four corners and a green
// sliver along its whole diagonal land where the reference says, and
// nowhere else (the fragment count equals the pixels found where they may be).
TEST(Hostile, LargestWindow) {
  constexpr int kBig = 16384;
  HostileRig r(kBig, kBig, true);
  r.viewport(0, 0, kBig, kBig);
  const auto clip = [](const H& q) { return H{q.x / (kBig / 2) - 1, q.y / (kBig / 2) - 1, 0, 1}; };
  const auto draw = [&](const H& a, const H& b, const H& c) {
    r.rig.feed(CallId::glBegin, {GL_TRIANGLES});
    for (const H& p : {a, b, c}) r.rig.feed(CallId::glVertex2d, {p.x, p.y});
    r.rig.feed(CallId::glEnd);
  };
  struct Box {
    int x0, y0, x1, y1;  // GL coordinates to scan
  };
  const struct {
    H a, b, c;
    Box box;
  } cases[] = {
      {{0.2, 0.3, 0, 1}, {5.7, 0.1, 0, 1}, {0.4, 6.2, 0, 1}, {0, 0, 8, 8}},
      {{kBig - 0.2, kBig - 0.3, 0, 1}, {kBig - 6.5, kBig - 0.1, 0, 1}, {kBig - 0.4, kBig - 5.9, 0, 1},
       {kBig - 8, kBig - 8, kBig, kBig}},
      {{kBig - 0.5, 0.5, 0, 1}, {kBig - 7.25, 0.5, 0, 1}, {kBig - 0.5, 7.75, 0, 1}, {kBig - 8, 0, kBig, 8}},
      {{0.5, kBig - 0.5, 0, 1}, {7.5, kBig - 0.5, 0, 1}, {0.5, kBig - 7.5, 0, 1}, {0, kBig - 8, 8, kBig}},
  };
  r.rig.feed(CallId::glColor3f, {1, 0, 0});
  for (const auto& k : cases) {
    const uint64_t before = r.stats().raster.fragments;
    draw(k.a, k.b, k.c);
    const Reference ref(clip(k.a), clip(k.b), clip(k.c), {0, 0, kBig, kBig}, kBig);
    uint64_t lit = 0;
    for (int gy = k.box.y0; gy < k.box.y1; ++gy)
      for (int gx = k.box.x0; gx < k.box.x1; ++gx) {
        const int dy = kBig - 1 - gy;
        const bool on = r.lit(gx, dy);
        lit += on;
        if (on) EXPECT_TRUE(ref.may(gx, dy)) << gx << "," << gy;
        else EXPECT_FALSE(ref.must(gx, dy)) << gx << "," << gy;
      }
    EXPECT_GT(lit, 5u);
    EXPECT_EQ(r.stats().raster.fragments - before, lit);
  }
  // The diagonal sliver (0, 0.25), (16384, 16383.75), (0, 1.75): 1.5 px
  // tall at x = 0, tapering to nothing at the far corner; 12288 px^2.
  r.rig.feed(CallId::glColor3f, {0, 1, 0});
  const uint64_t before = r.stats().raster.fragments;
  const H a{0, 0.25, 0, 1}, b{kBig, kBig - 0.25, 0, 1}, c{0, 1.75, 0, 1};
  draw(a, b, c);
  const Reference ref(clip(a), clip(b), clip(c), {0, 0, kBig, kBig}, kBig);
  uint64_t lit = 0, must = 0;
  int bad = 0;
  for (int gy = 0; gy < kBig; ++gy)
    for (int gx = std::max(0, gy - 4); gx < std::min(kBig, gy + 4); ++gx) {
      const int dy = kBig - 1 - gy;
      const bool on = r.lit_green(gx, dy);
      lit += on;
      must += ref.must(gx, dy);
      if (((on && !ref.may(gx, dy)) || (!on && ref.must(gx, dy))) && bad++ < 5)
        ADD_FAILURE() << "pixel " << gx << "," << gy << (on ? " lit" : " not lit");
    }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(lit, 12000u);
  EXPECT_GT(must, 8000u);
  EXPECT_EQ(r.stats().raster.fragments - before, lit);
  RecordProperty("window", "16384x16384");
}

// Random draws in every mode with hostile vertices and random state
// (culling, polygon modes, depth, blending, flat shading, wide lines and
// points): nothing may crash or trip the sanitizers, and the stats balance.
TEST(Hostile, RandomDrawsInEveryModeAndState) {
  HostileRig r(40, 32);
  r.viewport(0, 0, 40, 32);
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> uni(0, 1);
  const double hostile[] = {kNaN, kInf, -kInf, 0.0, 1e-40, 1e-30, 1e20, -1e20, 3e38, FLT_MAX, 1e39, -1e6};
  const GLenum modes[] = {GL_POINTS,         GL_LINES,        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                          GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,     GL_QUAD_STRIP, GL_POLYGON};
  for (int i = 0; i < 3000; ++i) {
    const auto pick = [&](std::initializer_list<double> v) { return *(v.begin() + static_cast<size_t>(uni(rng) * v.size())); };
    r.rig.feed(uni(rng) < 0.3 ? CallId::glEnable : CallId::glDisable, {GL_CULL_FACE});
    r.rig.feed(CallId::glCullFace, {pick({GL_FRONT, GL_BACK, GL_FRONT_AND_BACK})});
    r.rig.feed(CallId::glPolygonMode, {GL_FRONT_AND_BACK, pick({GL_FILL, GL_FILL, GL_LINE, GL_POINT})});
    r.rig.feed(uni(rng) < 0.5 ? CallId::glEnable : CallId::glDisable, {GL_DEPTH_TEST});
    r.rig.feed(uni(rng) < 0.5 ? CallId::glEnable : CallId::glDisable, {GL_BLEND});
    r.rig.feed(uni(rng) < 0.3 ? CallId::glEnable : CallId::glDisable, {GL_LIGHTING});
    r.rig.feed(CallId::glEnable, {GL_LIGHT0});
    r.rig.feed(CallId::glShadeModel, {pick({GL_FLAT, GL_SMOOTH})});
    r.rig.feed(CallId::glLineWidth, {pick({1, 2.5, 7, 255})});
    r.rig.feed(CallId::glPointSize, {pick({1, 3, 64, 255})});
    const GLenum mode = modes[static_cast<size_t>(uni(rng) * std::size(modes))];
    r.rig.feed(CallId::glBegin, {double(mode)});
    for (int k = static_cast<int>(uni(rng) * 9); k > 0; --k) {
      H q{uni(rng) * 4 - 2, uni(rng) * 4 - 2, uni(rng) * 4 - 2, uni(rng) * 3 - 1};
      for (double* c : {&q.x, &q.y, &q.z, &q.w})
        if (uni(rng) < 0.15) *c = hostile[static_cast<size_t>(uni(rng) * std::size(hostile))];
      r.rig.feed(CallId::glNormal3f, {uni(rng) < 0.1 ? kNaN : uni(rng), 1, 0});
      r.rig.feed(CallId::glColor4f, {uni(rng) < 0.1 ? kInf : uni(rng), uni(rng) * 2 - 0.5, 1, uni(rng)});
      r.rig.feed(CallId::glVertex4d, {q.x, q.y, q.z, q.w});
    }
    r.rig.feed(CallId::glEnd);
  }
  const PipelineStats s = r.stats();
  EXPECT_GE(s.setup.lines_in, s.setup.lines_out);
  EXPECT_GE(s.setup.points_in, s.setup.points_out);
  EXPECT_GT(s.setup.lines_out, 100u);
  EXPECT_GT(s.setup.points_out, 100u);
  EXPECT_GT(s.setup.triangles_out, 300u);
  EXPECT_GT(s.clip.dropped_nonfinite, 100u);
}

// The setup's drop counters are described as triangles ("setup.zero_area:
// triangles dropped: zero area after snapping", likewise out_of_range and
// empty_bounds), but setup_line and setup_point increment them too, so a
// frame with lines or points reports dropped triangles that never existed
// and setup.triangles_in no longer equals what left plus what was dropped.
// Here, no triangle at all: a zero-length line (got zero_area 1), and a
// line and a point inside the view volume but outside the scissor
// rectangle (got empty_bounds 2). Fixed: lines and points have their own
// drop counters (setup_core.cpp).
TEST(Hostile, LineAndPointDropsAreNotCountedAsTriangles) {
  HostileRig r(32, 32, true);
  r.viewport(0, 0, 32, 32);
  r.draw(GL_LINES, {{5, 5, 0, 1}, {5, 5, 0, 1}});
  r.rig.feed(CallId::glEnable, {GL_SCISSOR_TEST});
  r.rig.feed(CallId::glScissor, {0, 0, 4, 4});
  r.draw(GL_LINES, {{10, 20, 0, 1}, {25, 22, 0, 1}});
  r.draw(GL_POINTS, {{20, 20, 0, 1}});
  const PipelineStats s = r.stats();
  ASSERT_EQ(s.setup.lines_in, 2u);
  ASSERT_EQ(s.setup.points_in, 1u);
  EXPECT_EQ(s.setup.triangles_in, 0u);
  EXPECT_EQ(s.setup.zero_area, 0u);
  EXPECT_EQ(s.setup.out_of_range, 0u);
  EXPECT_EQ(s.setup.empty_bounds, 0u);
}

}  // namespace
}  // namespace gfx::ptest
