// Hostile call streams through the reference renderer: random calls of
// calls.def with hostile values (NaN, +-1e30, random enums, list names,
// data blocks of random bytes, offsets past their ends) must never crash
// the process - every bad call is either harmless to GL or refused with a
// TraceError. This is how the Mesa 22.3 crashes that the renderer guards
// against were found (negative glArrayElement, display lists calling
// missing lists around glBegin, OSMesaMakeCurrent resizing).
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>
#include <optional>
#include <random>
#include <string_view>

#include "reference_renderer.h"

namespace {

using gfx::trace::Call;
using gfx::trace::CallId;

class HostileCalls {
 public:
  HostileCalls(uint64_t seed, bool focus) : rng_(seed), focus_(focus) {}

  Call next() {
    if (pick(20) == 0) return data_block();
    for (;;) {
      const CallId id = focus_ ? kFocus[pick(std::size(kFocus))] : CallId(1 + pick(gfx::trace::kCallCount - 1));
      if (id == CallId::data || id == CallId::unmodelled || (id == CallId::window && pick(4))) continue;
      if (auto c = build(id)) return *c;
    }
  }

 private:
  // Calls whose interplay (lists, begin/end, client arrays, resizes) is
  // where GL implementations keep their corner cases.
  static constexpr CallId kFocus[] = {
      CallId::glNewList,        CallId::glEndList,         CallId::glCallList,         CallId::glCallLists,
      CallId::glGenLists,       CallId::glDeleteLists,     CallId::glListBase,         CallId::glBegin,
      CallId::glEnd,            CallId::glVertex2f,        CallId::glColor3f,          CallId::glNormal3f,
      CallId::glArrayElement,   CallId::glDrawArrays,      CallId::glDrawElements,     CallId::glDrawRangeElements,
      CallId::glVertexPointer,  CallId::glColorPointer,    CallId::glEnableClientState, CallId::glDisableClientState,
      CallId::glInterleavedArrays, CallId::glEnable,       CallId::glDisable,          CallId::glRectf,
      CallId::glPushAttrib,     CallId::glPopAttrib,       CallId::glMaterialfv,       CallId::glTexImage2D,
      CallId::glBindTexture,    CallId::present,           CallId::window,             CallId::glPushMatrix,
      CallId::glPopMatrix,      CallId::glFinish};
  static constexpr uint32_t kEnums[] = {
      GL_TRIANGLES, GL_QUADS, GL_POLYGON, GL_LINES, GL_POINTS, GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_QUAD_STRIP,
      GL_FLOAT, GL_UNSIGNED_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_DOUBLE, GL_SHORT, GL_INT,
      GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
      GL_LIGHTING, GL_LIGHT0, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_NORMALIZE, GL_COLOR_MATERIAL,
      GL_AMBIENT, GL_DIFFUSE, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_CUTOFF, GL_SHININESS, GL_EMISSION,
      GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_MODELVIEW, GL_PROJECTION,
      GL_TEXTURE, GL_RGBA, GL_RGB, GL_TEXTURE_2D, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_V3F, GL_LIGHT_MODEL_AMBIENT,
      GL_TEXTURE_ENV_COLOR, GL_FOG_COLOR, GL_TEXTURE_ENV_MODE, GL_FOG_MODE, GL_LINE, GL_FILL, GL_POINT,
      0, 1, 7, 0xFFFF};

  size_t pick(size_t n) { return size_t(rng_() % n); }

  double value() {
    switch (pick(8)) {
      case 0: return kEnums[pick(std::size(kEnums))];
      case 1: return NAN;
      case 2: return double(int(pick(9)) - 2);
      case 3: return pick(2) ? 1e30 : -1e30;
      case 4: return std::ldexp(double(pick(2000)) - 1000, -8);
      case 5: return double(1 + pick(6));  // display-list names
      default: return double(pick(5));
    }
  }

  // Integer kinds get values their type can hold (the trace format
  // guarantees that much); floats get anything.
  double value_for(char letter, CallId id) {
    if (id == CallId::window) return double(1 + pick(64));
    double v = value();
    if (std::string_view("fdFMN").find(letter) != std::string_view::npos) return v;
    if (!std::isfinite(v) || std::fabs(v) > 1e9) v = 1;
    if (v < 0 && std::string_view("ecCSuzbpk").find(letter) != std::string_view::npos) v = 0;
    return v;
  }

  Call data_block() {
    std::vector<uint8_t> bytes(pick(200));
    for (auto& b : bytes) b = uint8_t(rng_());
    return gfx::trace::make_data(uint32_t(1 + pick(4)), gfx::trace::ElemType::U8, bytes.data(), bytes.size());
  }

  std::optional<Call> build(CallId id) {
    std::vector<double> values;
    for (char letter : gfx::trace::call_info(id).signature) {
      if (letter == 'F' || letter == 'I') {
        const auto n = gfx::trace::list_length(id, uint32_t(values.back()));
        if (!n) return std::nullopt;
        for (size_t k = 0; k < *n; ++k) values.push_back(value());
      } else if (letter == 'M' || letter == 'N') {
        for (int k = 0; k < 16; ++k) values.push_back(value());
      } else if (letter == 'r') {
        values.push_back(double(pick(5)));  // @0 (null) .. @4
      } else {
        values.push_back(value_for(letter, id));
      }
    }
    Call c = gfx::trace::make_call(id, values.data(), values.size());
    for (size_t a = 0; a < c.argc; ++a)
      if (c.args[a].kind == gfx::trace::ArgKind::DataRef && !c.args[a].ref.is_null() && pick(3) == 0)
        c.args[a].ref.offset = uint32_t(pick(64));
    return c;
  }

  std::mt19937_64 rng_;
  bool focus_;
};

struct Outcome {
  size_t refused = 0, frames = 0;
};

Outcome replay_hostile(uint64_t seed, bool focus, int calls) {
  HostileCalls gen(seed, focus);
  gfx::ref::ReferenceRenderer r;
  Outcome out;
  r.execute(gfx::trace::make_call(CallId::window, {16, 16}));
  for (int k = 0; k < calls; ++k) {
    try {
      out.frames += r.execute(gen.next());
    } catch (const gfx::trace::TraceError&) {
      ++out.refused;
    }
  }
  return out;
}

TEST(ReferenceFuzz, AnyCallsWithHostileValuesNeverCrash) {
  Outcome total;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    const Outcome o = replay_hostile(seed, false, 1500);
    total.refused += o.refused;
    total.frames += o.frames;
  }
  // The streams do reach the refusals and the frames (the test exercises both).
  EXPECT_GT(total.refused, 0u);
  EXPECT_GT(total.frames, 0u);
}

TEST(ReferenceFuzz, ListsArraysAndResizesNeverCrash) {
  Outcome total;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Outcome o = replay_hostile(seed, true, 1500);
    total.refused += o.refused;
    total.frames += o.frames;
  }
  EXPECT_GT(total.refused, 0u);
  EXPECT_GT(total.frames, 0u);
}

}  // namespace
