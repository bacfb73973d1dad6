// TraceStats: calls, frames, and primitives after GL's assembly rules,
// through immediate mode, vertex arrays and display lists.
#include <gtest/gtest.h>

#include <cstring>

#include "trace_stats.h"

namespace gfx::trace {
namespace {

constexpr double kCompile = 0x1300, kCompileAndExecute = 0x1301;

void add_begin_end(TraceStats& s, double mode, int vertices) {
  s.add(make_call(CallId::glBegin, {mode}));
  for (int k = 0; k < vertices; ++k) s.add(make_call(CallId::glVertex3f, {0, 0, 0}));
  s.add(make_call(CallId::glEnd));
}

TEST(AssembledPrimitives, FollowGlRules) {
  EXPECT_EQ(assembled_primitives(0, 5), 5u);   // points
  EXPECT_EQ(assembled_primitives(1, 5), 2u);   // lines
  EXPECT_EQ(assembled_primitives(2, 1), 0u);   // line loop
  EXPECT_EQ(assembled_primitives(2, 4), 4u);
  EXPECT_EQ(assembled_primitives(3, 4), 3u);   // line strip
  EXPECT_EQ(assembled_primitives(3, 1), 0u);
  EXPECT_EQ(assembled_primitives(4, 8), 2u);   // triangles: the 2 left over are dropped
  EXPECT_EQ(assembled_primitives(5, 6), 4u);   // strip
  EXPECT_EQ(assembled_primitives(6, 2), 0u);   // fan
  EXPECT_EQ(assembled_primitives(7, 9), 4u);   // 2 quads, 2 triangles each
  EXPECT_EQ(assembled_primitives(8, 7), 4u);   // quad strip: 2 quads
  EXPECT_EQ(assembled_primitives(8, 3), 0u);
  EXPECT_EQ(assembled_primitives(9, 5), 3u);   // polygon
  EXPECT_EQ(assembled_primitives(10, 5), 0u);  // not a mode
}

TEST(TraceStats, ImmediateModeAndFrames) {
  TraceStats s;
  s.add(make_call(CallId::window, {640, 480}));
  add_begin_end(s, 4, 6);   // 2 triangles
  add_begin_end(s, 1, 4);   // 2 lines
  add_begin_end(s, 0, 3);   // 3 points
  s.add(make_call(CallId::glRectf, {0, 0, 1, 1}));
  s.add(make_call(CallId::present));
  s.add(make_call(CallId::present));
  EXPECT_EQ(s.frames(), 2u);
  EXPECT_EQ(s.drawn().triangles(), 4u);  // 2 + the rect's 2
  EXPECT_EQ(s.drawn().lines(), 2u);
  EXPECT_EQ(s.drawn().points(), 3u);
  EXPECT_EQ(s.drawn().vertices(), 17u);
  EXPECT_EQ(s.calls_of(CallId::glVertex3f), 13u);
  EXPECT_EQ(s.calls(), 1 + 3 * 2 + 13 + 1 + 2u);
  ASSERT_TRUE(s.first_window());
  EXPECT_EQ(s.first_window()->first, 640);
  const auto by_count = s.calls_by_count();
  EXPECT_EQ(by_count.front().first, "glVertex3f");
  EXPECT_EQ(by_count[1].first, "glBegin");  // ties by name: glBegin < glEnd
  EXPECT_EQ(by_count[2].first, "glEnd");
}

TEST(TraceStats, VertexArrays) {
  TraceStats s;
  s.add(make_call(CallId::glDrawArrays, {5, 0, 10}));           // strip: 8 triangles
  s.add(make_call(CallId::glDrawElements, {4, 9, 0x1403, 1}));   // 3 triangles
  s.add(make_call(CallId::glDrawRangeElements, {1, 0, 9, 6, 0x1403, 1}));  // 3 lines
  s.add(make_call(CallId::glBegin, {4}));
  for (int k = 0; k < 3; ++k) s.add(make_call(CallId::glArrayElement, {static_cast<double>(k)}));
  s.add(make_call(CallId::glEnd));
  EXPECT_EQ(s.drawn().triangles(), 12u);
  EXPECT_EQ(s.drawn().lines(), 3u);
  EXPECT_EQ(s.drawn().vertices(), 28u);
  EXPECT_EQ(s.drawn().rows[5].batches, 1u);
}

TEST(TraceStats, InvalidCallsDrawNothing) {
  TraceStats s;
  s.add(make_call(CallId::glDrawArrays, {4, 0, -3}));
  s.add(make_call(CallId::glDrawArrays, {12, 0, 3}));
  s.add(make_call(CallId::glEnd));
  s.add(make_call(CallId::glBegin, {0x1234}));
  s.add(make_call(CallId::glVertex3f, {0, 0, 0}));  // outside glBegin: no vertex
  EXPECT_EQ(s.invalid_calls(), 4u);
  EXPECT_TRUE(s.drawn().empty());
}

TEST(TraceStats, DisplayListsCountWhenExecuted) {
  TraceStats s;
  s.add(make_call(CallId::glNewList, {1, kCompile}));
  add_begin_end(s, 4, 3);
  s.add(make_call(CallId::glEndList));
  EXPECT_EQ(s.drawn().triangles(), 0u);  // compiled, not drawn
  s.add(make_call(CallId::glCallList, {1}));
  s.add(make_call(CallId::glCallList, {1}));
  s.add(make_call(CallId::glCallList, {77}));  // no such list: nothing
  EXPECT_EQ(s.drawn().triangles(), 2u);

  s.add(make_call(CallId::glNewList, {2, kCompileAndExecute}));
  add_begin_end(s, 4, 6);
  s.add(make_call(CallId::glCallList, {1}));
  s.add(make_call(CallId::glEndList));
  EXPECT_EQ(s.drawn().triangles(), 5u);  // executed once while compiled
  s.add(make_call(CallId::glCallList, {2}));
  EXPECT_EQ(s.drawn().triangles(), 8u);  // its own 2 and list 1's 1
  EXPECT_EQ(s.lists_compiled(), 2u);

  // Redefining list 1 changes what list 2 draws (GL binds at execution).
  s.add(make_call(CallId::glNewList, {1, kCompile}));
  add_begin_end(s, 4, 30);
  s.add(make_call(CallId::glEndList));
  s.add(make_call(CallId::glCallList, {2}));
  EXPECT_EQ(s.drawn().triangles(), 8u + 2 + 10);

  s.add(make_call(CallId::glDeleteLists, {1, 2}));
  s.add(make_call(CallId::glCallList, {2}));
  EXPECT_EQ(s.drawn().triangles(), 20u);
}

TEST(TraceStats, NestedListsStopAtTheNestingLimitAndSaturate) {
  TraceStats s;
  s.add(make_call(CallId::glNewList, {1, kCompile}));
  add_begin_end(s, 4, 3);
  s.add(make_call(CallId::glCallList, {1}));  // calls itself
  s.add(make_call(CallId::glEndList));
  s.add(make_call(CallId::glCallList, {1}));
  EXPECT_EQ(s.drawn().triangles(), 64u);  // GL's nesting limit
  // Lists that each call the next twice, 70 deep: 2^64 and more saturates.
  for (int k = 100; k < 170; ++k) {
    s.add(make_call(CallId::glNewList, {static_cast<double>(k), kCompile}));
    if (k == 169) add_begin_end(s, 4, 3);
    s.add(make_call(CallId::glCallList, {static_cast<double>(k + 1)}));
    s.add(make_call(CallId::glCallList, {static_cast<double>(k + 1)}));
    s.add(make_call(CallId::glEndList));
  }
  s.add(make_call(CallId::glCallList, {100}));
  EXPECT_EQ(s.drawn().triangles(), 64u);  // list 169 is 70 deep: past the limit
  s.add(make_call(CallId::glCallList, {106}));  // 169 is 64th level: 2^63 executions
  EXPECT_EQ(s.drawn().triangles(), 64u + (uint64_t{1} << 63));
  s.add(make_call(CallId::glCallList, {106}));
  EXPECT_EQ(s.drawn().triangles(), UINT64_MAX);
}

TEST(TraceStats, CallListsReadNamesFromADataBlock) {
  TraceStats s;
  s.add(make_call(CallId::glNewList, {5, kCompile}));
  add_begin_end(s, 0, 1);
  s.add(make_call(CallId::glEndList));
  const uint8_t names[] = {2, 2, 9};
  s.add(make_data(1, ElemType::U8, names, sizeof names));
  s.add(make_call(CallId::glListBase, {3}));
  s.add(make_call(CallId::glCallLists, {3, 0x1401, 1}));  // lists 5, 5, 12
  EXPECT_EQ(s.drawn().points(), 2u);
  s.add(make_call(CallId::glCallLists, {4, 0x1401, 1}));  // past the block
  s.add(make_call(CallId::glCallLists, {1, 0x1401, 2}));  // no such block
  EXPECT_EQ(s.unresolved_call_lists(), 2u);
  EXPECT_EQ(s.data_blocks(), 1u);
  EXPECT_EQ(s.data_bytes(), 3u);
}

TEST(TraceStats, Unmodelled) {
  TraceStats s;
  Call u;
  u.id = CallId::unmodelled;
  for (const char* name : {"glFoo", "glBar", "glFoo"}) {
    u.data.assign(name, name + std::strlen(name));
    s.add(u);
  }
  ASSERT_EQ(s.unmodelled_by_count().size(), 2u);
  EXPECT_EQ(s.unmodelled_by_count()[0].first, "glFoo");
  EXPECT_EQ(s.unmodelled_by_count()[0].second, 2u);
  EXPECT_EQ(s.unmodelled_calls(), 3u);
}

}  // namespace
}  // namespace gfx::trace
