// Primitive assembly: for every glBegin mode and 0..7 vertices, the exact
// vertex orders and provoking vertices of MESA_RULES.md section 7
// (lp_setup_vbuf.c, provoking vertex LAST), written out below from that
// table (indices count from the start of the primitive, i is the index of
// the vertex that completes a primitive), incomplete primitives dropped,
// and primitive_count agreeing with what assemble emits.
#include <gtest/gtest.h>

#include <vector>

#include "assembly/primitive_assembly.h"

namespace gfx {
namespace {

struct Prim {
  PrimKind kind;
  std::vector<uint32_t> v;
  uint32_t provoking;
  bool operator==(const Prim& o) const { return kind == o.kind && v == o.v && provoking == o.provoking; }
};

std::ostream& operator<<(std::ostream& os, const Prim& p) {
  os << (p.kind == PrimKind::Point ? "P(" : p.kind == PrimKind::Line ? "L(" : "T(");
  for (size_t k = 0; k < p.v.size(); ++k) os << (k ? "," : "") << p.v[k];
  return os << " prov " << p.provoking << ")";
}

std::vector<Prim> assembled(GLenum mode, uint32_t n, QuadSplit split = QuadSplit::AC) {
  std::vector<Prim> out;
  assemble(mode, n, split, [&](const AssembledPrim& p) {
    const size_t k = p.kind == PrimKind::Point ? 1 : p.kind == PrimKind::Line ? 2 : 3;
    out.push_back({p.kind, std::vector<uint32_t>(p.v, p.v + k), p.provoking});
  });
  return out;
}

Prim T(uint32_t a, uint32_t b, uint32_t c, uint32_t prov) { return {PrimKind::Triangle, {a, b, c}, prov}; }
Prim L(uint32_t a, uint32_t b) { return {PrimKind::Line, {a, b}, b}; }

// The table of section 7, per mode, for n vertices.
std::vector<Prim> expected(GLenum mode, uint32_t n, QuadSplit split) {
  std::vector<Prim> e;
  switch (mode) {
    case GL_POINTS:
      for (uint32_t i = 0; i < n; ++i) e.push_back({PrimKind::Point, {i}, i});
      break;
    case GL_LINES:
      for (uint32_t i = 1; i < n; i += 2) e.push_back(L(i - 1, i));
      break;
    case GL_LINE_STRIP:
      for (uint32_t i = 1; i < n; ++i) e.push_back(L(i - 1, i));
      break;
    case GL_LINE_LOOP:
      for (uint32_t i = 1; i < n; ++i) e.push_back(L(i - 1, i));
      if (n >= 2) e.push_back(L(n - 1, 0));
      break;
    case GL_TRIANGLES:  // (i-2, i-1, i), i = 2, 5, 8, ...
      for (uint32_t i = 2; i < n; i += 3) e.push_back(T(i - 2, i - 1, i, i));
      break;
    case GL_TRIANGLE_STRIP:  // i even: (i-2, i-1, i); odd: (i-1, i-2, i)
      for (uint32_t i = 2; i < n; ++i)
        e.push_back(i % 2 == 0 ? T(i - 2, i - 1, i, i) : T(i - 1, i - 2, i, i));
      break;
    case GL_TRIANGLE_FAN:  // (0, i-1, i)
      for (uint32_t i = 2; i < n; ++i) e.push_back(T(0, i - 1, i, i));
      break;
    case GL_POLYGON:  // (i-1, i, 0), flat colour from vertex 0
      for (uint32_t i = 2; i < n; ++i) e.push_back(T(i - 1, i, 0, 0));
      break;
    case GL_QUAD_STRIP:  // a = i-3, b = i-2, c = i-1, d = i (i = 3, 5, ..): (a,b,d), (c,a,d);
      // on the draw-pipeline path (BD) the two in the other order (commit 06b1919)
      for (uint32_t i = 3; i < n; i += 2) {
        const Prim abd = T(i - 3, i - 2, i, i), cad = T(i - 1, i - 3, i, i);
        e.push_back(split == QuadSplit::AC ? abd : cad);
        e.push_back(split == QuadSplit::AC ? cad : abd);
      }
      break;
    case GL_QUADS:  // AC: (a,b,c), (a,c,d); BD: (a,b,d), (b,c,d); provoking d
      for (uint32_t a = 0; a + 3 < n; a += 4) {
        const uint32_t b = a + 1, c = a + 2, d = a + 3;
        if (split == QuadSplit::AC) {
          e.push_back(T(a, b, c, d));
          e.push_back(T(a, c, d, d));
        } else {
          e.push_back(T(a, b, d, d));
          e.push_back(T(b, c, d, d));
        }
      }
      break;
  }
  return e;
}

const GLenum kModes[] = {GL_POINTS,         GL_LINES,        GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                         GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,     GL_QUAD_STRIP, GL_POLYGON};

TEST(Assembly, EveryModeZeroToSevenVertices) {
  for (GLenum mode : kModes)
    for (uint32_t n = 0; n <= 7; ++n)
      for (QuadSplit split : {QuadSplit::AC, QuadSplit::BD}) {
        const auto got = assembled(mode, n, split);
        EXPECT_EQ(got, expected(mode, n, split)) << "mode " << mode << " n " << n;
        EXPECT_EQ(got.size(), primitive_count(mode, n)) << "mode " << mode << " n " << n;
      }
}

// Spelled out for six vertices, as a reader of the table would list them.
TEST(Assembly, SixVerticesLiterally) {
  EXPECT_EQ(assembled(GL_TRIANGLES, 6), (std::vector<Prim>{T(0, 1, 2, 2), T(3, 4, 5, 5)}));
  EXPECT_EQ(assembled(GL_TRIANGLE_STRIP, 6),
            (std::vector<Prim>{T(0, 1, 2, 2), T(2, 1, 3, 3), T(2, 3, 4, 4), T(4, 3, 5, 5)}));
  EXPECT_EQ(assembled(GL_TRIANGLE_FAN, 6),
            (std::vector<Prim>{T(0, 1, 2, 2), T(0, 2, 3, 3), T(0, 3, 4, 4), T(0, 4, 5, 5)}));
  EXPECT_EQ(assembled(GL_POLYGON, 6),
            (std::vector<Prim>{T(1, 2, 0, 0), T(2, 3, 0, 0), T(3, 4, 0, 0), T(4, 5, 0, 0)}));
  EXPECT_EQ(assembled(GL_QUAD_STRIP, 6),
            (std::vector<Prim>{T(0, 1, 3, 3), T(2, 0, 3, 3), T(2, 3, 5, 5), T(4, 2, 5, 5)}));
  EXPECT_EQ(assembled(GL_QUAD_STRIP, 6, QuadSplit::BD),
            (std::vector<Prim>{T(2, 0, 3, 3), T(0, 1, 3, 3), T(4, 2, 5, 5), T(2, 3, 5, 5)}));
  EXPECT_EQ(assembled(GL_QUADS, 6, QuadSplit::AC), (std::vector<Prim>{T(0, 1, 2, 3), T(0, 2, 3, 3)}));
  EXPECT_EQ(assembled(GL_QUADS, 6, QuadSplit::BD), (std::vector<Prim>{T(0, 1, 3, 3), T(1, 2, 3, 3)}));
  EXPECT_EQ(assembled(GL_LINE_LOOP, 3), (std::vector<Prim>{L(0, 1), L(1, 2), L(2, 0)}));
  EXPECT_EQ(assembled(GL_LINE_LOOP, 2), (std::vector<Prim>{L(0, 1), L(1, 0)}));
  EXPECT_EQ(assembled(GL_LINES, 5), (std::vector<Prim>{L(0, 1), L(2, 3)}));
}

// Strips keep their orientation: every strip triangle of a zig-zag whose
// first triangle is counter-clockwise is counter-clockwise.
TEST(Assembly, StripTrianglesKeepTheWinding) {
  // Zig-zag: even vertices at y = 0, odd at y = 1, x = i.
  const auto cross = [](uint32_t a, uint32_t b, uint32_t c) {
    const auto x = [](uint32_t i) { return static_cast<double>(i); };
    const auto y = [](uint32_t i) { return static_cast<double>(i % 2); };
    return (x(b) - x(a)) * (y(c) - y(a)) - (y(b) - y(a)) * (x(c) - x(a));
  };
  const auto tris = assembled(GL_TRIANGLE_STRIP, 12);
  ASSERT_EQ(tris.size(), 10u);
  const double first = cross(tris[0].v[0], tris[0].v[1], tris[0].v[2]);
  for (const Prim& t : tris) EXPECT_GT(cross(t.v[0], t.v[1], t.v[2]) * first, 0) << t;
  const auto qs = assembled(GL_QUAD_STRIP, 12);
  for (const Prim& t : qs) EXPECT_GT(cross(t.v[0], t.v[1], t.v[2]) * first, 0) << t;
}

// The edge flags of a split polygon name each boundary edge exactly once
// and no diagonal.
TEST(Assembly, EdgeFlagsMarkThePolygonBoundary) {
  for (GLenum mode : {GL_POLYGON, GL_QUADS}) {
    for (QuadSplit split : {QuadSplit::AC, QuadSplit::BD}) {
      const uint32_t n = mode == GL_QUADS ? 4 : 7;
      std::vector<int> boundary(n, 0);  // edge i -> i+1 mod n
      int other = 0;
      assemble(mode, n, split, [&](const AssembledPrim& p) {
        for (int e = 0; e < 3; ++e) {
          if (!(p.edge_mask & (1u << e))) continue;
          const uint32_t a = p.v[e], b = p.v[(e + 1) % 3];
          if ((a + 1) % n == b) ++boundary[a];
          else if ((b + 1) % n == a) ++boundary[b];
          else ++other;
        }
      });
      for (uint32_t i = 0; i < n; ++i) EXPECT_EQ(boundary[i], 1) << mode << " edge " << i;
      EXPECT_EQ(other, 0) << mode;
    }
  }
}

TEST(Assembly, CountsForLargeAndInvalid) {
  for (GLenum mode : kModes)
    for (uint32_t n : {8u, 9u, 10u, 11u, 101u, 1000u}) EXPECT_EQ(assembled(mode, n).size(), primitive_count(mode, n));
  EXPECT_FALSE(is_valid_mode(GL_POLYGON + 1));
  EXPECT_EQ(primitive_count(GL_POLYGON + 1, 10), 0u);
  EXPECT_TRUE(assembled(GL_POLYGON + 1, 10).empty());
  EXPECT_EQ(kind_of_mode(GL_LINE_LOOP), PrimKind::Line);
  EXPECT_EQ(kind_of_mode(GL_QUAD_STRIP), PrimKind::Triangle);
}

}  // namespace
}  // namespace gfx
