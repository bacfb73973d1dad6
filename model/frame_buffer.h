// The frame buffer: front and back colour buffers and the depth buffer in
// the memory that holds them (system memory by default, or a dedicated
// one), and the swap.
//
// Fidelity note: double buffering. At present the frame, complete in
// memory, becomes the front buffer: at the next vertical blank with
// display.vsync (the video controller then always shows whole frames), or
// at once without (the switch lands mid-scan: tearing). Until the swap
// the pipeline may not draw the next frame, because the back buffer is
// still on screen: the display processor waits for it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/frame_layout.h"
#include "common/params.h"
#include "common/timing.h"
#include "memory.h"

namespace gfx {

class FrameBuffer : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(FrameBuffer);
  FrameBuffer(sc_core::sc_module_name name, Memory& memory, bool vsync);

  // Maps (or re-maps) the buffers for a window of this size.
  void configure(int width, int height);
  const FrameLayout& layout() const { return layout_; }
  Memory& memory() { return memory_; }

  // The ROP has finished `frame` in the back buffer at `done`.
  void request_swap(uint64_t frame, sc_time done);
  // Blocks the caller until `frame` has been swapped to the front.
  void wait_swapped(uint64_t frame);
  // The video controller's vertical blanking starts at `at` (now or later).
  void vblank(sc_time at);
  // The video controller finished a refresh that showed `frames`.
  void refreshed(const std::vector<uint64_t>& frames);
  // Blocks the caller until the last frame whose swap was requested has
  // been on screen: a mode change (new window size) waits for it, as a
  // driver waits for the last flip before it re-programs the display.
  void wait_displayed();
  // Time `frame` became the front buffer (valid once swapped).
  sc_time swapped_at(uint64_t frame) const;
  uint64_t swaps() const { return swaps_; }

  std::function<void(uint64_t frame, sc_time at)> on_swap;

 private:
  void swapper();

  Memory& memory_;
  bool vsync_;
  FrameLayout layout_;
  bool pending_ = false;
  uint64_t pending_frame_ = 0;
  sc_time pending_done_;
  sc_time next_vblank_ = sc_core::sc_max_time();
  sc_core::sc_event request_event_, vblank_event_, swapped_event_, refreshed_event_;
  uint64_t requested_frames_ = 0;  // frames [0, requested_frames_) asked to swap
  uint64_t displayed_frames_ = 0;  // frames [0, displayed_frames_) shown or replaced
  uint64_t swapped_frames_ = 0;  // frames [0, swapped_frames_) are swapped
  std::vector<sc_time> swap_times_;
  uint64_t swaps_ = 0;
};

}  // namespace gfx
