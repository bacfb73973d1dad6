// ROP core: blending, colour masks and writes to the RGBA8 colour buffer.
//
// Fidelity note: the GL 1.x blend factors (and the GL 1.4 equations and
// constant colour) evaluated in 8-bit unsigned normalised arithmetic, as
// Mesa llvmpipe blends RGBA8 targets; see common/unorm.h for the rounding.
#pragma once

#include <cstdint>

#include "common/render_state.h"
#include "common/surface.h"
#include "fragment/fragment_core.h"

namespace gfx {

struct RopStats {
  uint64_t pixels_written = 0;
  uint64_t pixels_blended = 0;  // of which read the destination
};

class RopCore {
 public:
  void set_state(const BlendState& s);
  void write(const FragmentBlock& b, const ColorSurface& surface);
  // Whether writing a fragment needs the destination colour.
  bool reads_destination() const { return reads_dst_; }

  RopStats& stats() { return stats_; }
  const RopStats& stats() const { return stats_; }

 private:
  void blend(const uint8_t* src, uint8_t* dst) const;
  void write_masked(const FragmentBlock& b, const ColorSurface& surface) const;
  BlendState state_;
  bool reads_dst_ = false;
  bool plain_ = true;  // no blending, every channel written: whole-pixel stores
  uint8_t constant_[4] = {0, 0, 0, 0};
  RopStats stats_;
};

}  // namespace gfx
