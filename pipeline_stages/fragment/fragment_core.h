// Fragment stage core: interpolates depth and colour for the covered pixels
// of a 4x4 block.
//
// Fidelity note: attributes are evaluated at pixel centres from the setup's
// plane equations: depth linearly in window space, colours
// perspective-correct (colour/w and 1/w interpolated, then divided), or the
// provoking vertex's colour under GL_FLAT. Colours are converted to RGBA8
// here (clamp, round), the format of the colour buffer. Texturing and fog
// are not modelled yet.
#pragma once

#include <cstdint>

#include "raster/raster_core.h"

namespace gfx {

// The pixels of one 4x4 block in flight between the fragment, depth and
// ROP stages; index k = dy * 4 + dx.
struct FragmentBlock {
  int x = 0, y = 0;
  CoverageMask mask = 0;
  uint32_t depth[16];
  uint8_t rgba[16][4];
};

struct FragmentStats {
  uint64_t blocks = 0;
  uint64_t fragments_shaded = 0;
};

class FragmentCore {
 public:
  // Depth of every covered pixel, as a 24-bit value.
  void compute_depth(const SetupTriangle& t, FragmentBlock& b) const;
  // Colour of every pixel still in b.mask (after the depth test).
  void shade(const SetupTriangle& t, FragmentBlock& b);

  FragmentStats& stats() { return stats_; }
  const FragmentStats& stats() const { return stats_; }

 private:
  FragmentStats stats_;
};

}  // namespace gfx
