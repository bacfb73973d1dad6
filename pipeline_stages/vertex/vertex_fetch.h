// Vertex fetch: reads one vertex's attributes from client arrays (or the
// front end's immediate-mode buffer) and converts them to floats.
//
// Fidelity note: conversions follow GL 1.x (and Mesa's macros): colours and
// normals of integer types are normalised, signed ones as (2c+1)/(2^b-1);
// positions and texture coordinates are converted without normalisation.
// Missing components default to (0, 0, 0, 1). Bounds are the caller's
// business (the front end validates every draw's index range first).
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

#include "common/vertex.h"

namespace gfx {

struct AttribArray {
  bool enabled = false;
  const uint8_t* base = nullptr;  // first byte of element 0
  int size = 4;                   // components per element, 1..4
  GLenum type = GL_FLOAT;
  int stride = 0;                 // bytes between elements (0 = packed)
  int effective_stride() const;
  int element_bytes() const;
};

struct ArrayBindings {
  AttribArray position, normal, color, texcoord;
  // Values for attributes whose array is disabled: GL's current values.
  InputVertex current;
};

size_t gl_type_size(GLenum type);  // 0 for a type no vertex array takes

// Reads element `index`; attributes of disabled arrays take `b.current`.
InputVertex fetch_vertex(const ArrayBindings& b, uint32_t index);

// Normalisation of integer colour and normal components, as GL 1.x.
float normalized_to_float(GLenum type, const uint8_t* p);
float plain_to_float(GLenum type, const uint8_t* p);

}  // namespace gfx
