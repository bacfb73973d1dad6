// Rasterizer core: hierarchical tile traversal of a set-up primitive
// (triangle, line parallelogram or point square), producing 4x4 pixel
// blocks with 16-bit coverage masks.
//
// Fidelity note: as Mesa llvmpipe (lp_setup_tri.c, lp_rast_tri.c), the
// screen is walked in 64x64 tiles, then 16x16 and 4x4 blocks; at each level
// a block is trivially rejected when one edge function is negative at all
// its samples, and trivially accepted when all three are non-negative at
// all of them, using the block's extreme corner per edge. Only partial 4x4
// blocks evaluate the edge functions per sample, exactly in 64-bit integers.
// Blocks outside the triangle's clipped bounding box are never visited, so
// an empty tile costs nothing.
#pragma once

#include <cstdint>

#include "setup/setup_core.h"

namespace gfx {

struct RasterStats {
  uint64_t tiles64 = 0;          // 64x64 tiles visited
  uint64_t blocks16 = 0;         // 16x16 blocks visited
  uint64_t blocks4 = 0;          // 4x4 blocks emitted
  uint64_t blocks4_partial = 0;  // of which evaluated per sample
  uint64_t fragments = 0;        // covered samples
};

// Bit (dy * 4 + dx) of a mask is the pixel (x + dx, y + dy), y up.
using CoverageMask = uint16_t;

class RasterCore {
 public:
  static constexpr int kTile = 64;

  template <class EmitBlock>
  void rasterize(const SetupTriangle& t, EmitBlock&& emit);

  RasterStats& stats() { return stats_; }
  const RasterStats& stats() const { return stats_; }

  // Coverage of the 4x4 block at (x, y) by evaluating every sample.
  static CoverageMask block_mask(const SetupTriangle& t, int x, int y);
  // Pixels of the 4x4 block at (x, y) inside `r`.
  static CoverageMask rect_mask(const PixelRect& r, int x, int y);

 private:
  enum class Cover { Out, Partial, In };
  static Cover classify(const SetupTriangle& t, int x, int y, int size);
  template <class EmitBlock>
  void walk16(const SetupTriangle& t, int x, int y, bool inside, EmitBlock& emit);

  RasterStats stats_;
};

// Portable SWAR popcount: without -mpopcnt __builtin_popcount is a libgcc call.
inline int popcount16(CoverageMask m) {
  uint32_t v = m;
  v = v - ((v >> 1) & 0x5555u);
  v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
  v = (v + (v >> 4)) & 0x0F0Fu;
  return static_cast<int>((v + (v >> 8)) & 0x1Fu);
}

inline CoverageMask RasterCore::rect_mask(const PixelRect& r, int x, int y) {
  if (x >= r.x0 && x + 4 <= r.x1 && y >= r.y0 && y + 4 <= r.y1) return 0xFFFF;
  CoverageMask cols = 0, rows = 0;
  for (int i = 0; i < 4; ++i) {
    if (x + i >= r.x0 && x + i < r.x1) cols |= 1u << i;
    if (y + i >= r.y0 && y + i < r.y1) rows |= 1u << i;
  }
  CoverageMask m = 0;
  for (int j = 0; j < 4; ++j)
    if (rows & (1u << j)) m |= cols << (4 * j);
  return m;
}

inline CoverageMask RasterCore::block_mask(const SetupTriangle& t, int x, int y) {
  CoverageMask m = 0xFFFF;
  for (int k = 0; k < t.num_edges; ++k) {
    const EdgeFunction& e = t.edge[k];
    const int64_t e0 = e.at(x, y), sx = e.a * kFixedOne, sy = e.b * kFixedOne;
    CoverageMask em = 0;
    for (int j = 0; j < 4; ++j) {
      const int64_t row = e0 + sy * j;
      for (int i = 0; i < 4; ++i) em |= static_cast<CoverageMask>((row + sx * i >= 0) << (j * 4 + i));
    }
    m &= em;
  }
  return m;
}

inline RasterCore::Cover RasterCore::classify(const SetupTriangle& t, int x, int y, int size) {
  bool all_in = true;
  const int64_t span = static_cast<int64_t>(size - 1) * kFixedOne;
  for (int k = 0; k < t.num_edges; ++k) {
    const EdgeFunction& e = t.edge[k];
    const int64_t e0 = e.at(x, y);
    const int64_t hi = e0 + (e.a > 0 ? e.a * span : 0) + (e.b > 0 ? e.b * span : 0);
    if (hi < 0) return Cover::Out;
    const int64_t lo = e0 + (e.a < 0 ? e.a * span : 0) + (e.b < 0 ? e.b * span : 0);
    all_in = all_in && lo >= 0;
  }
  return all_in ? Cover::In : Cover::Partial;
}

template <class EmitBlock>
void RasterCore::walk16(const SetupTriangle& t, int x, int y, bool inside, EmitBlock& emit) {
  const PixelRect& r = t.bounds;
  for (int by = y; by < y + 16; by += 4) {
    if (by + 4 <= r.y0 || by >= r.y1) continue;
    for (int bx = x; bx < x + 16; bx += 4) {
      if (bx + 4 <= r.x0 || bx >= r.x1) continue;
      CoverageMask m = rect_mask(r, bx, by);
      if (!inside) {
        const Cover c = classify(t, bx, by, 4);
        if (c == Cover::Out) continue;
        if (c == Cover::Partial) {
          ++stats_.blocks4_partial;
          m &= block_mask(t, bx, by);
        }
      }
      if (m == 0) continue;
      ++stats_.blocks4;
      stats_.fragments += popcount16(m);
      emit(bx, by, m);
    }
  }
}

template <class EmitBlock>
void RasterCore::rasterize(const SetupTriangle& t, EmitBlock&& emit) {
  const PixelRect& r = t.bounds;
  // Tiles and blocks are aligned to multiples of their size; floor division
  // keeps that true for negative coordinates too.
  const auto align_down = [](int v, int a) { return v >= 0 ? v / a * a : -((-v + a - 1) / a) * a; };
  for (int ty = align_down(r.y0, kTile); ty < r.y1; ty += kTile) {
    for (int tx = align_down(r.x0, kTile); tx < r.x1; tx += kTile) {
      ++stats_.tiles64;
      const Cover tc = classify(t, tx, ty, kTile);
      if (tc == Cover::Out) continue;
      for (int y = std::max(ty, align_down(r.y0, 16)); y < std::min(ty + kTile, r.y1); y += 16) {
        for (int x = std::max(tx, align_down(r.x0, 16)); x < std::min(tx + kTile, r.x1); x += 16) {
          bool inside = tc == Cover::In;
          if (!inside) {
            const Cover c = classify(t, x, y, 16);
            if (c == Cover::Out) continue;
            inside = c == Cover::In;
          }
          ++stats_.blocks16;
          walk16(t, x, y, inside, emit);
        }
      }
    }
  }
}

}  // namespace gfx
