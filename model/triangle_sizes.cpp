#include "triangle_sizes.h"

#include <fmt/format.h>

#include "functional_pipeline.h"
#include "gl_frontend.h"
#include "trace_io.h"

namespace gfx {

std::string TriangleSizes::bucket_label(int b) {
  if (b == 0) return "1";
  if (b == 1) return "2";
  if (b == kBuckets - 1) return fmt::format("{}+", (1 << (b - 1)) + 1);
  return fmt::format("{}-{}", (1 << (b - 1)) + 1, 1 << b);
}

void TriangleSizes::add(int width, int height) {
  ++triangles;
  area_pixels += static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  const int side = std::max(width, height);
  int b = 0;
  while (b < kBuckets - 1 && side > (1 << b)) ++b;
  ++by_larger_side[b];
  for (size_t k = 0; k < kBoxes.size(); ++k)
    if (width <= kBoxes[k].first && height <= kBoxes[k].second) ++fits[k];
}

TriangleSizes measure_triangle_sizes(const std::string& path, Config& config) {
  auto reader = trace::open_trace(path);
  FunctionalPipeline::Options o;
  o.fill = config.raster.fill_convention == "top_left" ? FillConvention::TopLeft : FillConvention::BottomLeft;
  o.guard_band = static_cast<float>(config.clip.guard_band);
  o.geometry_only = true;
  FunctionalPipeline pipeline(o);
  TriangleSizes sizes;
  pipeline.set_triangle_observer([&](const SetupTriangle& t) {
    sizes.add(t.bounds.x1 - t.bounds.x0, t.bounds.y1 - t.bounds.y0);
  });
  Diagnostics diag;
  GlFrontEnd fe(pipeline, diag, path, reader->format());
  trace::Call call;
  while (reader->next(call)) fe.execute(call);
  return sizes;
}

}  // namespace gfx
