// Edge-equation rasterization (the rasterization lecture, seeds/002): every
// pixel of the triangle's bounding box is tested against the three edge
// functions, which are stepped incrementally (one addition per edge per
// pixel, one per row) in exact 64-bit integers. The bias of the fill
// convention is already in each edge's constant, so the test is E >= 0 as
// in the tiled walk and the coverage is the same pixel for pixel.
//
// What it costs: every bounding-box pixel is tested, covered or not (a
// sliver's box is mostly empty), but there is no tile hierarchy to descend.
// Rows are packed four at a time into the aligned 4x4 blocks the next stage
// takes.
#pragma once

#include "raster/span_raster.h"

namespace gfx {

struct EdgeEquationStats {
  uint64_t triangles = 0;
  uint64_t pixels_tested = 0;  // bounding-box pixels
  EmitTally out;
};

class EdgeEquationRaster {
 public:
  template <class EmitBlock>
  void rasterize(const SetupTriangle& t, EmitBlock& emit);
  const EdgeEquationStats& stats() const { return stats_; }

 private:
  BlockBand band_;
  EdgeEquationStats stats_;
};

template <class EmitBlock>
void EdgeEquationRaster::rasterize(const SetupTriangle& t, EmitBlock& emit) {
  const PixelRect& r = t.bounds;
  ++stats_.triangles;
  stats_.pixels_tested += static_cast<uint64_t>(r.x1 - r.x0) * static_cast<uint64_t>(r.y1 - r.y0);
  const EdgeFunction &e0 = t.edge[0], &e1 = t.edge[1], &e2 = t.edge[2];
  const int64_t dx0 = e0.a * kFixedOne, dx1 = e1.a * kFixedOne, dx2 = e2.a * kFixedOne;
  for (int band = floor4(r.y0); band < r.y1; band += 4) {
    band_.begin(r.x0, r.x1, band);
    for (int y = std::max(band, r.y0); y < std::min(band + 4, r.y1); ++y) {
      int64_t v0 = e0.at(r.x0, y), v1 = e1.at(r.x0, y), v2 = e2.at(r.x0, y);
      // First pixel of the current covered run; pixel x may be negative
      // (draw rectangles at negative offsets), so "no run" is a flag.
      int run = 0;
      bool in_run = false;
      for (int x = r.x0; x < r.x1; ++x) {
        const bool in = (v0 | v1 | v2) >= 0;  // all three non-negative
        if (in && !in_run) {
          run = x;
          in_run = true;
        } else if (!in && in_run) {
          band_.span(y, run, x);
          in_run = false;
        }
        v0 += dx0;
        v1 += dx1;
        v2 += dx2;
      }
      if (in_run) band_.span(y, run, r.x1);
    }
    band_.flush(emit, stats_.out);
  }
}

}  // namespace gfx
