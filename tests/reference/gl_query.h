// Small helpers over GL queries, shared by the reference renderer's files.
// GL refuses most calls between an executed glBegin and glEnd, queries
// included, writing nothing: a value left at a sentinel tells so.
#pragma once

#include <GL/gl.h>

#include <climits>

#include "call.h"

namespace gfx::ref::gl {

inline constexpr GLint kUnset = INT_MIN;

inline GLint get_integer(GLenum pname) {
  GLint v = kUnset;
  glGetIntegerv(pname, &v);
  return v;
}

// Whether GL is between an executed glBegin and glEnd, where it refuses
// the calls that change client or list state.
inline bool inside_begin_end() { return get_integer(GL_LIST_INDEX) == kUnset; }

inline GLenum as_enum(const trace::Call& c, size_t k) { return c.args[k].as_enum(); }
inline GLint as_int(const trace::Call& c, size_t k) { return static_cast<GLint>(c.args[k].as_int()); }

}  // namespace gfx::ref::gl
