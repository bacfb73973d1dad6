// The fixed 2D scenes: radial (Siemens star), comb and fill. None reads the
// seed; every frame is the same picture.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "emit.h"
#include "rng.h"
#include "scenes.h"

namespace gfx::gen {
namespace {

using trace::CallId;

// Pixel sides in grid units, as int64 so products cannot overflow.
int64_t grid(int pixels) { return int64_t{pixels} * kSubpixel; }

void white_triangles(Emitter& em, const GenOptions& opts, auto&& draw_triangles) {
  setup_window_2d(em, opts.width, opts.height);
  for (int f = 0; f < opts.frames; ++f) {
    clear(em, false);
    em.color_ub(255, 255, 255);
    em(CallId::glBegin, {kTriangles});
    draw_triangles();
    em(CallId::glEnd);
    present(em);
  }
}

}  // namespace

int64_t radial_radius_subpixel(int width, int height) {
  return grid(std::min(width, height)) * 45 / 100;
}

uint64_t radial_max_spokes(int width, int height) {
  // A spoke spans pi/n radians, so its rim chord is about pi*R/n grid units.
  const double rim = std::numbers::pi * static_cast<double>(radial_radius_subpixel(width, height));
  return static_cast<uint64_t>(rim / 16);
}

// N spokes: spoke i covers angles [2i, 2i+1] * pi/N, the gap after it the same,
// so light and dark alternate evenly around the centre. The rim vertices are
// rounded to the grid; the centre is exactly (W/2, H/2). Counter-clockwise.
void gen_radial(const GenOptions& opts, trace::TraceWriter& out) {
  Emitter em(out);
  const auto n = static_cast<int64_t>(effective_count(opts));
  const int64_t cx = grid(opts.width) / 2, cy = grid(opts.height) / 2;
  const auto r = static_cast<double>(radial_radius_subpixel(opts.width, opts.height));
  const auto rim = [&](int64_t half_steps) {
    const CosSin a = turn_fraction(half_steps, 2 * n);
    em.vertex_subpixel(cx + std::llround(r * a.c), cy + std::llround(r * a.s));
  };
  white_triangles(em, opts, [&] {
    for (int64_t i = 0; i < n; ++i) {
      em.vertex_subpixel(cx, cy);
      rim(2 * i);
      rim(2 * i + 1);
    }
  });
}

// N upright teeth spaced over the middle 90% of the width, from 10% to 90% of
// the height. Tooth i's base is 2*(N-i)/N pixels wide (at least one grid
// step) and narrows to its apex, so widths run from 2 px to sub-pixel. Each
// tooth's centre is shifted by a different sub-pixel phase (89*i mod 256
// grid steps, 89 being odd visits every phase), so point sampling meets the
// narrow teeth in every relation to the pixel centres, not in one.
void gen_comb(const GenOptions& opts, trace::TraceWriter& out) {
  Emitter em(out);
  const auto n = static_cast<int64_t>(effective_count(opts));
  const int64_t x0 = grid(opts.width) * 5 / 100, span = grid(opts.width) * 90 / 100;
  const int64_t slot = span / n;
  const int64_t y_base = grid(opts.height) * 10 / 100, y_apex = grid(opts.height) * 90 / 100;
  white_triangles(em, opts, [&] {
    for (int64_t i = 0; i < n; ++i) {
      const int64_t width = std::max<int64_t>(1, (2 * kSubpixel * (n - i) + n / 2) / n);
      const int64_t phase = (89 * i) % kSubpixel - kSubpixel / 2;
      const int64_t left = x0 + slot * i + slot / 2 + phase - width / 2;
      em.vertex_subpixel(left, y_base);
      em.vertex_subpixel(left + width, y_base);
      em.vertex_subpixel(left + width / 2, y_apex);
    }
  });
}

// N full-window quads, each a different opaque colour (a fixed sequence, not
// the seed), drawn over each other: every pixel is written N times a frame.
void gen_fill(const GenOptions& opts, trace::TraceWriter& out) {
  Emitter em(out);
  const uint64_t n = effective_count(opts);
  const int64_t w = grid(opts.width), h = grid(opts.height);
  setup_window_2d(em, opts.width, opts.height);
  for (int f = 0; f < opts.frames; ++f) {
    clear(em, false);
    em(CallId::glBegin, {kQuads});
    uint64_t palette = 0x6A09E667F3BCC909ull;
    for (uint64_t i = 0; i < n; ++i) {
      const uint64_t c = splitmix64(palette);
      // The top bit of each channel alternates so neighbours always differ.
      const auto channel = [&](int shift) {
        return static_cast<uint8_t>(((c >> shift) & 0x7F) | ((i & 1) << 7));
      };
      em.color_ub(channel(0), channel(8), channel(16));
      em.vertex_subpixel(0, 0);
      em.vertex_subpixel(w, 0);
      em.vertex_subpixel(w, h);
      em.vertex_subpixel(0, h);
    }
    em(CallId::glEnd);
    present(em);
  }
}

}  // namespace gfx::gen
