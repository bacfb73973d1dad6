// The seeded 2D scenes: random (triangles of real-scene sizes) and tiny
// (piglit triangle-rasterization style). Flat shaded, one colour per
// triangle, all vertices on the 1/256 grid; the random stream runs on from
// frame to frame, so every frame is a new picture.
#include <array>

#include "emit.h"
#include "rng.h"
#include "scenes.h"

namespace gfx::gen {
namespace {

using trace::CallId;

struct Tri {
  std::array<int64_t, 3> x, y;
};

int64_t twice_area(const Tri& t) {
  return (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
}

// Any colour that is not close to the black background.
void random_colour(Emitter& em, Rng& rng) {
  uint8_t c[3];
  do {
    for (auto& v : c) v = static_cast<uint8_t>(rng.below(256));
  } while (c[0] < 48 && c[1] < 48 && c[2] < 48);
  em.color_ub(c[0], c[1], c[2]);
}

void emit_tri(Emitter& em, const Tri& t) {
  for (int k = 0; k < 3; ++k) em.vertex_subpixel(t.x[k], t.y[k]);
}

// A bounding-box side in grid units, 1..256 px: a uniformly chosen octave,
// then uniform within it, so each doubling of size is equally likely (the
// log-uniform law at octave grain, in integers).
int64_t box_side(Rng& rng) {
  const int64_t lo = kSubpixel << rng.below(8);
  return rng.between(lo, 2 * lo);
}

// Places the three vertices so that their bounding box is exactly
// [lo, lo+side] on one axis: one vertex at each end, the third anywhere
// between; which vertex takes which role is random, so both windings occur.
void span_axis(Rng& rng, std::array<int64_t, 3>& v, int64_t lo, int64_t side) {
  const auto first = static_cast<size_t>(rng.below(3));
  const size_t second = (first + 1 + rng.below(2)) % 3;
  const size_t third = 3 - first - second;
  v[first] = lo;
  v[second] = lo + side;
  v[third] = rng.between(lo, lo + side);
}

Tri random_triangle(Rng& rng, int64_t win_w, int64_t win_h) {
  Tri t;
  do {
    const int64_t w = box_side(rng), h = box_side(rng);
    // Up to half the box may hang over any window edge.
    span_axis(rng, t.x, rng.between(-w / 2, win_w - w / 2), w);
    span_axis(rng, t.y, rng.between(-h / 2, win_h - h / 2), h);
  } while (twice_area(t) == 0);
  return t;
}

// A coordinate near pixel `base` (in grid units): on a pixel centre, on a
// pixel edge, one grid step either side of either, or anywhere on the grid;
// `reach` more pixels to the right/top at most.
int64_t special_coord(Rng& rng, int64_t base, int64_t reach) {
  const int64_t pixel = base + kSubpixel * rng.between(0, reach);
  const int64_t half = kSubpixel / 2;
  const int64_t step = rng.coin() ? 1 : -1;
  switch (rng.below(5)) {
    case 0: return pixel + half;
    case 1: return pixel;
    case 2: return pixel + half + step;
    case 3: return pixel + step;
    default: return pixel + rng.between(0, kSubpixel - 1);
  }
}

Tri special_triangle(Rng& rng, int64_t px, int64_t py) {
  const auto reach = static_cast<int64_t>(rng.below(3));  // sub-pixel .. 3 px
  Tri t;
  do {
    for (int k = 0; k < 3; ++k) {
      t.x[k] = special_coord(rng, px, reach);
      t.y[k] = special_coord(rng, py, reach);
    }
  } while (twice_area(t) == 0);
  return t;
}

// Piglit's fixed case: four triangles meeting at a pixel centre, their arms
// along the axes, the whole nudged by -1, 0 or +1 grid step in x and y.
std::array<Tri, 4> diamond(Rng& rng, int64_t px, int64_t py) {
  static constexpr int64_t kArms[] = {3, 32, 128, 256, 384};
  const int64_t s = kArms[rng.below(std::size(kArms))];
  const int64_t cx = px + kSubpixel / 2 + rng.between(-1, 1);
  const int64_t cy = py + kSubpixel / 2 + rng.between(-1, 1);
  const int64_t ax[] = {s, 0, -s, 0}, ay[] = {0, s, 0, -s};
  std::array<Tri, 4> out;
  for (int q = 0; q < 4; ++q) {
    const int n = (q + 1) % 4;
    out[q] = {{cx, cx + ax[q], cx + ax[n]}, {cy, cy + ay[q], cy + ay[n]}};
  }
  return out;
}

void seeded_frames(const GenOptions& opts, trace::TraceWriter& out, auto&& draw_frame) {
  Emitter em(out);
  Rng rng(opts.seed);
  setup_window_2d(em, opts.width, opts.height);
  for (int f = 0; f < opts.frames; ++f) {
    clear(em, false);
    em(CallId::glBegin, {kTriangles});
    draw_frame(em, rng);
    em(CallId::glEnd);
    present(em);
  }
}

}  // namespace

void gen_random(const GenOptions& opts, trace::TraceWriter& out) {
  const uint64_t n = effective_count(opts);
  const int64_t w = opts.width * kSubpixel, h = opts.height * kSubpixel;
  seeded_frames(opts, out, [&](Emitter& em, Rng& rng) {
    for (uint64_t i = 0; i < n; ++i) {
      random_colour(em, rng);
      emit_tri(em, random_triangle(rng, w, h));
    }
  });
}

// A quarter of the items are piglit diamonds (four triangles), the rest
// single triangles with special coordinates, each at a random pixel.
void gen_tiny(const GenOptions& opts, trace::TraceWriter& out) {
  const uint64_t n = effective_count(opts);
  seeded_frames(opts, out, [&](Emitter& em, Rng& rng) {
    for (uint64_t i = 0; i < n;) {
      const auto px = static_cast<int64_t>(rng.below(static_cast<uint64_t>(opts.width))) * kSubpixel;
      const auto py = static_cast<int64_t>(rng.below(static_cast<uint64_t>(opts.height))) * kSubpixel;
      if (n - i >= 4 && rng.below(4) == 0) {
        for (const Tri& t : diamond(rng, px, py)) {
          random_colour(em, rng);
          emit_tri(em, t);
        }
        i += 4;
      } else {
        random_colour(em, rng);
        emit_tri(em, special_triangle(rng, px, py));
        i += 1;
      }
    }
  });
}

}  // namespace gfx::gen
