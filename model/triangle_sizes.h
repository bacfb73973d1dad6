// Screen-space triangle sizes of a trace, after transformation, clipping and
// culling: the observation of Cui, Chen and Zhou's "Triangle Fast
// Scan-Conversion Algorithm" (shared/seeds/001_*) that most real triangles
// are small, measured on any trace. Runs the front end and the geometry
// half of the pipeline only (no rasterization).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config.h"

namespace gfx {

struct TriangleSizes {
  // Bounding boxes in pixels (covered-pixel candidates, clipped to the
  // viewport), bucketed by their larger side: 1, 2, 3-4, 5-8, ... 257+.
  static constexpr int kBuckets = 10;
  std::array<uint64_t, kBuckets> by_larger_side{};
  static std::string bucket_label(int b);
  // Share of triangles whose box fits w x h (either orientation is not
  // allowed: width <= w and height <= h, as a fixed table would need).
  static constexpr std::array<std::pair<int, int>, 4> kBoxes{{{4, 4}, {8, 8}, {16, 16}, {40, 31}}};
  std::array<uint64_t, kBoxes.size()> fits{};
  uint64_t triangles = 0;
  uint64_t area_pixels = 0;  // sum of box areas

  void add(int width, int height);
};

// Throws trace::TraceError for a bad trace.
TriangleSizes measure_triangle_sizes(const std::string& trace_path, Config& config);

}  // namespace gfx
