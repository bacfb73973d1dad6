// Primitives as they travel between the geometry stages: assembled in clip
// space (vertex stage -> clip stage), then in window space (clip stage ->
// setup stage). Values, not references, so they can sit in a FIFO.
#pragma once

#include <cstdint>

#include "assembly/primitive_assembly.h"
#include "common/vertex.h"

namespace gfx {

struct Primitive {
  PrimKind kind = PrimKind::Triangle;
  uint8_t edge_mask = 7;  // triangles: which edges belong to the GL polygon
  ClipVertex v[3];        // lines use v[0], v[1]; points v[0]
  Vec4 flat_front, flat_back;  // the provoking vertex's colours
};

struct WindowPrimitive {
  PrimKind kind = PrimKind::Triangle;
  WindowVertex v[3];
  WindowVertex provoking;  // colours only
};

}  // namespace gfx
