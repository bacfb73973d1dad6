// The raster unit: walks each primitive's tiles and blocks and sends the
// covered 4x4 blocks on in batches.
// Cost: raster.cycles_per_tile per 64x64 tile tested, cycles_per_block16 per
// 16x16 block, cycles_per_block per 4x4 block emitted, charged as the walk
// goes so that a large triangle's blocks stream out while it is walked.
#pragma once

#include "common/params.h"
#include "common/unit_base.h"
#include "raster/raster_engine.h"

namespace gfx {

class RasterUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(RasterUnit);
  RasterUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
             const Grain& g, RasterAlgorithm algorithm);
  RasterEngine& engine() { return core_; }

 private:
  void run();
  void charge();
  RasterParams p_;
  Grain grain_;
  RasterEngine core_;
  RasterStats charged_;
};

}  // namespace gfx
