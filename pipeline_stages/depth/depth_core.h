// Depth stage core: the depth test and depth writes on a 24-bit buffer.
//
// Fidelity note: every glDepthFunc, glDepthMask; with the test disabled GL
// neither tests nor writes depth, so no depth traffic exists. The test runs
// before shading ("early depth"): without alpha test or texturing, nothing
// later can discard a fragment, so the order cannot change the image.
#pragma once

#include <cstdint>

#include "common/render_state.h"
#include "common/surface.h"
#include "fragment/fragment_core.h"

namespace gfx {

struct DepthStats {
  uint64_t tested = 0;
  uint64_t passed = 0;
  uint64_t writes = 0;
};

class DepthCore {
 public:
  void set_state(const DepthState& s) { state_ = s; }
  bool active() const { return state_.test_enabled; }
  // Tests the covered pixels of b against the buffer, writes the passing
  // depths if the mask allows, and removes failing pixels from b.mask.
  void test(FragmentBlock& b, const DepthSurface& surface);
  static bool compare(GLenum func, uint32_t incoming, uint32_t stored);

  DepthStats& stats() { return stats_; }
  const DepthStats& stats() const { return stats_; }

 private:
  DepthState state_;
  DepthStats stats_;
};

}  // namespace gfx
