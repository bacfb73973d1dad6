#include "frame_buffer.h"

#include <algorithm>

namespace gfx {

FrameBuffer::FrameBuffer(sc_core::sc_module_name name, Memory& memory, bool vsync)
    : sc_module(name), memory_(memory), vsync_(vsync) {
  SC_THREAD(swapper);
}

void FrameBuffer::configure(int width, int height) {
  ++layout_.generation;
  layout_.width = width;
  layout_.height = height;
  layout_.pitch = static_cast<uint64_t>(width) * 4;
  const uint64_t bytes = layout_.pitch * static_cast<uint64_t>(height);
  for (int i = 0; i < 2; ++i) {
    const std::string region = "color" + std::to_string(i);
    layout_.color_addr[i] = memory_.map_region(region, bytes);
    layout_.color_data[i] = memory_.data(layout_.color_addr[i]);
  }
  layout_.depth_addr = memory_.map_region("depth", bytes);
  layout_.depth_data = memory_.data(layout_.depth_addr);
  // GL's initial depth buffer content is the clear value 1.0.
  auto* z = reinterpret_cast<uint32_t*>(layout_.depth_data);
  std::fill(z, z + static_cast<size_t>(width) * height, 0xFFFFFFu);
}

void FrameBuffer::request_swap(uint64_t frame, sc_time done) {
  pending_ = true;
  pending_frame_ = frame;
  pending_done_ = done;
  requested_frames_ = frame + 1;
  request_event_.notify(sc_core::SC_ZERO_TIME);
}

void FrameBuffer::vblank(sc_time at) {
  next_vblank_ = at;
  vblank_event_.notify(at - sc_core::sc_time_stamp());
}

void FrameBuffer::wait_swapped(uint64_t frame) {
  while (swapped_frames_ <= frame) sc_core::wait(swapped_event_);
}

void FrameBuffer::refreshed(const std::vector<uint64_t>& frames) {
  for (uint64_t f : frames) displayed_frames_ = std::max(displayed_frames_, f + 1);
  refreshed_event_.notify(sc_core::SC_ZERO_TIME);
}

void FrameBuffer::wait_displayed() {
  while (displayed_frames_ < requested_frames_) sc_core::wait(refreshed_event_);
}

sc_time FrameBuffer::swapped_at(uint64_t frame) const {
  return frame < swap_times_.size() ? swap_times_[frame] : sc_core::SC_ZERO_TIME;
}

void FrameBuffer::swapper() {
  while (true) {
    while (!pending_) sc_core::wait(request_event_);
    const sc_time now = sc_core::sc_time_stamp();
    if (pending_done_ > now) sc_core::wait(pending_done_ - now);
    if (vsync_) {
      // The next vertical blank at or after the frame was done.
      while (!(next_vblank_ >= pending_done_ && next_vblank_ <= sc_core::sc_time_stamp())) {
        sc_core::wait(vblank_event_);
      }
    }
    pending_ = false;
    layout_.frame_in[layout_.back] = pending_frame_;
    layout_.back = 1 - layout_.back;
    ++swaps_;
    swap_times_.resize(pending_frame_ + 1);
    swap_times_[pending_frame_] = sc_core::sc_time_stamp();
    swapped_frames_ = pending_frame_ + 1;
    if (on_swap) on_swap(pending_frame_, sc_core::sc_time_stamp());
    swapped_event_.notify(sc_core::SC_ZERO_TIME);
  }
}

}  // namespace gfx
