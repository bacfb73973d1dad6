// The rasterizer as a what-if: one of several traversal algorithms
// (raster.algorithm), all with the same fill convention and so the same
// coverage; they differ in the work they do, which the raster unit's cost
// model charges. Every algorithm emits 4x4 blocks (x, y multiples of 4, y
// down) with their coverage masks, in any order within a primitive.
//
// Algorithms: tiled (64/16/4 hierarchical descent, raster_core.h). Others
// are added beside it with their own stats; see issue 7.
#pragma once

#include <cstdint>
#include <string>

#include "raster/raster_core.h"

namespace gfx {

enum class RasterAlgorithm : uint8_t { Tiled };

RasterAlgorithm raster_algorithm_from_name(const std::string& name);
const char* raster_algorithm_name(RasterAlgorithm a);

class RasterEngine {
 public:
  void set_algorithm(RasterAlgorithm a) { algorithm_ = a; }
  RasterAlgorithm algorithm() const { return algorithm_; }

  template <class EmitBlock>
  void rasterize(const SetupTriangle& t, EmitBlock&& emit) {
    switch (algorithm_) {
      case RasterAlgorithm::Tiled: tiled_.rasterize(t, emit); break;
    }
  }

  // Counters of the tiled walk (the common ones: blocks4, fragments).
  const RasterStats& stats() const { return tiled_.stats(); }
  RasterCore& tiled() { return tiled_; }

 private:
  RasterAlgorithm algorithm_ = RasterAlgorithm::Tiled;
  RasterCore tiled_;
};

}  // namespace gfx
