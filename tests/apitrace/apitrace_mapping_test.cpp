// From apitrace calls to gfxsim calls: argument conversion by signature
// letters, client memory as data blocks, dropped and unmodelled calls, and
// the window size rule (glretrace's: 32x32 grown by every glViewport).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace gfx::trace::testing {
namespace {

constexpr uint32_t kGL_FLOAT = 0x1406, kGL_UNSIGNED_SHORT = 0x1403, kGL_TRIANGLES = 4;
constexpr uint32_t kGL_LIGHT0 = 0x4000, kGL_POSITION = 0x1203, kGL_SHININESS = 0x1601, kGL_FRONT = 0x0404;

ReadResult read_built(const TraceBuilder& b) {
  ReadResult r = read_all(write_temp(b.file_bytes()));
  EXPECT_EQ(r.error, "");
  return r;
}

std::string name_of(const Call& c) { return std::string(c.data.begin(), c.data.end()); }

TEST(ApitraceMapping, VectorFormsGiveTheirElements) {
  TraceBuilder b;
  b.call("glVertex3fv", {Arr({F(1), F(2), F(3)})});
  b.call("glColor4ubv", {Arr({I(255), I(128), I(0), I(7)})});
  b.call("glNormal3bv", {Arr({I(-128), I(0), I(127)})});
  b.call("glRectfv", {Arr({F(-1), F(-2)}), Arr({F(3), F(4)})});
  const ReadResult r = read_built(b);
  ASSERT_EQ(r.calls.size(), 5u);
  EXPECT_EQ(r.calls[0], make_call(CallId::glVertex3fv, {1, 2, 3}));
  EXPECT_EQ(r.calls[1], make_call(CallId::glColor4ubv, {255, 128, 0, 7}));
  EXPECT_EQ(r.calls[1][0].kind, ArgKind::UByte);
  EXPECT_EQ(r.calls[2], make_call(CallId::glNormal3bv, {-128, 0, 127}));
  // The first drawing call without a make-current gets glretrace's default window.
  EXPECT_EQ(r.calls[3], make_call(CallId::window, {32, 32}));
  EXPECT_EQ(r.calls[4], make_call(CallId::glRectfv, {-1, -2, 3, 4}));
}

TEST(ApitraceMapping, ListsTakeTheLengthTheirPnameNeeds) {
  TraceBuilder b;
  b.call("glLightfv", {E(kGL_LIGHT0), E(kGL_POSITION), Arr({F(5), F(5), F(10), F(0)})});
  b.call("glMaterialfv", {E(kGL_FRONT), E(kGL_SHININESS), Arr({F(32)})});
  std::vector<V> m;
  for (int k = 0; k < 16; ++k) m.push_back(F(static_cast<float>(k)));
  b.call("glLoadMatrixf", {Arr(m)});
  const ReadResult r = read_built(b);
  ASSERT_EQ(r.calls.size(), 3u);
  EXPECT_EQ(r.calls[0], make_call(CallId::glLightfv, {kGL_LIGHT0, kGL_POSITION, 5, 5, 10, 0}));
  EXPECT_EQ(r.calls[1], make_call(CallId::glMaterialfv, {kGL_FRONT, kGL_SHININESS, 32}));
  std::vector<double> want(16);
  for (int k = 0; k < 16; ++k) want[k] = k;
  EXPECT_EQ(r.calls[2], make_call(CallId::glLoadMatrixf, want.data(), want.size()));
}

TEST(ApitraceMapping, ValuesThatDoNotFitAreUnmodelledAndTallied) {
  TraceBuilder b;
  b.call("glLightfv", {E(kGL_LIGHT0), E(kGL_POSITION), Arr({F(1), F(2), F(3)})});  // 3 of 4
  b.call("glVertex3f", {F(1), F(2)});
  b.call("glVertexPointer", {I(3), E(kGL_FLOAT), I(0), Ptr(0x1000)});  // a buffer object offset
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  ASSERT_EQ(r.calls.size(), 3u);
  for (const Call& c : r.calls) EXPECT_EQ(c.id, CallId::unmodelled);
  EXPECT_EQ(name_of(r.calls[0]), "glLightfv");
  EXPECT_EQ(reader.unconvertible_by_name(),
            (NameCounts{{"glLightfv", 1}, {"glVertex3f", 1}, {"glVertexPointer", 1}}));
  EXPECT_EQ(reader.unmodelled_calls(), 3u);
}

TEST(ApitraceMapping, FloatBitsAndReprsArePreserved) {
  TraceBuilder b;
  uint32_t nan_bits = 0x7fc01234;
  float nan;
  std::memcpy(&nan, &nan_bits, 4);
  b.call("glVertex2f", {F(nan), F(-0.0f)});
  b.call("glEnable", {Repr(Str("GL_LIGHTING"), E(0x0B50))});
  b.call("glTranslated", {D(1e300), I(2), F(0.5f)});  // ints and floats widen as C would
  const ReadResult r = read_built(b);
  ASSERT_EQ(r.calls.size(), 3u);
  uint32_t got;
  std::memcpy(&got, &r.calls[0][0].f, 4);
  EXPECT_EQ(got, nan_bits);
  EXPECT_TRUE(std::signbit(r.calls[0][1].f));
  EXPECT_EQ(r.calls[1], make_call(CallId::glEnable, {0x0B50}));
  EXPECT_EQ(r.calls[2], make_call(CallId::glTranslated, {1e300, 2, 0.5}));
}

TEST(ApitraceMapping, BlobsBecomeDataBlocks) {
  TraceBuilder b;
  const float verts[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t idx[3] = {0, 1, 2};
  b.call("glVertexPointer", {I(3), E(kGL_FLOAT), I(0), Blob(verts, sizeof verts)}, /*fake=*/true);
  b.call("glDrawElements", {E(kGL_TRIANGLES), I(3), E(kGL_UNSIGNED_SHORT), Blob(idx, sizeof idx)});
  b.call("glTexImage2D", {E(0x0DE1), I(0), I(0x1908), I(64), I(64), I(0), E(0x1908), E(0x1401), Null()});
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.calls.size(), 6u);
  EXPECT_EQ(r.calls[0], make_data(1, ElemType::F32, verts, sizeof verts));
  Call vp = make_call(CallId::glVertexPointer, {3, kGL_FLOAT, 0, 1});
  EXPECT_EQ(r.calls[1], vp);
  EXPECT_EQ(r.calls[2], make_call(CallId::window, {32, 32}));  // no make-current: the default window
  EXPECT_EQ(r.calls[3], make_data(2, ElemType::U16, idx, sizeof idx));
  EXPECT_EQ(r.calls[4], make_call(CallId::glDrawElements, {kGL_TRIANGLES, 3, kGL_UNSIGNED_SHORT, 2}));
  EXPECT_TRUE(r.calls[5][8].ref.is_null());
  EXPECT_EQ(reader.data_blocks(), 2u);
  EXPECT_EQ(reader.data_bytes(), sizeof verts + sizeof idx);
  EXPECT_EQ(reader.fake_calls(), 1u);
}

// One id per pointer slot: the next blob of a slot replaces its block.
TEST(ApitraceMapping, EachPointerSlotReusesItsBlockId) {
  TraceBuilder b;
  const float a[6] = {1, 2, 3, 4, 5, 6};
  const auto pointer = [&](const char* name, int k) {
    if (std::string(name) == "glNormalPointer")
      b.call(name, {E(kGL_FLOAT), I(0), Blob(a, 4u * static_cast<unsigned>(k))}, true);
    else
      b.call(name, {I(2), E(kGL_FLOAT), I(0), Blob(a, 4u * static_cast<unsigned>(k))}, true);
  };
  pointer("glVertexPointer", 2);
  pointer("glVertexPointer", 4);
  pointer("glNormalPointer", 3);
  b.call("glClientActiveTexture", {E(0x84C1)});
  pointer("glTexCoordPointer", 2);
  b.call("glClientActiveTexture", {E(0x84C0)});
  pointer("glTexCoordPointer", 2);
  b.call("glClientActiveTexture", {E(0x84C1)});
  pointer("glTexCoordPointer", 6);
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  std::vector<uint32_t> ids;
  std::vector<size_t> counts;
  for (const Call& c : r.calls)
    if (c.id == CallId::data) {
      ids.push_back(c.data_id);
      counts.push_back(c.data_count());
    }
  EXPECT_EQ(ids, (std::vector<uint32_t>{1, 1, 2, 3, 4, 3}));
  EXPECT_EQ(counts, (std::vector<size_t>{2, 4, 3, 2, 2, 6}));
  EXPECT_EQ(reader.data_blocks(), 6u);
}

TEST(ApitraceMapping, QueriesAreDroppedOthersUnmodelled) {
  TraceBuilder b;
  b.call("glXChooseVisual", {Ptr(1), I(0), Arr({I(4), I(0)})});
  V ret = I(0);
  b.call("glGetError", {}, false, &ret);
  b.call("glGetIntegerv", {E(0x0BA2), Arr({I(0), I(0), I(300), I(300)})});
  b.call("glGetError", {}, false, &ret);
  b.call("glColorTableParameteri", {E(0x80D0), E(0x80D6), I(1)});  // the imaging subset: not in calls.def
  b.call("glFogf", {E(0x0B62), F(0.5f)});  // in calls.def: kept for the consumer to judge
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  ASSERT_EQ(r.calls.size(), 2u);
  EXPECT_EQ(r.calls[0].id, CallId::unmodelled);
  EXPECT_EQ(name_of(r.calls[0]), "glColorTableParameteri");
  EXPECT_EQ(r.calls[1], make_call(CallId::glFogf, {0x0B62, 0.5}));
  EXPECT_EQ(reader.dropped_by_name(), (NameCounts{{"glGetError", 2}, {"glGetIntegerv", 1}, {"glXChooseVisual", 1}}));
  EXPECT_EQ(reader.unmodelled_by_name(), (NameCounts{{"glColorTableParameteri", 1}}));
  EXPECT_EQ(reader.calls_by_name().size(), 5u);
  EXPECT_EQ(reader.apitrace_calls(), 6u);
}

// --- the window size --------------------------------------------------------

std::vector<std::string> shape(const std::vector<Call>& calls) {
  std::vector<std::string> out;
  for (const Call& c : calls) {
    std::string s(call_info(c.id).name);
    if (c.id == CallId::window) s += " " + std::to_string(c[0].as_int()) + "x" + std::to_string(c[1].as_int());
    out.push_back(s);
  }
  return out;
}

TEST(ApitraceWindow, TheFakeViewportAfterMakeCurrentGivesTheSize) {
  TraceBuilder b;
  V yes = Bool(true);
  b.call("glXMakeCurrent", {Ptr(0x55), I(2097154), Ptr(0x77)}, false, &yes);
  b.call("glViewport", {I(0), I(0), I(300), I(200)}, true);
  b.call("glScissor", {I(0), I(0), I(300), I(200)}, true);
  b.call("glClear", {Bits(0x4000)});
  b.call("glXSwapBuffers", {Ptr(0x55), I(2097154)});
  EXPECT_EQ(shape(read_built(b).calls),
            (std::vector<std::string>{"window 300x200", "glViewport", "glScissor", "glClear", "present"}));
}

TEST(ApitraceWindow, CallsWaitForTheFirstViewport) {
  TraceBuilder b;
  b.call("glXMakeContextCurrent", {Ptr(0x55), I(9), I(9), Ptr(0x77)});
  b.call("glClearColor", {F(0), F(0), F(0), F(1)});
  b.call("glGetError", {});
  b.call("glViewport", {I(10), I(20), I(630), I(460)});
  b.call("glXSwapBuffers", {Ptr(0x55), I(9)});
  EXPECT_EQ(shape(read_built(b).calls),
            (std::vector<std::string>{"window 640x480", "glClearColor", "glViewport", "present"}));
}

TEST(ApitraceWindow, WithoutAViewportTheDrawableStays32x32) {
  TraceBuilder b;
  b.call("eglMakeCurrent", {Ptr(1), Ptr(2), Ptr(2), Ptr(3)});
  b.call("glClear", {Bits(0x4000)});
  b.call("eglSwapBuffers", {Ptr(1), Ptr(2)});
  b.call("glViewport", {I(0), I(0), I(16), I(8)});  // smaller: no change
  EXPECT_EQ(shape(read_built(b).calls),
            (std::vector<std::string>{"window 32x32", "glClear", "present", "glViewport"}));
}

TEST(ApitraceWindow, ALargerViewportGrowsTheDrawable) {
  TraceBuilder b;
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glViewport", {I(0), I(0), I(300), I(300)}, true);
  b.call("glViewport", {I(0), I(0), I(0), I(900)});  // empty: ignored
  b.call("glViewport", {I(0), I(0), I(400), I(250)});
  b.call("glViewport", {I(0), I(0), I(100), I(100)});
  EXPECT_EQ(shape(read_built(b).calls), (std::vector<std::string>{"window 300x300", "glViewport", "glViewport",
                                                                  "window 400x300", "glViewport", "glViewport"}));
}

TEST(ApitraceWindow, TheDrawableStopsAtGfxsimsLargestWindow) {
  TraceBuilder b;
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glViewport", {I(100), I(0), I(2000000000), I(100)});
  b.call("glViewport", {I(9223372036854775807LL), I(9223372036854775807LL), I(5), I(5)});
  EXPECT_EQ(shape(read_built(b).calls), (std::vector<std::string>{"window 16384x100", "glViewport", "window 16384x16384",
                                                                  "glViewport"}));
}

TEST(ApitraceWindow, EachDrawableKeepsItsSize) {
  TraceBuilder b;
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glViewport", {I(0), I(0), I(300), I(300)}, true);
  b.call("glXMakeCurrent", {Ptr(0x55), I(0), Ptr(0)});  // release: nothing
  b.call("glXMakeCurrent", {Ptr(0x55), I(6), Ptr(0x77)});
  b.call("glViewport", {I(0), I(0), I(128), I(64)}, true);
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  ApitraceReader reader(write_temp(b.file_bytes()));
  EXPECT_EQ(shape(read_all(reader).calls), (std::vector<std::string>{"window 300x300", "glViewport", "window 128x64",
                                                                     "glViewport", "window 300x300"}));
  EXPECT_EQ(reader.dropped_by_name(), (NameCounts{{"glXMakeCurrent", 1}}));
}

TEST(ApitraceWindow, AReleaseEndsTheWaitForASize) {
  TraceBuilder b;
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glClear", {Bits(0x4000)});
  b.call("glXMakeCurrent", {Ptr(0x55), I(0), Ptr(0)});
  b.call("glClearColor", {F(1), F(1), F(1), F(1)});
  EXPECT_EQ(shape(read_built(b).calls), (std::vector<std::string>{"window 32x32", "glClear", "glClearColor"}));
}

TEST(ApitraceWindow, HeldCallsAreYieldedBeforeAnError) {
  TraceBuilder b;
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)});
  b.call("glClear", {Bits(0x4000)});
  b.byte(9);
  const ReadResult r = read_all(write_temp(b.file_bytes()));
  EXPECT_THAT(r.error, ::testing::HasSubstr("unknown event type 9"));
  EXPECT_EQ(shape(r.calls), (std::vector<std::string>{"window 32x32", "glClear"}));
}

}  // namespace
}  // namespace gfx::trace::testing

// --- extension aliases, output buffers, shaders, traces cut from the middle -

namespace gfx::trace::testing {
namespace {

TEST(ApitraceMapping, PromotedExtensionNamesAreTheCoreCalls) {
  TraceBuilder b;
  b.call("glActiveTextureARB", {E(0x84C1)});
  b.call("glMultiTexCoord2fARB", {E(0x84C1), F(0.25f), F(0.5f)});
  b.call("glBlendEquationEXT", {E(0x8006)});
  b.call("glTexGendv", {E(0x2000), E(0x2501), Arr({D(1), D(2), D(3), D(4)})});
  b.call("glPolygonOffsetEXT", {F(1), F(0.001f)});  // its bias means something else: not an alias
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  ASSERT_EQ(r.calls.size(), 5u);
  EXPECT_EQ(r.calls[0], make_call(CallId::glActiveTexture, {0x84C1}));
  EXPECT_EQ(r.calls[1], make_call(CallId::glMultiTexCoord2f, {0x84C1, 0.25, 0.5}));
  EXPECT_EQ(r.calls[2], make_call(CallId::glBlendEquation, {0x8006}));
  EXPECT_EQ(r.calls[3], make_call(CallId::glTexGenfv, {0x2000, 0x2501, 1, 2, 3, 4}));
  EXPECT_EQ(r.calls[4].id, CallId::unmodelled);
  EXPECT_EQ(reader.unmodelled_by_name(), (NameCounts{{"glPolygonOffsetEXT", 1}}));
}

TEST(ApitraceMapping, OutputBuffersAreNotKept) {
  TraceBuilder b;
  b.call("glSelectBuffer", {I(64), Ptr(0x1234)});
  b.call("glReadPixels", {I(0), I(0), I(4), I(4), E(0x1908), E(0x1401), Ptr(0x5678)});
  const ReadResult r = read_built(b);
  ASSERT_EQ(r.calls.size(), 2u);
  EXPECT_EQ(r.calls[0], make_call(CallId::glSelectBuffer, {64}));
  EXPECT_EQ(r.calls[1], make_call(CallId::glReadPixels, {0, 0, 4, 4, 0x1908, 0x1401}));
}

TEST(ApitraceMapping, ClientMemoryWithoutATypeArgumentTakesItsCallsType) {
  TraceBuilder b;
  const uint32_t names[2] = {3, 7};
  b.call("glDeleteTextures", {I(2), Blob(names, sizeof names)});
  b.call("glMap1f", {E(0x0D97), F(0), F(1), I(3), I(2), Arr({F(1), F(2), F(3), F(4), F(5), F(6)})});
  const ReadResult r = read_built(b);
  ASSERT_EQ(r.calls.size(), 4u);
  EXPECT_EQ(r.calls[0], make_data(1, ElemType::U32, names, sizeof names));
  const float points[6] = {1, 2, 3, 4, 5, 6};
  EXPECT_EQ(r.calls[2], make_data(2, ElemType::F32, points, sizeof points));
}

TEST(ApitraceMapping, DrawingWithShadersIsRefusedNamingTheCall) {
  TraceBuilder b;
  V handle = I(3);
  b.call("glCreateShader", {E(0x8B31)}, false, &handle);  // creating one changes nothing
  b.call("glUseProgram", {I(0)});                         // nor does unbinding
  b.call("glClear", {E(0x4000)});
  b.call("glUseProgram", {I(5)});
  b.call("glClear", {E(0x4000)});
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  EXPECT_THAT(r.error, ::testing::HasSubstr("glUseProgram"));
  EXPECT_THAT(r.error, ::testing::HasSubstr("draws with shaders"));
  EXPECT_THAT(r.error, ::testing::HasSubstr("OpenGL 1.x fixed function only"));
  // The calls before it are kept: the implicit window and the first glClear.
  ASSERT_EQ(r.calls.size(), 2u);
  EXPECT_EQ(r.calls[1].id, CallId::glClear);
}

TEST(ApitraceMapping, ATraceCutFromTheMiddleDrawsIntoTheDefaultWindowAndSaysSo) {
  TraceBuilder b;
  b.call("glLoadIdentity", {});
  b.call("glClear", {E(0x4000)});  // no make-current, no viewport yet: held for the size
  b.call("glViewport", {I(0), I(0), I(300), I(200)});
  b.call("glXSwapBuffers", {Ptr(1), I(2)});
  ApitraceReader reader(write_temp(b.file_bytes()));
  const ReadResult r = read_all(reader);
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.calls.size(), 5u);
  EXPECT_EQ(r.calls[0].id, CallId::glLoadIdentity);
  EXPECT_EQ(r.calls[1], make_call(CallId::window, {300, 200}));
  EXPECT_EQ(r.calls[2].id, CallId::glClear);
  EXPECT_EQ(r.calls[4].id, CallId::present);
  const auto notes = reader.notes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_THAT(notes[0].what, ::testing::HasSubstr("no make-current"));
  EXPECT_THAT(notes[0].where, ::testing::HasSubstr("offset"));
}

TEST(ApitraceMapping, ARecordingWithAMakeCurrentHasNoNote) {
  TraceBuilder b;
  V yes = I(1);
  b.call("glXMakeCurrent", {Ptr(0x55), I(5), Ptr(0x77)}, false, &yes);
  b.call("glViewport", {I(0), I(0), I(64), I(64)});
  b.call("glClear", {E(0x4000)});
  ApitraceReader reader(write_temp(b.file_bytes()));
  read_all(reader);
  EXPECT_TRUE(reader.notes().empty());
}

}  // namespace
}  // namespace gfx::trace::testing
