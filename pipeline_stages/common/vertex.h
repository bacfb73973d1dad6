// Vertex records passed between the stages.
#pragma once

#include <cstdint>

#include "gl_math.h"

namespace gfx {

// A vertex as fetched: object-space position and the current attributes.
struct InputVertex {
  Vec4 position{0, 0, 0, 1};
  Vec3 normal{0, 0, 1};
  Vec4 color{1, 1, 1, 1};
  Vec4 texcoord{0, 0, 0, 1};
};

// A vertex after transform and lighting: clip-space position and the colours
// (front and back, for two-sided lighting), already clamped to [0, 1].
struct ClipVertex {
  Vec4 clip;
  Vec4 front_color;
  Vec4 back_color;
  Vec4 texcoord;
  bool generated = false;  // made by the clipper (its window position rounds differently)
};

// A vertex in device coordinates after the perspective divide and viewport
// transform: x, y in pixels with y DOWN from the top scanline (the frame
// buffer's row order; GL's window y is flipped by the viewport transform,
// as Mesa does for window-system buffers), pixel centres at +0.5; z in the
// depth range; 1/w for perspective-correct interpolation; and the position
// snapped to the rasterizer's fixed point (8 sub-pixel bits, relative to
// the pixel centre: pixel (px, py) has its centre at (px*256, py*256)).
struct WindowVertex {
  float x, y, z, inv_w;
  int64_t fx, fy;
  bool finite;  // false: the position overflowed; the primitive must be dropped
  Vec4 front_color;
  Vec4 back_color;
  Vec4 texcoord;
};

}  // namespace gfx
