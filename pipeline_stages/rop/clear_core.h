// glClear on the colour and depth buffers: the scissor box, colour mask and
// depth mask apply (GL 1.5 section 4.2.3); the viewport does not.
#pragma once

#include <cstdint>

#include "common/commands.h"
#include "common/surface.h"

namespace gfx {

struct ClearStats {
  uint64_t clears = 0;
  uint64_t color_pixels = 0, depth_pixels = 0;
};

// Clears what `c` asks; returns the pixels written per buffer in `stats`.
void clear_surfaces(const ClearCommand& c, const ColorSurface& color, const DepthSurface& depth, ClearStats& stats);

}  // namespace gfx
