// Views of the colour and depth buffers the stages read and write. The bytes
// belong to someone else (the functional pipeline's frame buffer, or later
// the memory model), so that what the video controller scans out is what
// the ROP wrote.
//
// Layout: RGBA8 colour, 32-bit depth words holding a 24-bit depth value
// (the GL default depth buffer; the top 8 bits are an unused stencil).
// Rows are stored top scanline first, as scan-out reads them, and addressed
// in device coordinates (y down): GL's window y (up) was flipped by the
// viewport transform.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gfx {

struct ColorSurface {
  int width = 0, height = 0;
  size_t pitch = 0;  // bytes per row
  uint8_t* data = nullptr;
  uint8_t* pixel(int x, int y) const { return data + static_cast<size_t>(y) * pitch + x * 4; }
  bool valid() const { return data != nullptr && width > 0 && height > 0; }
};

struct DepthSurface {
  int width = 0, height = 0;
  size_t pitch = 0;  // 32-bit words per row
  uint32_t* data = nullptr;
  uint32_t* word(int x, int y) const { return data + static_cast<size_t>(y) * pitch + x; }
  bool valid() const { return data != nullptr && width > 0 && height > 0; }
};

inline constexpr uint32_t kDepthMax = 0xFFFFFF;  // 24-bit depth buffer

}  // namespace gfx
