#include "emit.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gfx::gen {

using trace::CallId;

CosSin turn_fraction(int64_t k, int64_t n) {
  k %= n;
  if (k < 0) k += n;
  // k/n turn = (quadrant + r/n) quarter turns, r in [0, n).
  const int64_t quadrant = 4 * k / n, r = 4 * k - quadrant * n;
  const double quarter = std::numbers::pi / 2;
  CosSin v;
  if (2 * r == n) {
    v = {std::sqrt(0.5), std::sqrt(0.5)};  // cos and sin of pi/4 differ in libm's last bit
  } else if (2 * r < n) {
    const double a = quarter * static_cast<double>(r) / static_cast<double>(n);
    v = {std::cos(a), std::sin(a)};
  } else {
    const double b = quarter * static_cast<double>(n - r) / static_cast<double>(n);
    v = {std::sin(b), std::cos(b)};
  }
  // `+ 0.0` turns a -0 into +0.
  switch (quadrant) {
    case 1: return {-v.s + 0.0, v.c};
    case 2: return {-v.c + 0.0, -v.s + 0.0};
    case 3: return {v.s, -v.c + 0.0};
    default: return v;
  }
}

uint32_t gl(std::string_view name) {
  if (auto v = trace::enum_from_name(name)) return *v;
  throw std::logic_error(fmt::format("generator uses {}, which gl_enums.def lacks", name));
}

uint32_t gl_bit(std::string_view name) {
  if (auto v = trace::bit_from_name(name)) return *v;
  throw std::logic_error(fmt::format("generator uses {}, which gl_bits.def lacks", name));
}

void Emitter::vertex_subpixel(int64_t x, int64_t y) {
  if (x <= -kMaxExactSubpixel || x >= kMaxExactSubpixel || y <= -kMaxExactSubpixel ||
      y >= kMaxExactSubpixel)
    throw std::logic_error(fmt::format("sub-pixel vertex ({}, {}) is not exact as a float", x, y));
  if (vertex_.argc == 0) vertex_ = trace::make_call(CallId::glVertex2f, {0, 0});
  // Exact: both are integers below 2^24 and 1/256 is a power of two.
  vertex_.args[0].f = static_cast<float>(x) / static_cast<float>(kSubpixel);
  vertex_.args[1].f = static_cast<float>(y) / static_cast<float>(kSubpixel);
  out_.write(vertex_);
}

void Emitter::color_ub(uint8_t r, uint8_t g, uint8_t b) {
  (*this)(CallId::glColor3ub, {double(r), double(g), double(b)});
}

uint32_t Emitter::data(trace::ElemType type, const void* bytes, size_t nbytes) {
  const uint32_t id = next_data_id_++;
  out_.write(trace::make_data(id, type, bytes, nbytes));
  return id;
}

void setup_window_2d(Emitter& em, int width, int height) {
  em(CallId::window, {double(width), double(height)});
  em(CallId::glViewport, {0, 0, double(width), double(height)});
  em(CallId::glMatrixMode, {double(gl("GL_PROJECTION"))});
  em(CallId::glLoadIdentity);
  em(CallId::glOrtho, {0, double(width), 0, double(height), -1, 1});
  em(CallId::glMatrixMode, {double(gl("GL_MODELVIEW"))});
  em(CallId::glLoadIdentity);
  em(CallId::glShadeModel, {double(gl("GL_FLAT"))});
  for (auto cap : {"GL_DEPTH_TEST", "GL_LIGHTING", "GL_CULL_FACE", "GL_BLEND", "GL_DITHER"})
    em.disable(cap);
  em(CallId::glClearColor, {0, 0, 0, 1});
}

void clear(Emitter& em, bool depth) {
  uint32_t bits = gl_bit("GL_COLOR_BUFFER_BIT");
  if (depth) bits |= gl_bit("GL_DEPTH_BUFFER_BIT");
  em(CallId::glClear, {double(bits)});
}

void present(Emitter& em) { em(CallId::present); }

}  // namespace gfx::gen
