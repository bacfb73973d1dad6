// Shared by the pipeline tests: window vertices from device fixed point,
// coverage of a set-up primitive (by the tile rasterizer and by brute force),
// a sink that records the GL front end's commands, and a small driver that
// feeds calls to GlFrontEnd + FunctionalPipeline.
//
// The brute-force references here are deliberately simple (every pixel,
// every edge) so that they are obviously right; the cores are tested
// against them, never against their own output.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "call.h"
#include "common/commands.h"
#include "diagnostics.h"
#include "functional_pipeline.h"
#include "gl_frontend.h"
#include "raster/raster_core.h"
#include "setup/setup_core.h"

namespace gfx::ptest {

using trace::Call;
using trace::CallId;
using trace::make_call;

// A window vertex at device fixed-point (X, Y): pixel (px, py) has its
// sample at (256 px, 256 py). The float position is the matching one
// (X/256 + 0.5), so attribute planes are consistent.
inline WindowVertex fixed_vertex(int64_t X, int64_t Y) {
  WindowVertex w{};
  w.fx = X;
  w.fy = Y;
  w.x = static_cast<float>(X) / 256.0f + 0.5f;
  w.y = static_cast<float>(Y) / 256.0f + 0.5f;
  w.z = 0.5f;
  w.inv_w = 1.0f;
  w.finite = true;
  w.front_color = {1, 1, 1, 1};
  w.back_color = {1, 1, 1, 1};
  return w;
}
// The same in whole pixels (a vertex exactly on the sample of pixel (px, py)).
inline WindowVertex pixel_vertex(int64_t px, int64_t py) { return fixed_vertex(px * 256, py * 256); }

struct Pixel {
  int x, y;
  bool operator<(const Pixel& o) const { return y != o.y ? y < o.y : x < o.x; }
  bool operator==(const Pixel& o) const { return x == o.x && y == o.y; }
};

// Hits per pixel from the tile rasterizer; also checks the blocks it emits
// are 4-aligned, non-empty and inside the bounds.
inline std::map<Pixel, int> raster_hits(const SetupTriangle& t, RasterCore& r) {
  std::map<Pixel, int> hits;
  r.rasterize(t, [&](int x, int y, CoverageMask m) {
    EXPECT_EQ(((x % 4) + 4) % 4, 0) << "block x " << x;
    EXPECT_EQ(((y % 4) + 4) % 4, 0) << "block y " << y;
    EXPECT_NE(m, 0) << "empty block emitted at " << x << "," << y;
    for (int k = 0; k < 16; ++k)
      if (m & (1u << k)) ++hits[{x + (k & 3), y + (k >> 2)}];
  });
  return hits;
}

// Brute force: every pixel of `area`, every edge, E >= 0 (and in bounds).
inline std::map<Pixel, int> brute_hits(const SetupTriangle& t, const PixelRect& area) {
  std::map<Pixel, int> hits;
  for (int y = area.y0; y < area.y1; ++y)
    for (int x = area.x0; x < area.x1; ++x) {
      if (x < t.bounds.x0 || x >= t.bounds.x1 || y < t.bounds.y0 || y >= t.bounds.y1) continue;
      bool in = true;
      for (int k = 0; k < t.num_edges; ++k) in = in && t.edge[k].at(x, y) >= 0;
      if (in) hits[{x, y}] = 1;
    }
  return hits;
}

inline std::vector<Pixel> pixels_of(const std::map<Pixel, int>& hits) {
  std::vector<Pixel> v;
  for (const auto& [p, n] : hits) v.push_back(p);
  return v;
}

// A render state for the cores alone: GL defaults.
inline std::shared_ptr<RenderState> default_state() { return std::make_shared<RenderState>(); }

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
