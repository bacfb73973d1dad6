// The raster unit: runs each primitive through the configured traversal
// algorithm and sends the covered 4x4 blocks on in batches, charging the
// algorithm's work as it goes so that a large triangle's blocks stream out
// while it is walked.
//
// Cost model (RasterParams, cycles of the GPU clock), per algorithm:
//   tiled          cycles_per_tile per 64x64 tile tested, cycles_per_block16
//                  per 16x16 block, cycles_per_block per 4x4 block emitted
//                  (its per-sample test included). Also the cost of every
//                  primitive another algorithm leaves to the tiled walk.
//   edge_equation  ee_cycles_per_triangle, ee_cycles_per_pixel per
//                  bounding-box pixel tested, cycles_per_block per block out.
//   edge_walk      walk_cycles_per_triangle, walk_cycles_per_span per
//                  scanline stepped, walk_cycles_per_span_pixel per span
//                  pixel, cycles_per_block per block out.
//   small_table    per triangle that fits: table_cycles_per_lookup plus
//                  table_latency_cycles plus the bytes read (one entry, or
//                  three in the edge layout) / table_bytes_per_cycle;
//                  table_cycles_per_fixup per block the table left uncertain;
//                  cycles_per_block per block written.
//   dda lines      dda_cycles_per_line, dda_cycles_per_pixel per pixel
//                  stepped, cycles_per_block per block out.
// Simplified: the stages of one algorithm's work are summed, not overlapped;
// the table is on chip (its reads do not go through the bus).
#pragma once

#include "common/params.h"
#include "common/unit_base.h"
#include "raster/raster_engine.h"

namespace gfx {

// Cycles of all the work counted in `w` (linear in the counters).
double raster_cycles(const RasterParams& p, const RasterWork& w);

class RasterUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(RasterUnit);
  RasterUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
             const Grain& g);
  RasterEngine& engine() { return core_; }

 private:
  void run();
  void charge();
  RasterParams p_;
  Grain grain_;
  RasterEngine core_;
  double charged_ = 0;  // raster_cycles of the work already charged
};

}  // namespace gfx
