// Edge-walking rasterization (scanline polygon fill, seeds/004; the edge
// walking of Cui/Chen/Zhou, seeds/001): each scanline's span runs from the
// left edges to the right edges, and the walk steps every edge's crossing
// from one scanline to the next with additions only.
//
// Sub-pixel exact span ends: an edge E = a X + b Y + c (fill bias in c)
// bounds row y's pixels by E(x, y) >= 0, i.e. A (x - x0) + R >= 0 with
// A = 256 a and R = E(x0, y). An edge with the interior to its right
// (a > 0) gives x >= x0 - floor(R / A), one with a < 0 gives
// x <= x0 + floor(R / -A), a horizontal one (a = 0) keeps or empties the
// whole row. floor(R / |A|) is kept as a quotient and a remainder that the
// step R += 256 b per row updates like a DDA's error term, so the span ends
// are the same integers the edge functions give: the coverage is the tiled
// walk's pixel for pixel. The breakpoint (the middle vertex where the left
// or right side changes edges) needs no special case: both edges of the
// two-edge side are stepped and the tighter one bounds the span, which is
// the active one on that row.
#pragma once

#include <limits>

#include "raster/span_raster.h"

namespace gfx {

struct EdgeWalkStats {
  uint64_t triangles = 0;
  uint64_t rows = 0;         // scanlines stepped (bounding-box rows)
  uint64_t spans = 0;        // rows with at least one pixel
  uint64_t span_pixels = 0;  // pixels of all spans
  EmitTally out;
};

// floor(N / d) for N stepped by a constant, with additions only.
struct FloorStepper {
  int64_t q = 0, r = 0, d = 1, dq = 0, dr = 0;
  void init(int64_t n, int64_t divisor, int64_t step) {
    d = divisor;
    q = floor_div(n, d);
    r = n - q * d;
    dq = floor_div(step, d);
    dr = step - dq * d;
  }
  void next() {
    q += dq;
    r += dr;
    if (r >= d) {
      r -= d;
      ++q;
    }
  }
};

class EdgeWalkRaster {
 public:
  template <class EmitBlock>
  void rasterize(const SetupTriangle& t, EmitBlock& emit);
  const EdgeWalkStats& stats() const { return stats_; }

 private:
  BlockBand band_;
  EdgeWalkStats stats_;
};

template <class EmitBlock>
void EdgeWalkRaster::rasterize(const SetupTriangle& t, EmitBlock& emit) {
  const PixelRect& r = t.bounds;
  ++stats_.triangles;
  FloorStepper step[3];
  int64_t flat[3];  // a horizontal edge's value on the current row
  for (int k = 0; k < 3; ++k) {
    const EdgeFunction& e = t.edge[k];
    flat[k] = e.at(r.x0, r.y0);
    if (e.a != 0) step[k].init(flat[k], (e.a > 0 ? e.a : -e.a) * kFixedOne, e.b * kFixedOne);
  }
  constexpr int64_t kFar = std::numeric_limits<int>::max();
  for (int band = floor4(r.y0); band < r.y1; band += 4) {
    band_.begin(r.x0, r.x1, band);
    for (int y = std::max(band, r.y0); y < std::min(band + 4, r.y1); ++y) {
      ++stats_.rows;
      int64_t left = r.x0, right = r.x1 - 1;
      bool row_in = true;
      for (int k = 0; k < 3; ++k) {
        const EdgeFunction& e = t.edge[k];
        if (e.a > 0) left = std::max(left, r.x0 - std::min(step[k].q, kFar));
        else if (e.a < 0) right = std::min(right, r.x0 + std::max(step[k].q, -kFar));
        else row_in = row_in && flat[k] >= 0;
        if (e.a != 0) step[k].next();
        flat[k] += e.b * kFixedOne;
      }
      if (!row_in || left > right) continue;
      ++stats_.spans;
      stats_.span_pixels += static_cast<uint64_t>(right - left + 1);
      band_.span(y, static_cast<int>(left), static_cast<int>(right) + 1);
    }
    band_.flush(emit, stats_.out);
  }
}

}  // namespace gfx
