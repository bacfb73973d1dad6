#include "primitive_assembly.h"

namespace gfx {

bool is_valid_mode(GLenum mode) { return mode <= GL_POLYGON; }

PrimKind kind_of_mode(GLenum mode) {
  if (mode == GL_POINTS) return PrimKind::Point;
  if (mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP) return PrimKind::Line;
  return PrimKind::Triangle;
}

uint64_t primitive_count(GLenum mode, uint64_t n) {
  switch (mode) {
    case GL_POINTS: return n;
    case GL_LINES: return n / 2;
    case GL_LINE_STRIP: return n >= 2 ? n - 1 : 0;
    case GL_LINE_LOOP: return n >= 2 ? n : 0;
    case GL_TRIANGLES: return n / 3;
    case GL_TRIANGLE_STRIP: case GL_TRIANGLE_FAN: case GL_POLYGON: return n >= 3 ? n - 2 : 0;
    case GL_QUADS: return (n / 4) * 2;
    case GL_QUAD_STRIP: return n >= 4 ? ((n - 2) / 2) * 2 : 0;
    default: return 0;
  }
}

}  // namespace gfx
