// Lines by the midpoint / DDA algorithm (the rasterization lecture,
// seeds/002) instead of GL's parallelogram: for an x-major line one pixel
// per column, the row nearest the line at the column's centre (round half
// down, to the smaller row, as the midpoint test "d > 0.5" does); a y-major
// line the same with x and y swapped; a line w pixels wide lights the w
// nearest rows (columns) of each column (row).
//
// The ends are the ones setup hands the rasterizer: GL's, already moved by
// the diamond-exit rule and snapped, recovered exactly from the
// parallelogram's edges. Columns run from the first pixel centre at or
// after the start to the last at or before the end, both included as in
// the lecture's loop, within the parallelogram's bounding box (which also
// holds the viewport and scissor). So the DDA differs from GL only where
// the line passes exactly half-way between two pixel centres (GL's edge
// ownership decides those) and at an end that falls exactly on a pixel
// centre column (GL's bounding box excludes it). Rows are computed exactly
// per column from the integer ends, which is what the midpoint loop's
// decision variable tracks.
#pragma once

#include <algorithm>
#include <vector>

#include "raster/span_raster.h"

namespace gfx {

struct DdaStats {
  uint64_t lines = 0;
  uint64_t pixels = 0;     // pixels stepped (w per column or row of the bounding box)
  uint64_t fallbacks = 0;  // degenerate parallelograms left to the GL rule
  EmitTally out;
};

// A set-up line's ends and width, in device fixed point.
struct LineEnds {
  int64_t x1, y1, x2, y2;
  int width;
  bool x_major;
};
// False if the edges are not a line parallelogram's.
bool line_ends(const SetupTriangle& t, FillConvention fill, LineEnds& out);

class DdaLineRaster {
 public:
  void set_fill_convention(FillConvention f) { fill_ = f; }
  FillConvention fill_convention() const { return fill_; }
  // False (nothing emitted) when the primitive is not a usable line.
  template <class EmitBlock>
  bool rasterize(const SetupTriangle& t, EmitBlock& emit);
  const DdaStats& stats() const { return stats_; }

 private:
  struct Block {
    int x, y;
    CoverageMask mask;
    bool operator<(const Block& o) const { return y != o.y ? y < o.y : x < o.x; }
  };
  // Pixels of the line inside `bounds`, appended to pixels_.
  void walk(const LineEnds& e, const PixelRect& bounds);

  FillConvention fill_ = FillConvention::BottomLeft;
  std::vector<Block> pixels_;
  DdaStats stats_;
};

template <class EmitBlock>
bool DdaLineRaster::rasterize(const SetupTriangle& t, EmitBlock& emit) {
  LineEnds e;
  if (t.num_edges != 4 || !line_ends(t, fill_, e)) {
    ++stats_.fallbacks;
    return false;
  }
  ++stats_.lines;
  pixels_.clear();
  walk(e, t.bounds);
  // One block per 4x4 area, each pixel once.
  std::sort(pixels_.begin(), pixels_.end());
  for (size_t i = 0; i < pixels_.size();) {
    Block b = pixels_[i];
    for (++i; i < pixels_.size() && pixels_[i].x == b.x && pixels_[i].y == b.y; ++i) b.mask |= pixels_[i].mask;
    ++stats_.out.blocks;
    stats_.out.fragments += static_cast<uint64_t>(popcount16(b.mask));
    emit(b.x, b.y, b.mask);
  }
  return true;
}

}  // namespace gfx
