// Shared by the GL front end and whole-pipeline tests: a sink that records
// the front end's commands, a feeder that numbers calls like trace lines,
// and a rig of GlFrontEnd + FunctionalPipeline as `gfxsim run` wires them.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "call.h"
#include "common/commands.h"
#include "diagnostics.h"
#include "functional_pipeline.h"
#include "gl_frontend.h"

namespace gfx::ptest {

using trace::Call;
using trace::CallId;
using trace::make_call;

// Records what the GL front end hands the hardware. Draws are copied out
// (vertices fetched through the draw's bindings), since the arrays they
// reference live only during the call.
class RecordingSink : public PipelineSink {
 public:
  struct Draw {
    std::shared_ptr<const RenderState> state;
    GLenum mode;
    bool immediate;
    uint32_t index_bytes;
    std::vector<uint32_t> indices;
    std::vector<InputVertex> vertices;  // in draw order (after the indices)
  };
  void resize(int w, int h) override {
    width = w;
    height = h;
    ++resizes;
  }
  void clear(const ClearCommand& c) override { clears.push_back(c); }
  void draw(const DrawCommand& d) override {
    Draw r{d.state, d.mode, d.immediate, d.index_bytes, {}, {}};
    for (uint32_t k = 0; k < d.count; ++k) {
      const uint32_t i = d.indices ? d.indices[k] : d.first + k;
      if (d.indices) r.indices.push_back(i);
      r.vertices.push_back(fetch_vertex(*d.arrays, i));
    }
    draws.push_back(std::move(r));
  }
  void present() override { ++presents; }

  int width = 0, height = 0, resizes = 0, presents = 0;
  std::vector<ClearCommand> clears;
  std::vector<Draw> draws;
};

// Calls numbered like lines of a text trace, so error locations are checkable.
class CallFeeder {
 public:
  explicit CallFeeder(GlFrontEnd& fe) : fe_(fe) {}
  void operator()(Call c) {
    c.source_pos = ++line_;
    fe_.execute(c);
  }
  void operator()(CallId id, std::initializer_list<double> v = {}) { (*this)(make_call(id, v)); }
  uint64_t line() const { return line_; }

 private:
  GlFrontEnd& fe_;
  uint64_t line_ = 0;
};

// Total count of GL errors whose text starts with `prefix`.
inline uint64_t gl_errors(const Diagnostics& d, const std::string& prefix = "") {
  uint64_t n = 0;
  for (const auto& [what, e] : d.gl_errors())
    if (what.rfind(prefix, 0) == 0) n += e.count;
  return n;
}

// The front end driving the functional pipeline, as `gfxsim run` wires them.
struct GlRig {
  explicit GlRig(FunctionalPipeline::Options o = {}) : pipe(o), fe(pipe, diag, "test.gtr", trace::TraceFormat::Text), feed(fe) {}
  void window(int w, int h) { feed(CallId::window, {double(w), double(h)}); }
  // glOrtho(0, W, 0, H, -1, 1) on a WxH window: GL window coordinates = object coordinates.
  void pixel_ortho(int w, int h) {
    window(w, h);
    feed(CallId::glMatrixMode, {GL_PROJECTION});
    feed(CallId::glLoadIdentity);
    feed(CallId::glOrtho, {0, double(w), 0, double(h), -1, 1});
    feed(CallId::glMatrixMode, {GL_MODELVIEW});
    feed(CallId::glLoadIdentity);
  }
  // Red channel of the GL window pixel (x, row) with row 0 at the bottom.
  uint8_t red_gl(int x, int row) const { return pipe.color().pixel(x, pipe.color().height - 1 - row)[0]; }
  uint8_t red_dev(int x, int y) const { return pipe.color().pixel(x, y)[0]; }

  Diagnostics diag;
  FunctionalPipeline pipe;
  GlFrontEnd fe;
  CallFeeder feed;
};

}  // namespace gfx::ptest
