// The depth unit (early depth, before colour): tests each 4x4 block against
// the depth buffer through a tile cache on the bus (master "depth"), drops
// blocks that are fully hidden, and clears depth.
//
// Fidelity note: a tile (depth.tile_w x depth.tile_h pixels, 4 bytes each)
// is read on a miss and written back when a dirty one is evicted or at the
// end of the frame (write-back, LRU). With the depth test off the unit is
// bypassed: no cycles, no traffic. glDepthMask(GL_FALSE) still reads. The
// unit reads ahead depth.prefetch_blocks blocks: their tile misses are one
// bus request (their evictions one posted write), at both fidelities.
// Clears write the cleared rectangle at rop.clear_bytes_per_cycle.
#pragma once

#include "common/frame_layout.h"
#include "common/params.h"
#include "common/tile_cache.h"
#include "common/unit_base.h"
#include "depth/depth_core.h"
#include "rop/clear_core.h"

namespace gfx {

class DepthUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(DepthUnit);
  DepthUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const DepthParams& p,
            double clear_bytes_per_cycle, BusPort& bus, const FrameLayout& fb);
  DepthCore& core() { return core_; }
  const TileCache& cache() const { return cache_; }
  const ClearStats& clear_stats() const { return clear_stats_; }
  FragmentCore& fragment() { return fragment_; }

 private:
  void run();
  void blocks(std::vector<Work>& group);
  void clear(const Work& w);
  void flush();
  void write_back(int64_t tile);

  DepthParams p_;
  double clear_rate_;
  BusPort& bus_;
  int master_;
  const FrameLayout& fb_;
  DepthCore core_;
  FragmentCore fragment_;  // depth interpolation only
  TileCache cache_;
  sc_time prefetch_issue_;  // when the next window's reads may go out (window_traffic)
  ClearStats clear_stats_;
};

}  // namespace gfx
