// Primitive assembly: turns a draw's vertex sequence into points, lines and
// triangles for every glBegin mode.
//
// Fidelity note: GL 1.5 section 2.6.1 and Table 2.8, in the vertex orders
// Mesa llvmpipe emits (MESA_RULES.md section 7), which matter because the
// float attribute setup is not symmetric in its vertices. Strips alternate
// the winding so every triangle keeps the strip's orientation; the
// provoking vertex (flat shading colour) is the last vertex of each
// primitive, except GL_POLYGON, where it is the first. Quads, quad strips
// and polygons are split into triangles, with an edge mask telling which
// edges belong to the original polygon (for glPolygonMode GL_LINE). A quad
// a,b,c,d is split on the a-c diagonal when llvmpipe does (smooth shading,
// non-indexed, nothing clipped in the draw) and on b-d otherwise.
// Incomplete trailing primitives are dropped, as GL does.
#pragma once

#include <GL/gl.h>

#include <cstdint>

namespace gfx {

enum class PrimKind : uint8_t { Point, Line, Triangle };

struct AssembledPrim {
  PrimKind kind;
  uint32_t v[3];        // positions in the draw's vertex sequence
  uint32_t provoking;   // position of the vertex whose colour flat shading uses
  uint8_t edge_mask;    // triangles: bit i set if edge v[i]->v[(i+1)%3] is a polygon edge
  uint32_t polygon;     // index of the source polygon (a quad's two triangles share it)
};

bool is_valid_mode(GLenum mode);
PrimKind kind_of_mode(GLenum mode);
// Number of primitives `count` vertices make in `mode` (after splitting quads
// and polygons into triangles).
uint64_t primitive_count(GLenum mode, uint64_t count);

// How llvmpipe decomposes quads and quad strips: AC on its fast path
// (smooth, non-indexed, nothing clipped), BD on the draw pipeline path.
enum class QuadSplit : uint8_t { AC, BD };

// Calls emit(const AssembledPrim&) for each primitive of the sequence.
template <class Emit>
void assemble(GLenum mode, uint32_t count, QuadSplit split, Emit&& emit) {
  auto tri = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t prov, uint8_t edges, uint32_t poly) {
    emit(AssembledPrim{PrimKind::Triangle, {a, b, c}, prov, edges, poly});
  };
  auto line = [&](uint32_t a, uint32_t b, uint32_t poly) {
    emit(AssembledPrim{PrimKind::Line, {a, b, b}, b, 0, poly});
  };
  switch (mode) {
    case GL_POINTS:
      for (uint32_t i = 0; i < count; ++i) emit(AssembledPrim{PrimKind::Point, {i, i, i}, i, 0, i});
      break;
    case GL_LINES:
      for (uint32_t i = 0; i + 1 < count; i += 2) line(i, i + 1, i / 2);
      break;
    case GL_LINE_STRIP:
      for (uint32_t i = 0; i + 1 < count; ++i) line(i, i + 1, i);
      break;
    case GL_LINE_LOOP:
      if (count < 2) break;
      for (uint32_t i = 0; i + 1 < count; ++i) line(i, i + 1, i);
      line(count - 1, 0, count - 1);
      break;
    case GL_TRIANGLES:
      for (uint32_t i = 0; i + 2 < count; i += 3) tri(i, i + 1, i + 2, i + 2, 7, i / 3);
      break;
    case GL_TRIANGLE_STRIP:
      for (uint32_t i = 0; i + 2 < count; ++i) {
        if (i % 2 == 0)
          tri(i, i + 1, i + 2, i + 2, 7, i);
        else
          tri(i + 1, i, i + 2, i + 2, 7, i);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (uint32_t i = 1; i + 1 < count; ++i) tri(0, i, i + 1, i + 1, 7, i - 1);
      break;
    case GL_QUADS:
      for (uint32_t a = 0; a + 3 < count; a += 4) {
        const uint32_t b = a + 1, c = a + 2, d = a + 3;
        if (split == QuadSplit::AC) {
          tri(a, b, c, d, 0b011, a / 4);
          tri(a, c, d, d, 0b110, a / 4);
        } else {
          tri(a, b, d, d, 0b101, a / 4);
          tri(b, c, d, d, 0b011, a / 4);
        }
      }
      break;
    case GL_QUAD_STRIP:
      // Quad q is (a, b, d, c) in GL's order, provoking d. Mesa's draw
      // pipeline (used when the draw has clipped vertices) emits the two
      // triangles in the other order.
      for (uint32_t a = 0; a + 3 < count; a += 2) {
        const uint32_t b = a + 1, c = a + 2, d = a + 3;
        if (split == QuadSplit::BD) {
          tri(c, a, d, d, 0b101, a / 2);
          tri(a, b, d, d, 0b011, a / 2);
        } else {
          tri(a, b, d, d, 0b011, a / 2);
          tri(c, a, d, d, 0b101, a / 2);
        }
      }
      break;
    case GL_POLYGON:
      for (uint32_t i = 2; i < count; ++i) {
        uint8_t edges = 0b001;               // v[i-1] -> v[i]
        if (i + 1 == count) edges |= 0b010;  // v[last] -> v0
        if (i == 2) edges |= 0b100;          // v0 -> v1
        tri(i - 1, i, 0, 0, edges, 0);
      }
      break;
    default:
      break;
  }
}

}  // namespace gfx
