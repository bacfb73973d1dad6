// Which part of the GL front end executes a call: the front end is split
// by feature, one source file per group, so that the state of a GL feature
// is found in one place (gl_frontend.h lists the files).
#pragma once

#include <cstdint>

#include "call.h"

namespace gfx {

enum class CallGroup : uint8_t {
  Core,           // gl_frontend*.cpp: immediate mode, arrays, lists, matrices, lighting, basic state
  FragmentState,  // gl_fragment_state.cpp: stencil, logic op, blending, fog, draw/read buffers
  RasterState,    // gl_raster_state.cpp: stipples, polygon offset, point parameters, clip planes
  Pixels,         // gl_pixels.cpp: raster position, bitmaps, pixel rectangles, accumulation
  Eval,           // gl_eval.cpp: evaluators, selection and feedback
  VertexData,     // gl_buffers.cpp: buffer objects, more attributes and arrays, multi-draw
  Texture,        // gl_texture.cpp: texture objects, images, environments, coordinates
  NoEffect,       // cannot change a pixel of an RGBA visual without multisampling
};

CallGroup call_group(trace::CallId id);

}  // namespace gfx
