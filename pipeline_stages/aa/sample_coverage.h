// Exact coverage of point samples at sub-pixel positions by a set-up
// primitive: the primitive's 64-bit edge functions evaluated at sample
// positions on a 1/512 pixel grid (twice the setup's 1/256), with the same
// ownership of samples exactly on an edge as the pixel-centre rasterizer,
// so shared edges stay watertight at every sample.
//
// With raw(X, Y) the unbiased edge function (setup folds the fill bias into
// c: E = raw - 1 + owned), a sample at (X + ox/2, Y + oy/2) in setup units
// is inside when 2 raw + a ox + b oy > 0, or = 0 on an owned edge; that is
// base + d > 0 with base = 2 E + 2 - owned and d = a ox + b oy.
// Products stay below 2^62 within the guard band (setup_core.h).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "aa/sample_pattern.h"
#include "setup/setup_core.h"

namespace gfx {

// Whether setup gave the edge (a, b) the samples exactly on it.
inline bool edge_owned(const EdgeFunction& e, FillConvention fill) {
  return e.a > 0 || (e.a == 0 && (fill == FillConvention::BottomLeft ? e.b < 0 : e.b > 0));
}

class SampleCoverage {
 public:
  enum class Cover { Out, Partial, In };

  SampleCoverage(const SetupTriangle& t, const SamplePattern& p, FillConvention fill) : n_(t.num_edges) {
    for (int k = 0; k < n_; ++k) {
      Edge& e = edge_[k];
      e.fn = t.edge[k];
      e.bias = 2 - (edge_owned(e.fn, fill) ? 1 : 0);
      e.d.resize(p.at.size());
      e.dmin = INT64_MAX;
      e.dmax = INT64_MIN;
      for (size_t s = 0; s < p.at.size(); ++s) {
        e.d[s] = e.fn.a * p.at[s].x + e.fn.b * p.at[s].y;
        e.dmin = std::min(e.dmin, e.d[s]);
        e.dmax = std::max(e.dmax, e.d[s]);
      }
    }
  }

  // Every sample of the w x h pixels at (x, y) out, in, or some of each.
  Cover classify(int x, int y, int w, int h) const {
    bool all_in = true;
    for (int k = 0; k < n_; ++k) {
      const Edge& e = edge_[k];
      const int64_t b = base(e, x, y);
      const int64_t sx = 2 * e.fn.a * kFixedOne * (w - 1), sy = 2 * e.fn.b * kFixedOne * (h - 1);
      const int64_t hi = b + std::max<int64_t>(0, sx) + std::max<int64_t>(0, sy) + e.dmax;
      if (hi <= 0) return Cover::Out;
      const int64_t lo = b + std::min<int64_t>(0, sx) + std::min<int64_t>(0, sy) + e.dmin;
      all_in = all_in && lo > 0;
    }
    return all_in ? Cover::In : Cover::Partial;
  }

  // Coverage of samples [first, first + 16) of pixel (x, y) as a 16-bit mask.
  uint16_t mask16(int x, int y, int first, int count) const {
    uint32_t m = (count >= 16 ? 0xFFFFu : ((1u << count) - 1));
    for (int k = 0; k < n_ && m; ++k) {
      const Edge& e = edge_[k];
      const int64_t b = base(e, x, y);
      uint32_t em = 0;
      for (int s = 0; s < count && s < 16; ++s) em |= static_cast<uint32_t>(b + e.d[first + s] > 0) << s;
      m &= em;
    }
    return static_cast<uint16_t>(m);
  }

 private:
  struct Edge {
    EdgeFunction fn;
    int64_t bias;
    std::vector<int64_t> d;
    int64_t dmin, dmax;
  };
  static int64_t base(const Edge& e, int x, int y) { return 2 * e.fn.at(x, y) + e.bias; }

  int n_;
  Edge edge_[4];
};

}  // namespace gfx
