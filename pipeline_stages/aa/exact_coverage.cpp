#include "aa/exact_coverage.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "aa/sample_coverage.h"
#include "common/draw_rects.h"
#include "common/unorm.h"

namespace gfx {
namespace {

struct Pt {
  double x, y;  // pixels, device coordinates (pixel (px, py) is the square [px - 1/2, px + 1/2) x ...)
};
using Poly = std::vector<Pt>;

double area(const Poly& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Pt& u = p[i];
    const Pt& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return std::fabs(a) * 0.5;
}

Pt centroid(const Poly& p) {
  double cx = 0, cy = 0, a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Pt& u = p[i];
    const Pt& v = p[(i + 1) % p.size()];
    const double c = u.x * v.y - v.x * u.y;
    a += c;
    cx += (u.x + v.x) * c;
    cy += (u.y + v.y) * c;
  }
  if (a == 0) return p.front();
  return {cx / (3 * a), cy / (3 * a)};
}

// A half-plane f(x, y) = a x + b y + c >= 0 (in pixels).
struct Half {
  double a, b, c;
  double at(const Pt& p) const { return a * p.x + b * p.y + c; }
};

// Sutherland-Hodgman: the part of `in` where h >= 0 (keep = true) or <= 0.
void clip(const Poly& in, const Half& h, bool keep, Poly& out) {
  out.clear();
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const Pt& p = in[i];
    const Pt& q = in[(i + 1) % n];
    double fp = h.at(p), fq = h.at(q);
    if (!keep) {
      fp = -fp;
      fq = -fq;
    }
    if (fp >= 0) out.push_back(p);
    if ((fp >= 0) != (fq >= 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t});
    }
  }
  if (out.size() < 3) out.clear();
}

// The primitive's edges as half-planes in pixels, without setup's fill
// bias (a boundary has no area).
int halves(const SetupTriangle& t, FillConvention fill, Half* h) {
  for (int k = 0; k < t.num_edges; ++k) {
    const EdgeFunction& e = t.edge[k];
    const int64_t raw = e.c + 1 - (edge_owned(e, fill) ? 1 : 0);
    h[k] = {static_cast<double>(e.a) * kFixedOne, static_cast<double>(e.b) * kFixedOne, static_cast<double>(raw)};
  }
  return t.num_edges;
}

// Whether the square of pixel (px, py) is inside all half-planes (1),
// outside one (-1), or crossed (0).
int classify_square(const Half* h, int n, int px, int py) {
  bool inside = true;
  for (int k = 0; k < n; ++k) {
    const double c = h[k].a * px + h[k].b * py + h[k].c;
    const double reach = 0.5 * (std::fabs(h[k].a) + std::fabs(h[k].b));
    if (c + reach <= 0) return -1;
    if (c - reach < 0) inside = false;
  }
  return inside ? 1 : 0;
}

Poly square(int px, int py) {
  const double x = px, y = py;
  return {{x - 0.5, y - 0.5}, {x + 0.5, y - 0.5}, {x + 0.5, y + 0.5}, {x - 0.5, y + 0.5}};
}

void color_at(const SetupTriangle& t, const Pt& p, float* rgba) {
  if (t.flat) {
    for (int i = 0; i < 4; ++i) rgba[i] = t.flat_rgba[i] / 255.0f;
    return;
  }
  const auto ev = [&](const AttribPlane& a) { return a.dady * p.y + (a.dadx * p.x + a.a0); };
  const double rw = 1.0 / ev(t.inv_w);
  for (int i = 0; i < 4; ++i) rgba[i] = static_cast<float>(std::clamp(ev(t.color_over_w[i]) * rw, 0.0, 1.0));
}

// Per pixel: the part of the square still uncovered, and the colour
// gathered so far (weighted by area).
struct PixelState {
  enum : uint8_t { Whole, Pieces, Done } kind = Whole;
  std::vector<Poly> pieces;
  double acc[4] = {0, 0, 0, 0};
};

class Renderer {
 public:
  Renderer(int w, int h, FillConvention fill, AaStats& s)
      : w_(w), h_(h), fill_(fill), px_(static_cast<size_t>(w) * h), stats_(s) {}

  void prim(const AaPrim& p) {
    const PixelRect r = intersect(p.t.bounds, intersect(p.rect, PixelRect{0, 0, w_, h_}));
    Half hs[4];
    const int n = halves(p.t, fill_, hs);
    for (int py = r.y0; py < r.y1; ++py)
      for (int px = r.x0; px < r.x1; ++px) {
        PixelState& s = px_[static_cast<size_t>(py) * w_ + px];
        if (s.kind == PixelState::Done) continue;
        if (s.kind == PixelState::Whole) {
          const int c = classify_square(hs, n, px, py);
          if (c < 0) continue;
          if (c > 0) {
            float col[4];
            color_at(p.t, Pt{static_cast<double>(px), static_cast<double>(py)}, col);
            for (int i = 0; i < 4; ++i) s.acc[i] += col[i];
            s.kind = PixelState::Done;
            continue;
          }
          s.kind = PixelState::Pieces;
          s.pieces.assign(1, square(px, py));
        }
        std::vector<Poly> left;
        for (Poly& piece : s.pieces) {
          Poly rest = std::move(piece);
          for (int k = 0; k < n && !rest.empty(); ++k) {
            ++stats_.polygon_clips;
            clip(rest, hs[k], false, tmp_);
            if (area(tmp_) > 1e-13) left.push_back(tmp_);
            clip(rest, hs[k], true, tmp_);
            rest.swap(tmp_);
          }
          if (rest.empty()) continue;
          const double a = area(rest);
          float c[4];
          color_at(p.t, centroid(rest), c);
          for (int i = 0; i < 4; ++i) s.acc[i] += a * c[i];
        }
        s.pieces = std::move(left);
        if (s.pieces.empty()) s.kind = PixelState::Done;
      }
  }

  void clear(const AaClear& c) {
    if (!c.color) return;
    const PixelRect r = intersect(c.rect, PixelRect{0, 0, w_, h_});
    for (int py = r.y0; py < r.y1; ++py)
      for (int px = r.x0; px < r.x1; ++px) {
        PixelState& s = px_[static_cast<size_t>(py) * w_ + px];
        if (s.kind == PixelState::Done) continue;
        double a = 1;
        if (s.kind == PixelState::Pieces) {
          a = 0;
          for (const Poly& piece : s.pieces) a += area(piece);
        }
        for (int i = 0; i < 4; ++i) s.acc[i] += a * (c.rgba[i] / 255.0);
        s.pieces.clear();
        s.kind = PixelState::Done;
      }
  }

  void write(const ColorSurface& out) {
    for (int py = 0; py < std::min(h_, out.height); ++py)
      for (int px = 0; px < std::min(w_, out.width); ++px) {
        const PixelState& s = px_[static_cast<size_t>(py) * w_ + px];
        uint8_t* o = out.pixel(px, py);
        for (int i = 0; i < 4; ++i) o[i] = float_to_unorm8(static_cast<float>(std::clamp(s.acc[i], 0.0, 1.0)));
        ++stats_.pixels_resolved;
      }
  }

 private:
  int w_, h_;
  FillConvention fill_;
  std::vector<PixelState> px_;
  Poly tmp_;
  AaStats& stats_;
};

}  // namespace

void ExactCoverage::render(const AaFrame& frame, FillConvention fill, const ColorSurface& out, AaStats& stats) {
  Renderer r(out.width, out.height, fill, stats);
  const auto& cmds = frame.commands();
  for (auto it = cmds.rbegin(); it != cmds.rend(); ++it) {
    if (const AaPrim* p = std::get_if<AaPrim>(&*it)) r.prim(*p);
    else r.clear(std::get<AaClear>(*it));
  }
  r.write(out);
  ++stats.exact_frames;
}

double ExactCoverage::pixel_coverage(const SetupTriangle& t, FillConvention fill, const PixelRect& rect, int px,
                                     int py) {
  if (px < rect.x0 || px >= rect.x1 || py < rect.y0 || py >= rect.y1) return 0;
  Half hs[4];
  const int n = halves(t, fill, hs);
  Poly rest = square(px, py), tmp;
  for (int k = 0; k < n && !rest.empty(); ++k) {
    clip(rest, hs[k], true, tmp);
    rest.swap(tmp);
  }
  return rest.empty() ? 0 : area(rest);
}

}  // namespace gfx
