// Reference geometry for the coverage tests: which pixels a tiled region
// must cover exactly once, must not cover, or may cover (samples on, or
// within a tolerance of, the region's outline), and a hit counter that
// compares a frame with that reference.
//
// The outline is a simple polygon (the union of a mesh's triangles). In
// exact mode (integer or on-grid coordinates) only samples exactly on the
// outline are "either"; with a band, samples within `band` of it are.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace gfx::ptest {

template <class T>
struct Pt {
  T x, y;
};

// Twice the signed area of (a, b, c): > 0 counter-clockwise in a y-up frame.
// Exact for int64 coordinates below 2^30 in magnitude, and for doubles whose
// products fit in 53 bits.
template <class T>
T orient(const Pt<T>& a, const Pt<T>& b, const Pt<T>& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

enum class Expect : uint8_t { Zero, One, Either };

template <class T>
bool on_segment(const Pt<T>& a, const Pt<T>& b, const Pt<T>& s) {
  return orient(a, b, s) == 0 && std::min(a.x, b.x) <= s.x && s.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= s.y && s.y <= std::max(a.y, b.y);
}

inline double segment_distance(const Pt<double>& a, const Pt<double>& b, const Pt<double>& s) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((s.x - a.x) * dx + (s.y - a.y) * dy) / len2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  const double ex = a.x + t * dx - s.x, ey = a.y + t * dy - s.y;
  return std::sqrt(ex * ex + ey * ey);
}

// Classifies samples of one row at a time against a closed polygon, looking
// only at the outline edges whose y range (widened by `band`) holds the row,
// so that outlines of thousands of edges stay cheap.
template <class T>
class RegionClassifier {
 public:
  explicit RegionClassifier(const std::vector<Pt<T>>& poly, double band = 0) : poly_(poly), band_(band) {}

  void set_row(T y) {
    y_ = y;
    edges_.clear();
    for (size_t i = 0; i < poly_.size(); ++i) {
      const Pt<T>& a = poly_[i];
      const Pt<T>& b = poly_[(i + 1) % poly_.size()];
      if (static_cast<double>(std::min(a.y, b.y)) - band_ <= static_cast<double>(y) &&
          static_cast<double>(y) <= static_cast<double>(std::max(a.y, b.y)) + band_)
        edges_.push_back(i);
    }
  }

  // Either on (or within the band of) the outline, or inside by the winding
  // number, or outside.
  Expect at(T x) const {
    const Pt<T> s{x, y_};
    int wn = 0;
    for (size_t i : edges_) {
      const Pt<T>& a = poly_[i];
      const Pt<T>& b = poly_[(i + 1) % poly_.size()];
      if (on_segment(a, b, s)) return Expect::Either;
      if (band_ > 0 && within_band(a, b, s)) return Expect::Either;
      if (a.y <= s.y) {
        if (b.y > s.y && orient(a, b, s) > 0) ++wn;
      } else if (b.y <= s.y && orient(a, b, s) < 0) {
        --wn;
      }
    }
    return wn != 0 ? Expect::One : Expect::Zero;
  }

 private:
  bool within_band(const Pt<T>& a, const Pt<T>& b, const Pt<T>& s) const {
    const double sx = static_cast<double>(s.x);
    if (sx < static_cast<double>(std::min(a.x, b.x)) - band_ || sx > static_cast<double>(std::max(a.x, b.x)) + band_)
      return false;
    const Pt<double> ad{static_cast<double>(a.x), static_cast<double>(a.y)},
        bd{static_cast<double>(b.x), static_cast<double>(b.y)}, sd{sx, static_cast<double>(s.y)};
    return segment_distance(ad, bd, sd) <= band_;
  }

  const std::vector<Pt<T>>& poly_;
  double band_;
  T y_{};
  std::vector<size_t> edges_;
};

// Hits per pixel compared with a reference; keeps the first few offences.
struct CoverageReport {
  uint64_t checked = 0, ones = 0, holes = 0, doubles = 0, strays = 0;
  std::vector<std::string> first;
  bool ok() const { return holes == 0 && doubles == 0 && strays == 0; }
  void note(const char* what, int x, int y, int n) {
    if (first.size() < 6) {
      std::ostringstream s;
      s << what << " at device (" << x << "," << y << ") hits " << n;
      first.push_back(s.str());
    }
  }
  std::string text() const {
    std::ostringstream s;
    s << "checked " << checked << " holes " << holes << " doubles " << doubles << " strays " << strays;
    for (const auto& f : first) s << "; " << f;
    return s.str();
  }
};

// hits(x, y) -> count; expect(x, y) -> reference; over [x0, x1) x [y0, y1).
inline CoverageReport compare_coverage(int x0, int y0, int x1, int y1, const std::function<int(int, int)>& hits,
                                       const std::function<Expect(int, int)>& expect) {
  CoverageReport r;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int n = hits(x, y);
      ++r.checked;
      if (n > 1) {
        ++r.doubles;
        r.note("double hit", x, y, n);
        continue;
      }
      switch (expect(x, y)) {
        case Expect::One:
          ++r.ones;
          if (n != 1) {
            ++r.holes;
            r.note("hole", x, y, n);
          }
          break;
        case Expect::Zero:
          if (n != 0) {
            ++r.strays;
            r.note("stray", x, y, n);
          }
          break;
        case Expect::Either:
          break;
      }
    }
  return r;
}

}  // namespace gfx::ptest
