// Where the frame buffer is: two colour buffers (front and back) and a depth
// buffer, linear RGBA8 / Z24X8, rows top first, in the memory that holds
// them (system or dedicated). The units draw into the back buffer; the
// video controller scans out the front one; a swap exchanges them.
#pragma once

#include <cstdint>

#include "common/surface.h"

namespace gfx {

struct FrameLayout {
  int width = 0, height = 0;
  uint64_t pitch = 0;  // bytes per row
  uint64_t color_addr[2] = {0, 0};
  uint8_t* color_data[2] = {nullptr, nullptr};
  uint64_t depth_addr = 0;
  uint8_t* depth_data = nullptr;
  int back = 0;  // index of the back buffer; 1 - back is the front
  uint64_t frame_in[2] = {UINT64_MAX, UINT64_MAX};  // frame each buffer holds
  // Counts configure() calls: a reader that spans simulated time (the video
  // controller's refresh) sees the buffers re-mapped under it when it changes.
  uint64_t generation = 0;

  bool valid() const { return width > 0; }
  ColorSurface back_color() const { return {width, height, pitch, color_data[back]}; }
  DepthSurface depth() const {
    return {width, height, pitch / 4, reinterpret_cast<uint32_t*>(depth_data)};
  }
  uint64_t back_addr() const { return color_addr[back]; }
  uint64_t front_addr() const { return color_addr[1 - back]; }
  const uint8_t* front_data() const { return color_data[1 - back]; }
};

}  // namespace gfx
