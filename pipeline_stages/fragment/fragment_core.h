// Fragment stage core: interpolates depth and colour for the covered pixels
// of a 4x4 block.
//
// Fidelity note (MESA_RULES.md sections 6 and 8): attributes are evaluated
// at integer pixel positions from the setup's plane equations with two
// fused multiply-adds (when the CPU has FMA, as llvmpipe's JIT does):
// depth linearly in window space, colours perspective-correct (colour/w
// and 1/w interpolated, then multiplied by the reciprocal), or the
// provoking vertex's colour under GL_FLAT. Colours are converted to RGBA8
// here (common/unorm.h), the format of the colour buffer. Texturing and fog
// are not modelled yet.
#pragma once

#include <cstdint>

#include "raster/raster_core.h"

namespace gfx {

// The pixels of one 4x4 block in flight between the fragment, depth and
// ROP stages; index k = dy * 4 + dx (device coordinates, y down).
struct FragmentBlock {
  int x = 0, y = 0;
  CoverageMask mask = 0;
  bool uniform = false;  // every pixel has the colour rgba[0] (flat shading)
  uint32_t depth[16];
  uint8_t rgba[16][4];
};

struct FragmentStats {
  uint64_t blocks = 0;
  uint64_t fragments_shaded = 0;
};

class FragmentCore {
 public:
  FragmentCore();
  // Depth of every covered pixel, as a 24-bit value.
  void compute_depth(const SetupTriangle& t, FragmentBlock& b) const;
  // Colour of every pixel still in b.mask (after the depth test).
  void shade(const SetupTriangle& t, FragmentBlock& b);

  FragmentStats& stats() { return stats_; }
  const FragmentStats& stats() const { return stats_; }

 private:
  bool fused_;
  FragmentStats stats_;
};

}  // namespace gfx
