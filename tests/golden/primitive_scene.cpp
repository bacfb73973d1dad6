#include "primitive_scene.h"

#include <algorithm>
#include <string_view>

#include "emit.h"
#include "rng.h"

namespace gfx::golden {
namespace {

using gen::kSubpixel;
using trace::CallId;

// A coordinate in grid units: on a pixel centre, on a pixel edge, one grid
// step off a centre, or anywhere, in pixel `pixel`.
int64_t coord_near(gen::Rng& rng, int64_t pixel) {
  const int64_t base = pixel * kSubpixel;
  switch (rng.below(4)) {
    case 0: return base + kSubpixel / 2;
    case 1: return base;
    case 2: return base + kSubpixel / 2 + (rng.coin() ? 1 : -1);
    default: return base + rng.between(0, kSubpixel - 1);
  }
}

// The next vertex of a batch: a step of up to `reach` pixels, sometimes
// exactly horizontal, vertical or diagonal (for lines, the x-major /
// y-major boundary of the rule).
void next_vertex(gen::Rng& rng, int64_t reach, int64_t& x, int64_t& y) {
  const int64_t dx = rng.between(-reach, reach) * kSubpixel, dy = rng.between(-reach, reach) * kSubpixel;
  switch (rng.below(6)) {
    case 0: x += dx; break;
    case 1: y += dy; break;
    case 2: x += dx; y += rng.coin() ? dx : -dx; break;
    default:
      x = coord_near(rng, (x + dx) / kSubpixel);
      y = coord_near(rng, (y + dy) / kSubpixel);
  }
}

int vertex_count(gen::Rng& rng, std::string_view m) {
  const auto between = [&](int lo, int hi) { return static_cast<int>(rng.between(lo, hi)); };
  if (m == "GL_POINTS") return between(1, 8);
  if (m == "GL_LINES") return 2 * between(1, 4);
  if (m == "GL_LINE_STRIP" || m == "GL_LINE_LOOP") return between(2, 6);
  if (m == "GL_TRIANGLES") return 3 * (1 << between(0, 2));  // 3, 6 or 12: never 9 (see the header)
  if (m == "GL_QUADS") return 4 * between(1, 2);
  if (m == "GL_QUAD_STRIP") return 2 * between(2, 4);
  return between(3, 8);  // strips, fans, polygons
}

void random_colour(gen::Emitter& em, gen::Rng& rng, bool ubyte) {
  if (!ubyte) {
    const auto v = [&] { return static_cast<double>(rng.below(4097)) / 4096.0; };
    const double r = v(), g = v(), b = v();
    em(CallId::glColor3f, {r, g, b});
    return;
  }
  uint8_t c[3];
  do {
    for (auto& v : c) v = static_cast<uint8_t>(rng.below(256));
  } while (c[0] < 48 && c[1] < 48 && c[2] < 48);
  em.color_ub(c[0], c[1], c[2]);
}

template <class T>
const T& pick(gen::Rng& rng, const std::vector<T>& v) {
  return v[rng.below(v.size())];
}

void batch(gen::Emitter& em, gen::Rng& rng, const PrimitiveSceneOptions& opts, int index) {
  if (opts.separate_draws) em(CallId::glDepthFunc, {double(gen::gl(index % 2 ? "GL_LEQUAL" : "GL_LESS"))});
  const std::string& mode = pick(rng, opts.modes);
  const double size = pick(rng, opts.sizes);
  em(CallId::glShadeModel, {double(gen::gl(pick(rng, opts.shade_models)))});
  if (mode == "GL_POINTS") em(CallId::glPointSize, {size});
  else if (mode.starts_with("GL_LINE")) em(CallId::glLineWidth, {size});
  em(CallId::glBegin, {double(gen::gl(mode))});
  // Starts up to 8 px outside the window.
  int64_t x = coord_near(rng, rng.between(-8, opts.width + 7));
  int64_t y = coord_near(rng, rng.between(-8, opts.height + 7));
  const int n = vertex_count(rng, mode);
  for (int i = 0; i < n; ++i) {
    random_colour(em, rng, opts.ubyte_colours);
    if (opts.stay_inside) {
      x = std::clamp<int64_t>(x, 0, opts.width * kSubpixel);
      y = std::clamp<int64_t>(y, 0, opts.height * kSubpixel);
    }
    em.vertex_subpixel(x, y);
    next_vertex(rng, opts.reach, x, y);
  }
  em(CallId::glEnd);
}

}  // namespace

void gen_primitives(const PrimitiveSceneOptions& opts, trace::TraceWriter& out) {
  gen::Emitter em(out);
  gen::Rng rng(opts.seed);
  gen::setup_window_2d(em, opts.width, opts.height);
  for (int f = 0; f < opts.frames; ++f) {
    gen::clear(em, false);
    for (int b = 0; b < opts.batches; ++b) batch(em, rng, opts, b);
    gen::present(em);
  }
}

}  // namespace gfx::golden
