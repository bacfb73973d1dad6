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
};

// A vertex in window coordinates after the perspective divide and viewport
// transform: x, y in pixels (pixel centres at +0.5), z in [0, 1] depth
// range, and 1/w for perspective-correct interpolation.
struct WindowVertex {
  float x, y, z, inv_w;
  Vec4 front_color;
  Vec4 back_color;
  Vec4 texcoord;
};

}  // namespace gfx
