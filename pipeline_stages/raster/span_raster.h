// Packing rows of pixels into 4x4 blocks, for the algorithms that find
// coverage a scanline at a time (edge equation, edge walk, DDA lines) but
// must hand the next stage the same aligned 4x4 blocks with 16-bit masks as
// the tiled walk. A band is four rows starting at a multiple of 4; its
// blocks are emitted when the band is done, so each block leaves once with
// all its pixels, as tiled emits it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster/raster_core.h"

namespace gfx {

// Floor to a multiple of 4 (two's complement: right for negative values too).
inline int floor4(int v) { return v & ~3; }

// Floor division by a positive divisor.
inline int64_t floor_div(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

// Counters every algorithm keeps for what it sends on.
struct EmitTally {
  uint64_t blocks = 0;     // 4x4 blocks emitted
  uint64_t fragments = 0;  // covered pixels
};

class BlockBand {
 public:
  // A band of rows [y, y + 4) (y a multiple of 4) over pixel columns [x0, x1).
  void begin(int x0, int x1, int y) {
    bx0_ = floor4(x0);
    y_ = y;
    masks_.assign(static_cast<size_t>(((x1 - 1 - bx0_) >> 2) + 1), 0);
  }
  // Pixels [xl, xr) of row `row` (y <= row < y + 4), within [x0, x1).
  void span(int row, int xl, int xr) {
    const int shift = (row - y_) * 4;
    for (int x = xl; x < xr;) {
      const int col = (x - bx0_) >> 2, bx = bx0_ + col * 4;
      const int hi = std::min(xr, bx + 4);
      const unsigned bits = ((1u << (hi - bx)) - 1u) & ~((1u << (x - bx)) - 1u);
      masks_[static_cast<size_t>(col)] |= static_cast<CoverageMask>(bits << shift);
      x = hi;
    }
  }
  template <class EmitBlock>
  void flush(EmitBlock& emit, EmitTally& tally) {
    for (size_t i = 0; i < masks_.size(); ++i) {
      const CoverageMask m = masks_[i];
      if (m == 0) continue;
      ++tally.blocks;
      tally.fragments += static_cast<uint64_t>(popcount16(m));
      emit(bx0_ + static_cast<int>(i) * 4, y_, m);
    }
  }

 private:
  int bx0_ = 0, y_ = 0;
  std::vector<CoverageMask> masks_;
};

}  // namespace gfx
