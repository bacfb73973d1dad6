// A small cache of frame-buffer tiles (depth or colour) in front of the
// bus: tags, dirty bits and LRU replacement only; the data itself lives in
// memory (the functional cores write it there directly), so the cache
// changes time and traffic, never pixels.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/timing.h"
#include "fragment/fragment_core.h"

namespace gfx {

struct TileCacheStats {
  uint64_t hits = 0, misses = 0, writebacks = 0;
};

class TileCache {
 public:
  TileCache(int tile_w, int tile_h, int entries) : tile_w_(tile_w), tile_h_(tile_h), lines_(entries) {}

  struct Access {
    bool hit;
    bool evict_dirty;
    int64_t evicted_tile;  // valid when evict_dirty
  };
  // Looks up the tile holding pixel (x, y); on a miss the LRU line is
  // replaced. `write` marks the line dirty.
  Access access(int x, int y, bool write);
  // The tiles to write back (all dirty lines); the cache is then clean.
  std::vector<int64_t> flush();
  void invalidate();

  int64_t tile_of(int x, int y) const { return (static_cast<int64_t>(y / tile_h_) << 32) | (x / tile_w_); }
  // The rectangle of memory a tile occupies in a surface.
  MemAccess tile_access(int64_t tile, uint64_t base, uint64_t pitch, int bytes_per_pixel, int width, int height) const;
  const TileCacheStats& stats() const { return stats_; }

 private:
  struct Line {
    int64_t tile = -1;
    bool dirty = false;
    uint64_t last_use = 0;
  };
  int tile_w_, tile_h_;
  std::vector<Line> lines_;
  uint64_t clock_ = 0;
  TileCacheStats stats_;
};

inline TileCache::Access TileCache::access(int x, int y, bool write) {
  const int64_t t = tile_of(x, y);
  ++clock_;
  Line* victim = &lines_[0];
  for (Line& l : lines_) {
    if (l.tile == t) {
      ++stats_.hits;
      l.last_use = clock_;
      l.dirty = l.dirty || write;
      return {true, false, -1};
    }
    if (l.last_use < victim->last_use) victim = &l;
  }
  ++stats_.misses;
  Access a{false, victim->tile >= 0 && victim->dirty, victim->tile};
  if (a.evict_dirty) ++stats_.writebacks;
  *victim = Line{t, write, clock_};
  return a;
}

inline std::vector<int64_t> TileCache::flush() {
  std::vector<int64_t> out;
  for (Line& l : lines_) {
    if (l.tile >= 0 && l.dirty) {
      out.push_back(l.tile);
      ++stats_.writebacks;
    }
    l.dirty = false;
  }
  return out;
}

inline void TileCache::invalidate() {
  for (Line& l : lines_) l = Line{};
}

inline MemAccess TileCache::tile_access(int64_t tile, uint64_t base, uint64_t pitch, int bpp, int width,
                                        int height) const {
  const int tx = static_cast<int>(tile & 0xFFFFFFFF) * tile_w_, ty = static_cast<int>(tile >> 32) * tile_h_;
  const int w = std::min(tile_w_, width - tx), h = std::min(tile_h_, height - ty);
  MemAccess a;
  a.addr = base + static_cast<uint64_t>(ty) * pitch + static_cast<uint64_t>(tx) * bpp;
  a.row_bytes = static_cast<uint32_t>(std::max(0, w) * bpp);
  a.rows = static_cast<uint32_t>(std::max(0, h));
  a.pitch = pitch;
  return a;
}

// The bus traffic of a window of 4x4 blocks through `cache`: the tiles they
// miss are read (when `read_on_miss`) as one blocking request, the dirty
// tiles they evict written back as one posted write. `tile(t)` gives the
// memory rectangle of tile t. Double-buffered: the reads go out as the
// previous window's work started (`issue_after`, updated here), but not
// before the window's blocks `arrived`, so memory latency hides behind work.
template <class Tile>
void window_traffic(TileCache& cache, const std::vector<const FragmentBlock*>& blocks, bool write,
                    bool read_on_miss, Tile&& tile, BusPort& bus, int master, TimedUnit& unit,
                    sc_time& issue_after, const sc_time& arrived) {
  std::vector<MemAccess> reads, writes;
  for (const FragmentBlock* b : blocks) {
    const TileCache::Access a = cache.access(b->x, b->y, write);
    if (a.hit) continue;
    if (a.evict_dirty) writes.push_back(tile(a.evicted_tile));
    if (read_on_miss) reads.push_back(tile(cache.tile_of(b->x, b->y)));
  }
  if (!writes.empty()) unit.stall_until(bus.write(master, writes, unit.local_time()));
  if (!reads.empty()) {
    const sc_time issue = std::max({issue_after, arrived, sc_core::sc_time_stamp()});
    unit.stall_until(bus.read(master, reads, issue));
  }
  issue_after = unit.local_time();
}

}  // namespace gfx
