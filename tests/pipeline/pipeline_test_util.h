// Shared by the core tests: window vertices from device fixed point and
// coverage of a set-up primitive (by the tile rasterizer and by brute force).
//
// The brute-force references here are deliberately simple (every pixel,
// every edge) so that they are obviously right; the cores are tested
// against them, never against their own output.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "common/render_state.h"
#include "raster/raster_core.h"
#include "setup/setup_core.h"

namespace gfx::ptest {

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

}  // namespace gfx::ptest
