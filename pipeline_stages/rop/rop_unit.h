// The ROP unit: blending and colour writes through a tile cache on the bus
// (master "color"), colour clears, and the end of each frame.
//
// Fidelity note: write-back, write-allocate colour cache of
// rop.cache_tiles tiles of rop.tile_w x rop.tile_h pixels; a miss reads the
// tile only when the write needs the destination (blending, colour masks),
// else the line is allocated with byte masks and no read. At the end of a
// frame (present) every dirty tile is written back, then the frame is
// handed to the frame buffer for display. Cost: rop.cycles_per_block, or
// rop.blend_cycles_per_block with blending on. The unit reads ahead
// rop.prefetch_blocks blocks: their misses are one read request (when the
// destination is needed) and their evictions one posted write, at both
// fidelities.
#pragma once

#include <functional>

#include "common/frame_layout.h"
#include "common/params.h"
#include "common/tile_cache.h"
#include "common/unit_base.h"
#include "rop/clear_core.h"
#include "rop/rop_core.h"

namespace gfx {

class RopUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(RopUnit);
  RopUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RopParams& p, BusPort& bus,
          const FrameLayout& fb);

  // A frame is complete in memory at `done`.
  std::function<void(uint64_t frame, sc_time done)> on_present;
  // Everything before a Sync / End has been done, at `done`.
  std::function<void(sc_time done)> on_sync;
  std::function<void(sc_time done)> on_end;

  RopCore& core() { return core_; }
  const TileCache& cache() const { return cache_; }
  const ClearStats& clear_stats() const { return clear_stats_; }
  uint64_t clear_commands() const { return clear_commands_; }

 private:
  void run();
  void blocks(const std::vector<Work>& group);
  void clear(const Work& w);
  void flush();

  RopParams p_;
  BusPort& bus_;
  int master_;
  const FrameLayout& fb_;
  RopCore core_;
  TileCache cache_;
  sc_time prefetch_issue_;  // when the next window's reads may go out (window_traffic)
  ClearStats clear_stats_;
  uint64_t clear_commands_ = 0;
  const RenderState* bound_ = nullptr;
};

}  // namespace gfx
