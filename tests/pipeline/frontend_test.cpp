// GlFrontEnd: GL 1.x state-machine semantics as the hardware sees them,
// through a sink that records the commands: GL errors (counted in
// Diagnostics, the call ignored), display lists, client arrays, the
// attribute stack, glRect, glColorMaterial.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "frontend_test_util.h"

namespace gfx::ptest {
namespace {

using ::testing::HasSubstr;
using trace::ElemType;
using trace::TraceError;

class FrontEnd : public ::testing::Test {
 protected:
  void SetUp() override { feed(CallId::window, {16, 16}); }
  void triangle(double x = 0) {
    feed(CallId::glBegin, {GL_TRIANGLES});
    feed(CallId::glVertex2f, {x, 0});
    feed(CallId::glVertex2f, {x + 1, 0});
    feed(CallId::glVertex2f, {x, 1});
    feed(CallId::glEnd);
  }
  void point(double x = 0) {
    feed(CallId::glBegin, {GL_POINTS});
    feed(CallId::glVertex2f, {x, 0});
    feed(CallId::glEnd);
  }
  template <class T>
  void data(uint32_t id, const std::vector<T>& v, ElemType type) {
    feed(trace::make_data(id, type, v.data(), v.size() * sizeof(T)));
  }
  const RenderState& last_state() const { return *sink.draws.back().state; }
  // The TraceError message of `c`, or "" if it did not throw.
  std::string error_of(Call c) {
    try {
      feed(std::move(c));
    } catch (const TraceError& e) {
      return e.what();
    }
    return "";
  }

  RecordingSink sink;
  Diagnostics diag;
  GlFrontEnd fe{sink, diag, "front.gtr", trace::TraceFormat::Text};
  CallFeeder feed{fe};
};

// Mesa's stack depths: modelview 32, projection 32, texture 10. A push on a
// full stack is GL_STACK_OVERFLOW and does nothing; a pop of the last
// matrix is GL_STACK_UNDERFLOW and does nothing.
TEST_F(FrontEnd, MatrixStackOverflowAndUnderflowAreIgnoredErrors) {
  feed(CallId::glMatrixMode, {GL_MODELVIEW});
  feed(CallId::glTranslatef, {1, 0, 0});  // level 1
  for (int k = 0; k < 31; ++k) feed(CallId::glPushMatrix);
  EXPECT_EQ(gl_errors(diag), 0u);
  feed(CallId::glPushMatrix);  // a 33rd level: refused
  EXPECT_EQ(gl_errors(diag, "GL_STACK_OVERFLOW"), 1u);
  feed(CallId::glTranslatef, {0, 2, 0});  // on level 32
  feed(CallId::glPopMatrix);              // back to level 31: translate(1, 0, 0)
  point();
  EXPECT_EQ(last_state().transform.modelview.at(0, 3), 1.0f);
  EXPECT_EQ(last_state().transform.modelview.at(1, 3), 0.0f);
  for (int k = 0; k < 30; ++k) feed(CallId::glPopMatrix);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_UNDERFLOW"), 0u);
  feed(CallId::glPopMatrix);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_UNDERFLOW"), 1u);
  point();
  EXPECT_EQ(last_state().transform.modelview.at(0, 3), 1.0f);

  feed(CallId::glMatrixMode, {GL_TEXTURE});
  for (int k = 0; k < 10; ++k) feed(CallId::glPushMatrix);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_OVERFLOW"), 2u);  // the 10th push: depth 10 is the limit
  feed(CallId::glMatrixMode, {GL_PROJECTION});
  for (int k = 0; k < 32; ++k) feed(CallId::glPushMatrix);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_OVERFLOW"), 3u);
  feed(CallId::glPopMatrix);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_UNDERFLOW"), 1u);
}

TEST_F(FrontEnd, BeginInsideBeginIsAnErrorAndTheFirstContinues) {
  feed(CallId::glBegin, {GL_TRIANGLES});
  feed(CallId::glVertex2f, {0, 0});
  feed(CallId::glVertex2f, {1, 0});
  feed(CallId::glBegin, {GL_POINTS});
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_OPERATION: glBegin"), 1u);
  feed(CallId::glEnable, {GL_DEPTH_TEST});  // not allowed inside either
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_OPERATION: glEnable"), 1u);
  feed(CallId::glVertex2f, {0, 1});
  feed(CallId::glEnd);
  ASSERT_EQ(sink.draws.size(), 1u);
  EXPECT_EQ(sink.draws[0].mode, static_cast<GLenum>(GL_TRIANGLES));
  EXPECT_EQ(sink.draws[0].vertices.size(), 3u);
  EXPECT_TRUE(sink.draws[0].immediate);
  EXPECT_FALSE(last_state().depth.test_enabled);
  feed(CallId::glEnd);
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_OPERATION: glEnd"), 1u);
  // A vertex outside glBegin/glEnd draws nothing.
  feed(CallId::glVertex2f, {3, 3});
  EXPECT_EQ(sink.draws.size(), 1u);
  // An empty glBegin/glEnd draws nothing either.
  feed(CallId::glBegin, {GL_TRIANGLES});
  feed(CallId::glEnd);
  EXPECT_EQ(sink.draws.size(), 1u);
}

TEST_F(FrontEnd, CompileOnlyVersusCompileAndExecute) {
  feed(CallId::glNewList, {1, GL_COMPILE});
  feed(CallId::glColor3f, {1, 0, 0});
  triangle();
  feed(CallId::glEndList);
  EXPECT_TRUE(sink.draws.empty());
  point();  // the list's glColor did not run: the current colour is still white
  EXPECT_EQ(sink.draws.back().vertices[0].color.y, 1.0f);
  feed(CallId::glCallList, {1});
  ASSERT_EQ(sink.draws.size(), 2u);
  EXPECT_EQ(sink.draws[1].mode, static_cast<GLenum>(GL_TRIANGLES));
  EXPECT_EQ(sink.draws[1].vertices[0].color.x, 1.0f);
  EXPECT_EQ(sink.draws[1].vertices[0].color.y, 0.0f);

  feed(CallId::glNewList, {2, GL_COMPILE_AND_EXECUTE});
  feed(CallId::glColor3f, {0, 0, 1});
  triangle();
  feed(CallId::glEndList);
  EXPECT_EQ(sink.draws.size(), 3u);
  EXPECT_EQ(sink.draws[2].vertices[0].color.z, 1.0f);
  feed(CallId::glCallList, {2});
  EXPECT_EQ(sink.draws.size(), 4u);
  EXPECT_EQ(fe.stats().list_calls, 2u);
}

TEST_F(FrontEnd, NestedListsAndSelfCallPastTheNestingLimit) {
  feed(CallId::glNewList, {1, GL_COMPILE});
  triangle();
  feed(CallId::glEndList);
  feed(CallId::glNewList, {2, GL_COMPILE});
  feed(CallId::glCallList, {1});
  feed(CallId::glCallList, {1});
  feed(CallId::glEndList);
  feed(CallId::glCallList, {2});
  EXPECT_EQ(sink.draws.size(), 2u);

  // List 3 draws and calls itself: calls at depths 0..63 run (64 draws, the
  // GL nesting limit Mesa has), the 65th is GL_INVALID_OPERATION.
  feed(CallId::glNewList, {3, GL_COMPILE});
  triangle();
  feed(CallId::glCallList, {3});
  feed(CallId::glEndList);
  feed(CallId::glCallList, {3});
  EXPECT_EQ(sink.draws.size(), 2u + GlFrontEnd::kMaxListNesting);
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_OPERATION: glCallList"), 1u);
  // The depth unwound: it works again, and lists still nest.
  feed(CallId::glCallList, {3});
  EXPECT_EQ(sink.draws.size(), 2u + 2 * GlFrontEnd::kMaxListNesting);
  feed(CallId::glCallList, {2});
  EXPECT_EQ(sink.draws.size(), 4u + 2 * GlFrontEnd::kMaxListNesting);
}

TEST_F(FrontEnd, DeleteLists) {
  for (int id = 1; id <= 3; ++id) {
    feed(CallId::glNewList, {double(id), GL_COMPILE});
    point(id);
    feed(CallId::glEndList);
  }
  feed(CallId::glDeleteLists, {1, 2});  // 1 and 2
  feed(CallId::glCallList, {1});
  feed(CallId::glCallList, {2});
  EXPECT_TRUE(sink.draws.empty());
  feed(CallId::glCallList, {3});
  EXPECT_EQ(sink.draws.size(), 1u);
  feed(CallId::glCallList, {99});  // never defined: nothing, no error
  EXPECT_EQ(gl_errors(diag), 0u);
}

// glListBase(10), glCallLists(3, GL_UNSIGNED_BYTE, {2, 0, 1}): lists 12, 10, 11.
TEST_F(FrontEnd, CallListsWithListBase) {
  for (int k = 0; k < 3; ++k) {
    feed(CallId::glNewList, {double(10 + k), GL_COMPILE});
    point(k);
    feed(CallId::glEndList);
  }
  feed(CallId::glListBase, {10});
  data<uint8_t>(5, {2, 0, 1}, ElemType::U8);
  feed(CallId::glCallLists, {3, GL_UNSIGNED_BYTE, 5});
  ASSERT_EQ(sink.draws.size(), 3u);
  EXPECT_EQ(sink.draws[0].vertices[0].position.x, 2.0f);
  EXPECT_EQ(sink.draws[1].vertices[0].position.x, 0.0f);
  EXPECT_EQ(sink.draws[2].vertices[0].position.x, 1.0f);
  // GL_2_BYTES: big-endian pairs {0, 1}, {0, 2} -> 11, 12.
  data<uint8_t>(6, {0, 1, 0, 2}, ElemType::U8);
  feed(CallId::glCallLists, {2, GL_2_BYTES, 6});
  ASSERT_EQ(sink.draws.size(), 5u);
  EXPECT_EQ(sink.draws[3].vertices[0].position.x, 1.0f);
  EXPECT_EQ(sink.draws[4].vertices[0].position.x, 2.0f);
  // Reading past the block is a trace error naming the call's line.
  const std::string e = error_of(make_call(CallId::glCallLists, {4, GL_UNSIGNED_BYTE, 5}));
  EXPECT_THAT(e, HasSubstr("front.gtr:" + std::to_string(feed.line()) + ": error:"));
  EXPECT_THAT(e, HasSubstr("past the end of data block 5"));
}

class ClientArrays : public FrontEnd {
 protected:
  // Four vertices at x = 10, 20, 30, 40 (y = k).
  void positions() {
    data<float>(1, {10, 0, 20, 1, 30, 2, 40, 3}, ElemType::F32);
    feed(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1});
    feed(CallId::glEnableClientState, {GL_VERTEX_ARRAY});
  }
};

TEST_F(ClientArrays, OutOfRangeIsATraceErrorWithTheLocation) {
  positions();
  feed(CallId::glDrawArrays, {GL_TRIANGLES, 1, 3});  // indices 1..3: fine
  ASSERT_EQ(sink.draws.size(), 1u);
  std::string e = error_of(make_call(CallId::glDrawArrays, {GL_TRIANGLES, 2, 3}));  // index 4
  EXPECT_THAT(e, HasSubstr("front.gtr:" + std::to_string(feed.line()) + ": error: vertex array reads 40 bytes"));
  EXPECT_THAT(e, HasSubstr("the block has 32"));
  data<uint16_t>(2, {0, 1, 7}, ElemType::U16);
  e = error_of(make_call(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 2}));
  EXPECT_THAT(e, HasSubstr("front.gtr:" + std::to_string(feed.line()) + ": error: vertex array"));
  e = error_of(make_call(CallId::glDrawElements, {GL_TRIANGLES, 4, GL_UNSIGNED_SHORT, 2}));  // 8 bytes of 6
  EXPECT_THAT(e, HasSubstr("indices: 8 bytes at offset 0 run past the end of data block 2 (6 bytes)"));
  feed(CallId::glBegin, {GL_POINTS});
  e = error_of(make_call(CallId::glArrayElement, {4}));
  EXPECT_THAT(e, HasSubstr(": error: vertex array reads"));
  feed(CallId::glEnd);
  e = error_of(make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 77}));
  EXPECT_THAT(e, HasSubstr("pointer @77 names no data block"));
  // A compiled draw dereferences at compile time, so it fails there.
  feed(CallId::glNewList, {1, GL_COMPILE});
  e = error_of(make_call(CallId::glDrawArrays, {GL_POINTS, 0, 5}));
  EXPECT_THAT(e, HasSubstr("front.gtr:" + std::to_string(feed.line()) + ": error: vertex array"));
  EXPECT_EQ(sink.draws.size(), 1u);
}

TEST_F(ClientArrays, DrawBeforeWindowIsATraceError) {
  RecordingSink s2;
  Diagnostics d2;
  GlFrontEnd fe2(s2, d2, "early.gtr", trace::TraceFormat::Text);
  Call c = make_call(CallId::glClear, {GL_COLOR_BUFFER_BIT});
  c.source_pos = 3;
  try {
    fe2.execute(c);
    ADD_FAILURE() << "no error";
  } catch (const TraceError& e) {
    EXPECT_THAT(e.what(), HasSubstr("early.gtr:3: error: glClear before the trace's first 'window W H'"));
  }
}

TEST_F(ClientArrays, DrawElementsWithEachIndexType) {
  positions();
  data<uint8_t>(3, {3, 0, 2}, ElemType::U8);
  data<uint16_t>(4, {3, 0, 2}, ElemType::U16);
  data<uint32_t>(5, {3, 0, 2}, ElemType::U32);
  feed(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, 3});
  feed(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 4});
  feed(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_INT, 5});
  ASSERT_EQ(sink.draws.size(), 3u);
  const uint32_t bytes[] = {1, 2, 4};
  for (int k = 0; k < 3; ++k) {
    const auto& d = sink.draws[k];
    EXPECT_EQ(d.index_bytes, bytes[k]);
    EXPECT_EQ(d.indices, (std::vector<uint32_t>{3, 0, 2}));
    ASSERT_EQ(d.vertices.size(), 3u);
    EXPECT_EQ(d.vertices[0].position.x, 40.0f);
    EXPECT_EQ(d.vertices[1].position.x, 10.0f);
    EXPECT_EQ(d.vertices[2].position.x, 30.0f);
    EXPECT_EQ(d.vertices[2].position.y, 2.0f);
    EXPECT_EQ(d.vertices[2].position.w, 1.0f);  // size 2: z = 0, w = 1
    EXPECT_FALSE(d.immediate);
  }
  // An offset into the index block: @3+1 -> indices {0, 2}.
  Call c = make_call(CallId::glDrawElements, {GL_LINES, 2, GL_UNSIGNED_BYTE, 3});
  c.args[3].ref.offset = 1;
  feed(c);
  EXPECT_EQ(sink.draws.back().indices, (std::vector<uint32_t>{0, 2}));
  feed(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_FLOAT, 5});
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_ENUM: glDrawElements"), 1u);
}

TEST_F(ClientArrays, InterleavedArrays) {
  // GL_C4UB_V3F: 4 colour bytes then 3 floats, stride 16.
  std::vector<uint8_t> bytes(32);
  const uint8_t c0[4] = {255, 0, 51, 255}, c1[4] = {0, 255, 102, 0};
  const float p0[3] = {1, 2, 3}, p1[3] = {4, 5, 6};
  std::memcpy(&bytes[0], c0, 4);
  std::memcpy(&bytes[4], p0, 12);
  std::memcpy(&bytes[16], c1, 4);
  std::memcpy(&bytes[20], p1, 12);
  data<uint8_t>(1, bytes, ElemType::U8);
  feed(CallId::glInterleavedArrays, {GL_C4UB_V3F, 0, 1});
  feed(CallId::glDrawArrays, {GL_POINTS, 0, 2});
  ASSERT_EQ(sink.draws.size(), 1u);
  const auto& v = sink.draws[0].vertices;
  EXPECT_EQ(v[0].color.x, 1.0f);
  EXPECT_EQ(v[0].color.y, 0.0f);
  EXPECT_FLOAT_EQ(v[0].color.z, 0.2f);  // 51/255
  EXPECT_FLOAT_EQ(v[1].color.z, 0.4f);  // 102/255
  EXPECT_EQ(v[1].color.w, 0.0f);
  EXPECT_EQ(v[0].position.z, 3.0f);
  EXPECT_EQ(v[1].position.x, 4.0f);
  EXPECT_EQ(v[1].position.w, 1.0f);

  // GL_T2F_C4F_N3F_V3F with an explicit stride of 64 bytes (48 used).
  std::vector<float> f(32, -9.0f);
  const float v0[12] = {0.5f, 0.25f, 0.1f, 0.2f, 0.3f, 0.4f, 0, 1, 0, 7, 8, 9};
  const float v1[12] = {1, 0, 1, 1, 1, 1, 0, 0, -1, -7, -8, -9};
  std::memcpy(&f[0], v0, sizeof v0);
  std::memcpy(&f[16], v1, sizeof v1);
  data<float>(2, f, ElemType::F32);
  feed(CallId::glInterleavedArrays, {GL_T2F_C4F_N3F_V3F, 64, 2});
  feed(CallId::glDrawArrays, {GL_POINTS, 0, 2});
  const auto& w = sink.draws.back().vertices;
  EXPECT_EQ(w[0].texcoord.x, 0.5f);
  EXPECT_EQ(w[0].texcoord.y, 0.25f);
  EXPECT_EQ(w[0].texcoord.w, 1.0f);
  EXPECT_EQ(w[0].color.w, 0.4f);
  EXPECT_EQ(w[0].normal.y, 1.0f);
  EXPECT_EQ(w[0].position.x, 7.0f);
  EXPECT_EQ(w[1].normal.z, -1.0f);
  EXPECT_EQ(w[1].position.z, -9.0f);
  // GL_V2F disables the colour, normal and texture arrays it does not name:
  // the current colour (white) is used again.
  data<float>(3, {1, 1, 2, 2}, ElemType::F32);
  feed(CallId::glInterleavedArrays, {GL_V2F, 0, 3});
  feed(CallId::glDrawArrays, {GL_LINES, 0, 2});
  EXPECT_EQ(sink.draws.back().vertices[1].color.y, 1.0f);
  EXPECT_EQ(sink.draws.back().vertices[1].position.x, 2.0f);
}

TEST_F(FrontEnd, PushPopAttribRestoresWhatTheMaskSays) {
  feed(CallId::glPushAttrib, {GL_LIGHTING_BIT});
  feed(CallId::glShadeModel, {GL_FLAT});
  feed(CallId::glEnable, {GL_LIGHTING});
  feed(CallId::glLightfv, {GL_LIGHT0, GL_DIFFUSE, 0.5, 0.5, 0.5, 1});
  feed(CallId::glDepthFunc, {GL_GREATER});
  feed(CallId::glPopAttrib);
  point();
  EXPECT_EQ(last_state().raster.shade_model, static_cast<GLenum>(GL_SMOOTH));
  EXPECT_FALSE(last_state().lighting.enabled);
  EXPECT_EQ(last_state().lighting.lights[0].diffuse.x, 1.0f);
  EXPECT_EQ(last_state().depth.func, static_cast<GLenum>(GL_GREATER));  // not in the mask

  feed(CallId::glPushAttrib, {GL_ENABLE_BIT});
  feed(CallId::glEnable, {GL_DEPTH_TEST});
  feed(CallId::glEnable, {GL_BLEND});
  feed(CallId::glEnable, {GL_CULL_FACE});
  feed(CallId::glEnable, {GL_LIGHT3});
  feed(CallId::glDepthFunc, {GL_EQUAL});
  feed(CallId::glCullFace, {GL_FRONT});
  feed(CallId::glPopAttrib);
  point();
  EXPECT_FALSE(last_state().depth.test_enabled);
  EXPECT_FALSE(last_state().blend.enabled);
  EXPECT_FALSE(last_state().raster.cull_enabled);
  EXPECT_FALSE(last_state().lighting.lights[3].enabled);
  EXPECT_EQ(last_state().depth.func, static_cast<GLenum>(GL_EQUAL));
  EXPECT_EQ(last_state().raster.cull_face, static_cast<GLenum>(GL_FRONT));

  feed(CallId::glPushAttrib, {GL_CURRENT_BIT | GL_VIEWPORT_BIT});
  feed(CallId::glColor3f, {1, 0, 0});
  feed(CallId::glViewport, {1, 2, 3, 4});
  feed(CallId::glDepthRange, {0.25, 0.5});
  feed(CallId::glPopAttrib);
  point();
  EXPECT_EQ(sink.draws.back().vertices[0].color.y, 1.0f);
  EXPECT_EQ(last_state().viewport.width, 16);
  EXPECT_EQ(last_state().viewport.far_val, 1.0);

  feed(CallId::glPushAttrib, {GL_COLOR_BUFFER_BIT});
  feed(CallId::glClearColor, {0.5, 0.5, 0.5, 0.5});
  feed(CallId::glBlendFunc, {GL_ONE, GL_ONE});
  feed(CallId::glColorMask, {0, 1, 1, 1});
  feed(CallId::glPopAttrib);
  feed(CallId::glClear, {GL_COLOR_BUFFER_BIT});
  ASSERT_EQ(sink.clears.size(), 1u);
  EXPECT_EQ(sink.clears[0].color.x, 0.0f);
  EXPECT_EQ(sink.clears[0].state->blend.src, static_cast<GLenum>(GL_ONE));
  EXPECT_EQ(sink.clears[0].state->blend.dst, static_cast<GLenum>(GL_ZERO));
  EXPECT_TRUE(sink.clears[0].state->blend.color_mask[0]);

  // GL_TRANSFORM_BIT restores the matrix mode (not the matrices).
  feed(CallId::glPushAttrib, {GL_TRANSFORM_BIT});
  feed(CallId::glMatrixMode, {GL_PROJECTION});
  feed(CallId::glPopAttrib);
  feed(CallId::glTranslatef, {3, 0, 0});
  point();
  EXPECT_EQ(last_state().transform.modelview.at(0, 3), 3.0f);
  EXPECT_TRUE(last_state().transform.projection.is_identity());

  EXPECT_EQ(gl_errors(diag), 0u);
  feed(CallId::glPopAttrib);
  EXPECT_EQ(gl_errors(diag, "GL_STACK_UNDERFLOW: glPopAttrib"), 1u);
  for (int k = 0; k < GlFrontEnd::kMaxAttribDepth + 1; ++k) feed(CallId::glPushAttrib, {GL_ALL_ATTRIB_BITS});
  EXPECT_EQ(gl_errors(diag, "GL_STACK_OVERFLOW: glPushAttrib"), 1u);
}

TEST_F(FrontEnd, AllAttribBitsRestoresEverything) {
  feed(CallId::glPushAttrib, {GL_ALL_ATTRIB_BITS});
  feed(CallId::glEnable, {GL_DEPTH_TEST});
  feed(CallId::glDepthFunc, {GL_ALWAYS});
  feed(CallId::glShadeModel, {GL_FLAT});
  feed(CallId::glPointSize, {4});
  feed(CallId::glLineWidth, {3});
  feed(CallId::glFrontFace, {GL_CW});
  feed(CallId::glEnable, {GL_SCISSOR_TEST});
  feed(CallId::glScissor, {1, 1, 2, 2});
  feed(CallId::glListBase, {7});
  feed(CallId::glPopAttrib);
  point();
  const RenderState& s = last_state();
  EXPECT_FALSE(s.depth.test_enabled);
  EXPECT_EQ(s.depth.func, static_cast<GLenum>(GL_LESS));
  EXPECT_EQ(s.raster.shade_model, static_cast<GLenum>(GL_SMOOTH));
  EXPECT_EQ(s.raster.point_size, 1.0f);
  EXPECT_EQ(s.raster.line_width, 1.0f);
  EXPECT_EQ(s.raster.front_face, static_cast<GLenum>(GL_CCW));
  EXPECT_FALSE(s.raster.scissor_enabled);
  EXPECT_EQ(s.raster.scissor_w, 16);
  // glListBase was restored to 0: glCallLists({1}) calls list 1.
  feed(CallId::glNewList, {1, GL_COMPILE});
  point(5);
  feed(CallId::glEndList);
  std::vector<uint8_t> one{1};
  data<uint8_t>(9, one, ElemType::U8);
  feed(CallId::glCallLists, {1, GL_UNSIGNED_BYTE, 9});
  EXPECT_EQ(sink.draws.back().vertices[0].position.x, 5.0f);
}

// GL 1.5 2.10: glRect(x1, y1, x2, y2) is a GL_POLYGON (x1,y1), (x2,y1), (x2,y2), (x1,y2).
TEST_F(FrontEnd, RectIsAPolygon) {
  feed(CallId::glColor3f, {0.5, 0.25, 1});
  feed(CallId::glRectf, {1, 2, 5, 7});
  ASSERT_EQ(sink.draws.size(), 1u);
  const auto& d = sink.draws[0];
  EXPECT_EQ(d.mode, static_cast<GLenum>(GL_POLYGON));
  ASSERT_EQ(d.vertices.size(), 4u);
  const float want[4][2] = {{1, 2}, {5, 2}, {5, 7}, {1, 7}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(d.vertices[k].position.x, want[k][0]) << k;
    EXPECT_EQ(d.vertices[k].position.y, want[k][1]) << k;
    EXPECT_EQ(d.vertices[k].position.z, 0.0f);
    EXPECT_EQ(d.vertices[k].color.y, 0.25f);
  }
  feed(CallId::glRecti, {0, 0, 3, 3});
  EXPECT_EQ(sink.draws.back().vertices[2].position.x, 3.0f);
  feed(CallId::glBegin, {GL_POINTS});
  feed(CallId::glRectf, {0, 0, 1, 1});
  feed(CallId::glEnd);
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_OPERATION: glRectf"), 1u);
  EXPECT_EQ(sink.draws.size(), 2u);
}

TEST_F(FrontEnd, ColorMaterialTracking) {
  feed(CallId::glColor4f, {0.1, 0.2, 0.3, 0.4});
  feed(CallId::glEnable, {GL_COLOR_MATERIAL});  // GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE
  point();
  const Vec4 c{0.1f, 0.2f, 0.3f, 0.4f};
  const auto same = [](const Vec4& a, const Vec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; };
  EXPECT_TRUE(same(last_state().lighting.front.diffuse, c));
  EXPECT_TRUE(same(last_state().lighting.front.ambient, c));
  EXPECT_TRUE(same(last_state().lighting.back.diffuse, c));
  EXPECT_TRUE(last_state().lighting.color_material);

  feed(CallId::glColorMaterial, {GL_FRONT, GL_EMISSION});  // takes the current colour at once
  point();
  EXPECT_TRUE(same(last_state().lighting.front.emission, c));
  feed(CallId::glColor4f, {0.5, 0.5, 0.5, 1});
  point();
  EXPECT_EQ(last_state().lighting.front.emission.x, 0.5f);
  EXPECT_EQ(last_state().lighting.back.emission.x, 0.0f);  // GL_FRONT only
  EXPECT_EQ(last_state().lighting.front.diffuse.x, 0.1f);  // no longer tracked
  EXPECT_EQ(last_state().lighting.color_material_mode, static_cast<GLenum>(GL_EMISSION));

  feed(CallId::glDisable, {GL_COLOR_MATERIAL});
  feed(CallId::glColor4f, {0.9, 0.9, 0.9, 1});
  point();
  EXPECT_EQ(last_state().lighting.front.emission.x, 0.5f);  // kept when disabled
  feed(CallId::glColorMaterial, {GL_FRONT, GL_LINE});
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_ENUM: glColorMaterial"), 1u);
}

// GL 1.5 2.14.1: light positions and spot directions are transformed by the
// modelview matrix current at the glLight call and stored in eye space.
// Translate (1, 2, 3) then rotate 90 deg about z: (x, y, z) -> (1 - y, 2 + x, 3 + z);
// a direction (w = 0) only rotates: (1, 0, 0) -> (0, 1, 0).
TEST_F(FrontEnd, LightPositionsAreStoredInEyeSpace) {
  feed(CallId::glTranslatef, {1, 2, 3});
  feed(CallId::glRotatef, {90, 0, 0, 1});
  feed(CallId::glLightfv, {GL_LIGHT1, GL_POSITION, 1, 0, 0, 1});
  feed(CallId::glLightfv, {GL_LIGHT2, GL_POSITION, 1, 0, 0, 0});
  feed(CallId::glLightfv, {GL_LIGHT1, GL_SPOT_DIRECTION, 1, 0, 0});
  feed(CallId::glLoadIdentity);  // later changes do not move them
  point();
  const auto& l = last_state().lighting.lights;
  EXPECT_NEAR(l[1].position.x, 1.0f, 1e-6f);
  EXPECT_NEAR(l[1].position.y, 3.0f, 1e-6f);
  EXPECT_NEAR(l[1].position.z, 3.0f, 1e-6f);
  EXPECT_EQ(l[1].position.w, 1.0f);
  EXPECT_NEAR(l[2].position.x, 0.0f, 1e-6f);
  EXPECT_NEAR(l[2].position.y, 1.0f, 1e-6f);
  EXPECT_EQ(l[2].position.w, 0.0f);
  EXPECT_NEAR(l[1].spot_direction.x, 0.0f, 1e-6f);
  EXPECT_NEAR(l[1].spot_direction.y, 1.0f, 1e-6f);
  EXPECT_NEAR(l[1].spot_direction.z, 0.0f, 1e-6f);
  // Light 0's defaults (white diffuse and specular) and the others' (black).
  EXPECT_EQ(l[0].diffuse.x, 1.0f);
  EXPECT_EQ(l[0].specular.y, 1.0f);
  EXPECT_EQ(l[3].diffuse.x, 0.0f);
}

TEST_F(FrontEnd, InvalidValuesAreIgnoredErrors) {
  feed(CallId::glDrawArrays, {GL_TRIANGLES, 0, -1});
  feed(CallId::glViewport, {0, 0, -1, 5});
  feed(CallId::glBegin, {GL_POLYGON + 1});
  feed(CallId::glEnable, {0x1234});
  feed(CallId::glDepthFunc, {GL_FRONT});
  feed(CallId::glPointSize, {0});
  feed(CallId::glNewList, {0, GL_COMPILE});
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_VALUE"), 4u);
  EXPECT_EQ(gl_errors(diag, "GL_INVALID_ENUM"), 3u);
  point();
  EXPECT_EQ(last_state().viewport.width, 16);
  EXPECT_EQ(last_state().depth.func, static_cast<GLenum>(GL_LESS));
  EXPECT_EQ(last_state().raster.point_size, 1.0f);
  // glViewport larger than GL_MAX_VIEWPORT_DIMS is clamped to 16384.
  feed(CallId::glViewport, {0, 0, 20000, 30000});
  point();
  EXPECT_EQ(last_state().viewport.width, 16384);
  EXPECT_EQ(last_state().viewport.height, 16384);
}

}  // namespace
}  // namespace gfx::ptest
