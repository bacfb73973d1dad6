// Helpers the generators share: typed call emission, GL names checked against
// the trace's enum table, and the two state set-ups (2D window-coordinate
// drawing, lit perspective drawing).
//
// Sub-pixel vertices: a 2D generator works in integer units of 1/256 pixel
// and emits k/256 as a float; that is exact for |k| < 2^24, which
// vertex_subpixel checks, so every emitted vertex lies on the grid.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "call.h"
#include "trace_io.h"

namespace gfx::gen {

inline constexpr int64_t kSubpixel = 256;  // grid steps per pixel
inline constexpr int64_t kMaxExactSubpixel = int64_t{1} << 24;

// Primitive modes as the trace stores them (PrimMode arguments).
inline constexpr double kTriangles = 4;
inline constexpr double kQuads = 7;

// Cosine and sine of k/n of a full turn. Reduced to the first octant before
// libm is asked, so quarter turns are exact (0, +-1, never 6e-17 or -0) and
// mirror-image angles give mirror-image values: symmetric scenes stay
// symmetric to the last bit.
struct CosSin {
  double c, s;
};
CosSin turn_fraction(int64_t k, int64_t n);

// The value of a GL enum by name, from gl_enums.def; throws std::logic_error
// for a name the table lacks (a generator bug, not bad input).
uint32_t gl(std::string_view name);
uint32_t gl_bit(std::string_view name);

class Emitter {
 public:
  explicit Emitter(trace::TraceWriter& out) : out_(out) {}

  void operator()(trace::CallId id, std::initializer_list<double> values = {}) {
    out_.write(trace::make_call(id, values));
  }
  void write(const trace::Call& call) { out_.write(call); }

  // glVertex2f(x/256, y/256); throws std::logic_error off the exact range.
  void vertex_subpixel(int64_t x, int64_t y);
  void color_ub(uint8_t r, uint8_t g, uint8_t b);
  // Emits a `data` block and returns its id (1, 2, ... in order).
  uint32_t data(trace::ElemType type, const void* bytes, size_t nbytes);

  void enable(std::string_view cap) { (*this)(trace::CallId::glEnable, {double(gl(cap))}); }
  void disable(std::string_view cap) { (*this)(trace::CallId::glDisable, {double(gl(cap))}); }

 private:
  trace::TraceWriter& out_;
  trace::Call vertex_;  // reused: the hot path of the 2D scenes
  uint32_t next_data_id_ = 1;
};

// window W H, viewport, glOrtho(0,W,0,H,-1,1) so object coordinates are
// window coordinates, identity modelview, flat shading, no depth, lighting,
// culling, blending or dithering; black clear colour.
void setup_window_2d(Emitter& em, int width, int height);
// glClear(GL_COLOR_BUFFER_BIT) (plus depth when asked).
void clear(Emitter& em, bool depth);
void present(Emitter& em);

}  // namespace gfx::gen
