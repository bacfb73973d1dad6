// The reference renderer on calls built in memory: each test draws a scene
// whose every pixel is known by hand, so a wrong dispatch (argument types,
// array pointers, row order, client memory) shows as a wrong colour.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cstdlib>
#include <initializer_list>
#include <set>

#include "gl_dispatch.h"
#include "reference_renderer.h"
#include "replay_timing.h"

namespace {

using gfx::Image;
using gfx::ref::ReferenceRenderer;
using gfx::trace::Call;
using gfx::trace::CallId;
using gfx::trace::ElemType;
using gfx::trace::make_call;
using gfx::trace::make_data;

struct Scene {
  ReferenceRenderer r;
  std::vector<Image> frames;
  void run(std::initializer_list<Call> calls) {
    for (const Call& c : calls)
      if (r.execute(c)) frames.push_back(r.frame());
  }
};

Call window(int w, int h) { return make_call(CallId::window, {double(w), double(h)}); }
Call present() { return make_call(CallId::present); }
Call clear_to(float r, float g, float b) { return make_call(CallId::glClearColor, {r, g, b, 1}); }
Call clear() { return make_call(CallId::glClear, {GL_COLOR_BUFFER_BIT}); }
Call color(float r, float g, float b) { return make_call(CallId::glColor3f, {r, g, b}); }
Call full_rect() { return make_call(CallId::glRectf, {-1, -1, 1, 1}); }

Call floats(uint32_t id, std::vector<float> v) {
  return make_data(id, ElemType::F32, v.data(), v.size() * sizeof(float));
}
Call with_offset(Call c, size_t arg, uint32_t offset) {
  c.args[arg].ref.offset = offset;
  return c;
}

// Counts pixels of `im` equal to rgba.
size_t count(const Image& im, std::array<uint8_t, 4> rgba) {
  size_t n = 0;
  for (size_t i = 0; i < im.rgba.size(); i += 4) n += std::memcmp(&im.rgba[i], rgba.data(), 4) == 0;
  return n;
}
constexpr std::array<uint8_t, 4> kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255},
    kBlack{0, 0, 0, 255};

void expect_trace_error(ReferenceRenderer& r, const Call& c, const std::string& what) {
  try {
    r.execute(c);
    ADD_FAILURE() << "no error, expected: " << what;
  } catch (const gfx::trace::TraceError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(ReferenceRenderer, PinsLlvmpipeUnlessTheUserChose) {
  const char* user = std::getenv("GALLIUM_DRIVER");
  Scene s;
  s.run({window(8, 8)});
  if (!user || std::string(user) == "llvmpipe") {
    EXPECT_NE(s.r.gl_renderer().find("llvmpipe"), std::string::npos) << s.r.gl_renderer();
    EXPECT_STREQ(std::getenv("GALLIUM_DRIVER"), "llvmpipe");
  }
}

TEST(ReferenceRenderer, ClearGivesTheClearColour) {
  Scene s;
  s.run({window(64, 48), clear_to(1, 0, 0), clear(), present()});
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_EQ(s.frames[0].width, 64u);
  EXPECT_EQ(s.frames[0].height, 48u);
  EXPECT_EQ(count(s.frames[0], kRed), 64u * 48u);
}

TEST(ReferenceRenderer, FullViewportRectCoversEveryPixel) {
  Scene s;
  s.run({window(33, 17), clear_to(1, 0, 0), clear(), color(0, 1, 0), full_rect(), present()});
  EXPECT_EQ(count(s.frames[0], kGreen), 33u * 17u);
}

TEST(ReferenceRenderer, FramesAreTopScanlineFirst) {
  // The lower half of clip space is the lower half of the display.
  Scene s;
  s.run({window(16, 16), clear_to(1, 0, 0), clear(), color(0, 0, 1),
         make_call(CallId::glRectf, {-1, -1, 1, 0}), present()});
  const Image& im = s.frames[0];
  EXPECT_EQ(std::memcmp(im.pixel(0, 0), kRed.data(), 4), 0);
  EXPECT_EQ(std::memcmp(im.pixel(15, 7), kRed.data(), 4), 0);
  EXPECT_EQ(std::memcmp(im.pixel(0, 8), kBlue.data(), 4), 0);
  EXPECT_EQ(std::memcmp(im.pixel(15, 15), kBlue.data(), 4), 0);
}

TEST(ReferenceRenderer, ArraysOfValuesReachGl) {
  // glLoadMatrixf (M), glLoadMatrixd (N), glRectfv (two pointers),
  // glVertex2fv and glMaterialfv (an F list) each shape the picture.
  Scene s;
  const double half[16] = {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  Call load_f = make_call(CallId::glLoadMatrixf, {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  Call load_d = make_call(CallId::glLoadMatrixd, half, 16);
  for (const Call& load : {load_f, load_d}) {
    Scene t;
    t.run({window(16, 16), clear_to(0, 0, 0), clear(), make_call(CallId::glMatrixMode, {GL_PROJECTION}), load,
           color(0, 1, 0), full_rect(), present()});
    EXPECT_EQ(count(t.frames[0], kGreen), 8u * 8u);  // the middle half in each direction
  }
  s.run({window(16, 16), clear_to(0, 0, 0), clear(), color(0, 1, 0),
         make_call(CallId::glRectfv, {-1, -1, 0, 1}), present()});
  EXPECT_EQ(count(s.frames[0], kGreen), 8u * 16u);

  Scene v;
  v.run({window(16, 16), clear_to(0, 0, 0), clear(), color(0, 0, 1), make_call(CallId::glBegin, {GL_QUADS}),
         make_call(CallId::glVertex2fv, {-1, -1}), make_call(CallId::glVertex2fv, {1, -1}),
         make_call(CallId::glVertex2fv, {1, 1}), make_call(CallId::glVertex2fv, {-1, 1}),
         make_call(CallId::glEnd), present()});
  EXPECT_EQ(count(v.frames[0], kBlue), 256u);

  // Lighting on, no light enabled: colour = emission + global ambient 0.2 x
  // default material ambient 0.2 = (0.24, 0.44, 0.64) -> 61, 112, 163.
  Scene m;
  m.run({window(8, 8), make_call(CallId::glEnable, {GL_LIGHTING}),
         make_call(CallId::glMaterialfv, {GL_FRONT_AND_BACK, GL_EMISSION, 0.2, 0.4, 0.6, 1}), full_rect(),
         present()});
  EXPECT_EQ(count(m.frames[0], {61, 112, 163, 255}), 64u);
}

TEST(ReferenceRenderer, ClientArraysReadTheBlockCurrentAtPointerTime) {
  // A full-viewport quad in block 1; block 1 is then replaced by a quad of
  // zero area. The pointer set before still draws the full quad; a new
  // glVertexPointer picks up the new bytes.
  Scene s;
  s.run({window(16, 16), floats(1, {-1, -1, 1, -1, 1, 1, -1, 1}),
         make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}),
         make_call(CallId::glEnableClientState, {GL_VERTEX_ARRAY}), floats(1, {0, 0, 0, 0, 0, 0, 0, 0}),
         clear_to(0, 0, 0), clear(), color(1, 0, 0), make_call(CallId::glDrawArrays, {GL_QUADS, 0, 4}),
         present(), clear(), make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}),
         make_call(CallId::glDrawArrays, {GL_QUADS, 0, 4}), present()});
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(count(s.frames[0], kRed), 256u);
  EXPECT_EQ(count(s.frames[1], kBlack), 256u);
}

TEST(ReferenceRenderer, IndexedAndInterleavedDraws) {
  // Interleaved C4UB_V3F? Use C3F_V3F: colour then position, 24 bytes each.
  Scene s;
  std::vector<float> v;
  for (auto [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) v.insert(v.end(), {0, 0, 1, float(x), float(y), 0});
  const uint8_t idx[] = {0, 1, 2, 0, 2, 3};
  s.run({window(16, 16), floats(5, v), make_data(6, ElemType::U8, idx, sizeof idx), clear_to(0, 0, 0), clear(),
         make_call(CallId::glInterleavedArrays, {GL_C3F_V3F, 0, 5}),
         make_call(CallId::glDrawElements, {GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, 6}), present(), clear(),
         make_call(CallId::glDrawRangeElements, {GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_BYTE, 6}), present()});
  EXPECT_EQ(count(s.frames[0], kBlue), 256u);
  const size_t half = count(s.frames[1], kBlue);  // one of the two triangles
  EXPECT_GT(half, 100u);
  EXPECT_LT(half, 156u);
}

TEST(ReferenceRenderer, ArrayElementInsideBeginEnd) {
  Scene s;
  s.run({window(8, 8), floats(1, {-1, -1, 1, -1, 1, 1, -1, 1}), make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}),
         make_call(CallId::glEnableClientState, {GL_VERTEX_ARRAY}), color(0, 1, 0),
         make_call(CallId::glBegin, {GL_QUADS}), make_call(CallId::glArrayElement, {0}),
         make_call(CallId::glArrayElement, {1}), make_call(CallId::glArrayElement, {2}),
         make_call(CallId::glArrayElement, {3}), make_call(CallId::glEnd), present()});
  EXPECT_EQ(count(s.frames[0], kGreen), 64u);
  EXPECT_THROW(s.r.execute(make_call(CallId::glArrayElement, {4})), gfx::trace::TraceError);
}

TEST(ReferenceRenderer, DisplayListsPassThrough) {
  Scene s;
  s.run({window(8, 8), make_call(CallId::glNewList, {7, GL_COMPILE}), color(0, 0, 1), full_rect(),
         make_call(CallId::glEndList), clear_to(0, 0, 0), clear(), present(), make_call(CallId::glCallList, {7}),
         present()});
  EXPECT_EQ(count(s.frames[0], kBlack), 64u);  // GL_COMPILE draws nothing
  EXPECT_EQ(count(s.frames[1], kBlue), 64u);
}

TEST(ReferenceRenderer, ListsSpanningBeginEndAreKeptButTheMesaCrashIsRefused) {
  // A list may hold a glBegin whose glEnd comes later, as GL allows.
  Scene s;
  s.run({window(8, 8), make_call(CallId::glNewList, {1, GL_COMPILE}), make_call(CallId::glBegin, {GL_QUADS}),
         make_call(CallId::glVertex2f, {-1, -1}), make_call(CallId::glVertex2f, {1, -1}), make_call(CallId::glEndList),
         clear_to(0, 0, 0), clear(), color(0, 1, 0), make_call(CallId::glCallList, {1}),
         make_call(CallId::glVertex2f, {1, 1}), make_call(CallId::glVertex2f, {-1, 1}), make_call(CallId::glEnd),
         present()});
  EXPECT_EQ(count(s.frames.at(0), kGreen), 64u);
  // A list that calls an existing list and holds a glBegin makes Mesa's
  // glEndList read past a buffer (AddressSanitizer): refused too ...
  ReferenceRenderer e;
  e.execute(window(8, 8));
  e.execute(make_call(CallId::glNewList, {1, GL_COMPILE}));
  e.execute(color(0, 1, 0));
  e.execute(make_call(CallId::glEndList));
  e.execute(make_call(CallId::glNewList, {2, GL_COMPILE}));
  e.execute(make_call(CallId::glCallList, {1}));
  expect_trace_error(e, make_call(CallId::glBegin, {GL_QUADS}), "calls another list");
  // ... while a list that only calls an existing one is kept.
  Scene t;
  t.run({window(8, 8), make_call(CallId::glNewList, {1, GL_COMPILE}), color(0, 1, 0), make_call(CallId::glEndList),
         make_call(CallId::glNewList, {2, GL_COMPILE}), make_call(CallId::glCallList, {1}), make_call(CallId::glEndList),
         clear_to(0, 0, 0), clear(), make_call(CallId::glCallList, {2}), make_call(CallId::glBegin, {GL_QUADS}),
         make_call(CallId::glVertex2f, {-1, -1}), make_call(CallId::glVertex2f, {1, -1}),
         make_call(CallId::glVertex2f, {1, 1}), make_call(CallId::glVertex2f, {-1, 1}), make_call(CallId::glEnd),
         present()});
  EXPECT_EQ(count(t.frames.at(0), kGreen), 64u);
  // A list holding a glBegin and calling a list not defined yet crashes
  // Mesa 22.3: refused at the call after a glBegin (open or closed) ...
  ReferenceRenderer r;
  r.execute(window(8, 8));
  r.execute(make_call(CallId::glNewList, {1, GL_COMPILE}));
  r.execute(make_call(CallId::glEndList));
  r.execute(make_call(CallId::glNewList, {2, GL_COMPILE}));
  r.execute(make_call(CallId::glBegin, {GL_TRIANGLES}));
  expect_trace_error(r, make_call(CallId::glCallList, {9}), "can crash Mesa 22.3");
  r.execute(make_call(CallId::glEnd));
  expect_trace_error(r, make_call(CallId::glCallList, {9}), "can crash Mesa 22.3");
  expect_trace_error(r, make_call(CallId::glCallList, {1}), "calls another list");  // exists: still refused
  // ... or at a glBegin after the call.
  ReferenceRenderer q;
  q.execute(window(8, 8));
  q.execute(make_call(CallId::glNewList, {2, GL_COMPILE}));
  q.execute(make_call(CallId::glCallList, {9}));
  expect_trace_error(q, make_call(CallId::glBegin, {GL_TRIANGLES}), "can crash Mesa 22.3");
}

TEST(ReferenceRenderer, SecondWindowOfAnotherSizeMakesANewBuffer) {
  Scene s;
  s.run({window(8, 8), clear_to(1, 0, 0), clear(), present(), window(20, 4), clear(), present()});
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[1].width, 20u);
  EXPECT_EQ(s.frames[1].height, 4u);
  // The viewport keeps the first window's size (GL does not resize it), but
  // glClear ignores the viewport and clears the whole new buffer.
  EXPECT_EQ(count(s.frames[1], kRed), 80u);
}

TEST(ReferenceRenderer, BadCallsAreTraceErrors) {
  ReferenceRenderer r({"scene.gtr", gfx::trace::TraceFormat::Text});
  Call early = clear();
  early.source_pos = 3;
  expect_trace_error(r, early, "scene.gtr:3: error: glClear before the first window");
  expect_trace_error(r, present(), "present before the first window");
  expect_trace_error(r, window(0, 5), "window 0 5");
  expect_trace_error(r, window(16385, 5), "16384");
  r.execute(window(8, 8));
  r.execute(floats(1, {-1, -1, 1, -1, 1, 1}));  // three xy vertices
  r.execute(make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}));
  r.execute(make_call(CallId::glEnableClientState, {GL_VERTEX_ARRAY}));
  expect_trace_error(r, make_call(CallId::glDrawArrays, {GL_TRIANGLES, 1, 3}), "data block 1");
  EXPECT_NO_THROW(r.execute(make_call(CallId::glDrawArrays, {GL_TRIANGLES, 0, 3})));
  // Mesa reads before the array for these instead of refusing them.
  expect_trace_error(r, make_call(CallId::glDrawArrays, {GL_TRIANGLES, -1, 3}), "first -1 is negative");
  expect_trace_error(r, make_call(CallId::glArrayElement, {-2}), "index -2 is negative");
  const uint16_t idx[] = {0, 1, 3};
  r.execute(make_data(2, ElemType::U16, idx, sizeof idx));
  expect_trace_error(r, make_call(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 2}),
                     "GL_VERTEX_ARRAY elements 0..3");
  expect_trace_error(r, make_call(CallId::glDrawElements, {GL_TRIANGLES, 4, GL_UNSIGNED_SHORT, 2}), "indices");
  expect_trace_error(r, make_call(CallId::glDrawElements, {GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 9}),
                     "data block 9 is not defined");
  expect_trace_error(r, make_call(CallId::glDrawRangeElements, {GL_TRIANGLES, 0, 1, 3, GL_UNSIGNED_SHORT, 2}),
                     "outside the declared range");
  expect_trace_error(r, with_offset(make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}), 3, 25), "offset");
  r.execute(make_call(CallId::glEnableClientState, {GL_COLOR_ARRAY}));  // enabled, no pointer
  expect_trace_error(r, make_call(CallId::glDrawArrays, {GL_TRIANGLES, 0, 3}), "GL_COLOR_ARRAY");
  r.execute(make_call(CallId::glDisableClientState, {GL_COLOR_ARRAY}));
  r.execute(make_call(CallId::glEnable, {GL_EDGE_FLAG_ARRAY}));
  expect_trace_error(r, make_call(CallId::glDrawArrays, {GL_TRIANGLES, 0, 3}), "edge-flag");
  r.execute(make_call(CallId::glDisable, {GL_EDGE_FLAG_ARRAY}));
  EXPECT_NO_THROW(r.execute(make_call(CallId::glDrawArrays, {GL_TRIANGLES, 0, 3})));
  const uint8_t names[] = {1, 2};
  r.execute(make_data(3, ElemType::U8, names, sizeof names));
  expect_trace_error(r, make_call(CallId::glCallLists, {3, GL_UNSIGNED_BYTE, 3}), "glCallLists");
  EXPECT_NO_THROW(r.execute(make_call(CallId::glCallLists, {2, GL_UNSIGNED_BYTE, 3})));
  expect_trace_error(r, make_call(CallId::glTexImage2D, {GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA,
                                                         GL_UNSIGNED_BYTE, 3}), "16 bytes");
}

TEST(ReferenceRenderer, RefusedPointerCallKeepsTheOldArray) {
  // glVertexPointer with size 7 is a GL error: the old pointer stays, and so
  // must the block the reference checks against.
  Scene s;
  s.run({window(8, 8), floats(1, {-1, -1, 1, -1, 1, 1, -1, 1}), make_call(CallId::glVertexPointer, {2, GL_FLOAT, 0, 1}),
         make_call(CallId::glEnableClientState, {GL_VERTEX_ARRAY}), floats(2, {0}),
         make_call(CallId::glVertexPointer, {7, GL_FLOAT, 0, 2}), clear_to(0, 0, 0), clear(), color(0, 1, 0),
         make_call(CallId::glDrawArrays, {GL_QUADS, 0, 4}), present()});
  EXPECT_EQ(count(s.frames[0], kGreen), 64u);
}

}  // namespace

namespace {

// Every call of calls.def reaches GL (or the renderer's own handler) with
// the argument count its signature gives, without a crash or an unhandled
// id. Values are zeros (mostly GL errors, which GL ignores), list pnames the
// first one that fits, references null.
TEST(ReferenceRenderer, EveryCallOfTheFormatIsDispatched) {
  ReferenceRenderer r;
  r.execute(window(8, 8));
  const uint32_t list_pnames[] = {GL_AMBIENT,         GL_LIGHT_MODEL_AMBIENT, GL_TEXTURE_ENV_COLOR,
                                  GL_FOG_COLOR,       GL_TEXTURE_BORDER_COLOR, GL_OBJECT_PLANE,
                                  0x8129 /* GL_POINT_DISTANCE_ATTENUATION */};
  for (size_t k = 0; k < gfx::trace::kCallCount; ++k) {
    const auto id = static_cast<CallId>(k);
    if (id == CallId::window || id == CallId::present || id == CallId::data || id == CallId::unmodelled) continue;
    EXPECT_TRUE(gfx::ref::generic_gl_handler(id) || gfx::ref::needs_renderer(id)) << gfx::trace::call_info(id).name;
    std::vector<double> values;
    for (char letter : gfx::trace::call_info(id).signature) {
      if (letter == 'F' || letter == 'I') {
        for (uint32_t p : list_pnames)
          if (auto n = gfx::trace::list_length(id, p)) {
            values.back() = p;
            values.insert(values.end(), *n, 0.0);
            break;
          }
      } else if (letter == 'M' || letter == 'N') {
        values.insert(values.end(), 16, 0.0);
      } else {
        values.push_back(0);
      }
    }
    const Call c = make_call(id, values.data(), values.size());
    EXPECT_NO_THROW(r.execute(c)) << gfx::trace::call_info(id).name;
  }
  EXPECT_TRUE(r.execute(present()));
}

}  // namespace

namespace {

// GL_DITHER is on by default; gfxsim models no dithering, which is right
// only while llvmpipe ignores it for RGBA8. A smooth gradient through every
// colour level shows it: the frames with and without dithering are equal.
TEST(ReferenceRenderer, DitherHasNoEffectOnLlvmpipe) {
  const auto gradient = [](bool dither) {
    Scene s;
    s.run({window(256, 64), make_call(CallId::glShadeModel, {GL_SMOOTH}),
           make_call(dither ? CallId::glEnable : CallId::glDisable, {GL_DITHER}),
           make_call(CallId::glBegin, {GL_QUADS}), make_call(CallId::glColor3f, {0, 0.3, 1}),
           make_call(CallId::glVertex2f, {-1, -1}), make_call(CallId::glColor3f, {1, 0.7, 0}),
           make_call(CallId::glVertex2f, {1, -1}), make_call(CallId::glColor3f, {0.5, 1, 0.2}),
           make_call(CallId::glVertex2f, {1, 1}), make_call(CallId::glColor3f, {0.1, 0, 0.9}),
           make_call(CallId::glVertex2f, {-1, 1}), make_call(CallId::glEnd), present()});
    return s.frames.at(0);
  };
  const Image on = gradient(true), off = gradient(false);
  const gfx::ImageDiff d = gfx::compare_images(on, off);
  EXPECT_TRUE(d.identical()) << d.differing_pixels << " pixels differ, max " << d.max_abs_diff;
  // The gradient really has many levels (the test could not fail otherwise).
  std::set<uint8_t> reds;
  for (size_t i = 0; i < on.rgba.size(); i += 4) reds.insert(on.rgba[i]);
  EXPECT_GT(reds.size(), 200u);
}

}  // namespace

namespace {

TEST(ReplayTiming, OneTimePerPresentAndMedian) {
  const std::vector<Call> calls = {window(16, 16), full_rect(), present(), clear(), present(), present()};
  const gfx::ref::ReplayTiming t = gfx::ref::time_replay(calls, {});
  ASSERT_EQ(t.frame_ms.size(), 3u);
  for (double ms : t.frame_ms) EXPECT_GE(ms, 0.0);
  EXPECT_EQ(gfx::ref::median({3, 1, 2}), 2.0);
  EXPECT_EQ(gfx::ref::median({4, 1, 2, 3}), 2.5);
  EXPECT_EQ(gfx::ref::median({}), 0.0);
}

}  // namespace

namespace {

// Calls that would make Mesa run for minutes or take gigabytes are refused.
TEST(ReferenceRenderer, RunawayListsAndHugeCallsAreRefused) {
  ReferenceRenderer r;
  r.execute(window(8, 8));
  // A list calling itself once runs 64 times (GL's nesting limit): fine.
  r.execute(make_call(CallId::glNewList, {1, GL_COMPILE}));
  r.execute(make_call(CallId::glCallList, {1}));
  r.execute(make_call(CallId::glEndList));
  EXPECT_NO_THROW(r.execute(make_call(CallId::glCallList, {1})));
  // Calling itself twice would run 2^64 - 1 lists.
  r.execute(make_call(CallId::glNewList, {2, GL_COMPILE}));
  r.execute(make_call(CallId::glCallList, {2}));
  r.execute(make_call(CallId::glCallList, {2}));
  r.execute(make_call(CallId::glEndList));
  expect_trace_error(r, make_call(CallId::glCallList, {2}), "list executions");
  const uint8_t names[] = {2};
  r.execute(make_data(1, ElemType::U8, names, 1));
  expect_trace_error(r, make_call(CallId::glCallLists, {1, GL_UNSIGNED_BYTE, 1}), "list executions");
  // glDeleteLists between glBegin and glEnd is refused by GL: list 2 stays.
  r.execute(make_call(CallId::glBegin, {GL_POINTS}));
  r.execute(make_call(CallId::glDeleteLists, {2, 1}));
  expect_trace_error(r, make_call(CallId::glCallList, {2}), "list executions");
  r.execute(make_call(CallId::glEnd));
  r.execute(make_call(CallId::glDeleteLists, {2, 1}));
  EXPECT_NO_THROW(r.execute(make_call(CallId::glCallList, {2})));
  expect_trace_error(r, make_call(CallId::glGenLists, {70000}), "glGenLists 70000");
  EXPECT_NO_THROW(r.execute(make_call(CallId::glGenLists, {256})));
  expect_trace_error(r, make_call(CallId::glDeleteLists, {1, 1 << 30}), "glDeleteLists");
  expect_trace_error(r, make_call(CallId::glDrawArrays, {GL_POINTS, 0, 1 << 25}), "GL_VERTEX_ARRAY disabled");
}

}  // namespace
