// Generic dispatch of trace calls to the real GL function of the same name.
//
// Each call of traces/calls.def is bound at compile time to the GL function
// with its name; the GL prototype's own parameter types decide how every
// argument is converted, and a static_assert proves that the signature
// letters of calls.def match those types (GLfloat for f, GLenum for e...).
// Array parameters (glVertex3fv, glLightfv, glLoadMatrixd, glRectfv) get a
// pointer to the call's values, zero-padded to 16 so that GL never reads
// past them. Calls that take client memory, change client-array state or
// are trace structure (window, present, data, unmodelled) have no generic
// handler: the reference renderer runs them itself.
#pragma once

#include "call.h"

namespace gfx::ref {

using GlHandler = void (*)(const trace::Call&);

// The handler that calls GL for `id`, or nullptr when the renderer must
// handle the call itself. Throws ReplayError when a call's argument count
// does not fit its GL function.
GlHandler generic_gl_handler(trace::CallId id);

// True for the calls that generic_gl_handler leaves to the renderer.
bool needs_renderer(trace::CallId id);

}  // namespace gfx::ref
