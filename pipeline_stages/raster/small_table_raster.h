// Small-triangle rasterization by table (Cui, Chen and Zhou, seeds/001):
// a triangle whose pixels fit a w x h box is not traversed but looked up in
// a precomputed array of pixel matrices and written out as blocks; larger
// triangles fall back to the tiled walk.
//
// The index is the simpler, redundant one the report proposed as future
// work: the vertex positions themselves, relative to the box, quantized to
// cells of 2^-index_bits pixel, concatenated (no case analysis of which
// vertex is highest or leftmost). Exact tables per 1/256-pixel position are
// far too large (an 8x8 box has 2304^2 positions per vertex), so each entry
// holds two masks that are right for EVERY triangle whose vertices lie in
// its cells: the pixels surely inside and the pixels surely outside. The
// rest ("uncertain", near an edge) are corrected with the triangle's own
// edge functions on the 4x4 blocks that have any, so the coverage is the
// tiled walk's exactly; the cost model charges those fix-ups.
//
// Two layouts with the same contents: `edge` stores one entry per ordered
// pair of cells (the half-plane of the edge between them: in = E >= 1 for
// all positions, out = E <= -1 for all) and reads three per triangle;
// `triangle` stores one entry per ordered triple of cells, defined as the
// three edge entries combined (in = AND, out = OR), and reads one. The
// simulator builds the edge table and combines entries on the fly for the
// triangle layout: the bits are those a triangle ROM would hold, its size is
// reported from its entry count, not allocated.
//
// Box placement: the box starts at the first pixel column and row whose
// sample lies in the vertices' extent (bx = ceil(min X / 256)), so vertex
// positions relative to the sample of pixel (bx - 1, by - 1) lie in
// 1 .. 256 (w + 1) - 1: (w + 1) << index_bits cells per axis. Coverage is
// then clipped to the triangle's bounds (viewport, scissor).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "raster/span_raster.h"

namespace gfx {

struct SmallTableShape {
  int w = 8, h = 8;       // box in pixels, 1..8 each (masks of up to 64 bits)
  int index_bits = 1;     // sub-pixel bits of the index grid, 0..2
  bool per_triangle = false;  // layout: one entry per triple of cells (else per pair)
};

class SmallTable {
 public:
  struct Entry {
    uint64_t in = 0, out = 0;  // bit (j * w + i): box pixel (i, j)
  };
  // The edge entries of a w x h box at index_bits (the layout is not used).
  explicit SmallTable(const SmallTableShape& s);
  // Built once per box and grid and process (an 8x8 table takes a moment).
  static std::shared_ptr<const SmallTable> shared(const SmallTableShape& s);

  int w() const { return w_; }
  int h() const { return h_; }
  int cells_x() const { return cells_x_; }
  int cells() const { return cells_x_ * cells_y_; }
  // Cell of a vertex at (u, v), fixed point relative to pixel (bx - 1, by - 1).
  int cell(int64_t u, int64_t v) const {
    const int shift = kSubpixelBits - index_bits_;
    return static_cast<int>(v >> shift) * cells_x_ + static_cast<int>(u >> shift);
  }
  const Entry& edge(int from, int to) const { return edges_[static_cast<size_t>(from) * cells() + to]; }

  // The modelled hardware table of a layout: entries, bytes each.
  uint64_t entries(bool per_triangle) const;
  uint64_t entry_bytes() const;
  uint64_t memory_bytes(bool per_triangle) const { return entries(per_triangle) * entry_bytes(); }
  uint64_t box_mask() const;

 private:
  int w_, h_, index_bits_;
  int cells_x_, cells_y_;
  std::vector<Entry> edges_;
};

struct SmallTableStats {
  uint64_t lookups = 0;           // triangles that fit the box
  uint64_t fallbacks = 0;         // triangles sent to the tiled walk
  uint64_t exact = 0;             // lookups that needed no fix-up
  uint64_t reads = 0;             // table entries read
  uint64_t bytes_read = 0;
  uint64_t fixup_blocks = 0;      // 4x4 blocks with uncertain pixels, evaluated per sample
  uint64_t uncertain_pixels = 0;  // pixels those blocks resolved
  EmitTally out;
};

// The vertices of a set-up triangle in its edge order, recovered exactly
// from the edge functions (false if they are not a triangle's).
bool triangle_vertices(const SetupTriangle& t, int64_t x[3], int64_t y[3]);

class SmallTableRaster {
 public:
  void configure(const SmallTableShape& s) {
    shape_ = s;
    table_ = SmallTable::shared(s);
  }
  const SmallTable* table() const { return table_.get(); }
  const SmallTableShape& shape() const { return shape_; }
  // False (nothing emitted) when the triangle does not fit the box.
  template <class EmitBlock>
  bool rasterize(const SetupTriangle& t, EmitBlock& emit);
  const SmallTableStats& stats() const { return stats_; }

 private:
  struct Lookup {
    int bx = 0, by = 0;
    uint64_t in = 0, uncertain = 0;
  };
  bool look_up(const SetupTriangle& t, Lookup& l);
  CoverageMask gather(uint64_t box_bits, int bx, int by, int block_x, int block_y) const;

  SmallTableShape shape_;
  std::shared_ptr<const SmallTable> table_;
  SmallTableStats stats_;
};

template <class EmitBlock>
bool SmallTableRaster::rasterize(const SetupTriangle& t, EmitBlock& emit) {
  Lookup l;
  if (!look_up(t, l)) {
    ++stats_.fallbacks;
    return false;
  }
  const int w = shape_.w, h = shape_.h;
  bool fixed = false;
  for (int y = floor4(l.by); y < l.by + h; y += 4) {
    for (int x = floor4(l.bx); x < l.bx + w; x += 4) {
      const CoverageMask rect = RasterCore::rect_mask(t.bounds, x, y);
      const CoverageMask in = gather(l.in, l.bx, l.by, x, y) & rect;
      const CoverageMask uncertain = gather(l.uncertain, l.bx, l.by, x, y) & rect;
      CoverageMask m = in;
      if (uncertain != 0) {
        fixed = true;
        ++stats_.fixup_blocks;
        stats_.uncertain_pixels += static_cast<uint64_t>(popcount16(uncertain));
        m |= uncertain & RasterCore::block_mask(t, x, y);
      }
      if (m == 0) continue;
      ++stats_.out.blocks;
      stats_.out.fragments += static_cast<uint64_t>(popcount16(m));
      emit(x, y, m);
    }
  }
  if (!fixed) ++stats_.exact;
  return true;
}

}  // namespace gfx
