#include "pipeline_stats.h"

namespace gfx {

StatTable stat_table(const PipelineStats& s) {
  StatTable t;
  const auto add = [&](const char* key, uint64_t v, const char* unit, const char* d) { t[key] = {v, unit, d}; };
  add("vertex.draws", s.vertex.draws, "draws", "draw commands received");
  add("vertex.vertices_in", s.vertex.vertices_in, "vertices", "vertex positions in draws (indices for indexed draws)");
  add("vertex.vertices_shaded", s.vertex.vertices_shaded, "vertices", "vertices transformed and lit (after the post-transform cache)");
  add("vertex.lights_evaluated", s.vertex.lights_evaluated, "vertex-lights", "per-vertex light evaluations");
  add("assembly.triangles", s.assembly.triangles, "triangles", "triangles assembled");
  add("assembly.lines", s.assembly.lines, "lines", "lines assembled");
  add("assembly.points", s.assembly.points, "points", "points assembled");
  add("clip.trivially_accepted", s.clip.trivially_accepted, "primitives", "inside every clip plane");
  add("clip.trivially_rejected", s.clip.trivially_rejected, "primitives", "entirely outside one clip plane");
  add("clip.clipped", s.clip.clipped, "primitives", "cut by at least one plane");
  add("clip.dropped_nonfinite", s.clip.dropped_nonfinite, "primitives", "dropped: NaN or infinite coordinates");
  add("clip.dropped_degenerate", s.clip.dropped_degenerate, "primitives", "dropped: nothing left after clipping");
  add("setup.triangles_in", s.setup.triangles_in, "triangles", "triangles reaching setup (after clipping and fanning)");
  add("setup.culled", s.setup.culled, "triangles", "removed by face culling");
  add("setup.zero_area", s.setup.zero_area, "triangles", "dropped: zero area after snapping");
  add("setup.out_of_range", s.setup.out_of_range, "triangles", "dropped: window position not finite or beyond the guard band");
  add("setup.empty_bounds", s.setup.empty_bounds, "triangles", "bounding box outside viewport/scissor/surface");
  add("setup.triangles_out", s.setup.triangles_out, "triangles", "triangles sent to the rasterizer");
  add("raster.tiles64", s.raster.tiles64, "tiles", "64x64 tiles visited");
  add("raster.blocks16", s.raster.blocks16, "blocks", "16x16 blocks visited");
  add("raster.blocks4", s.raster.blocks4, "blocks", "4x4 blocks with coverage sent on");
  add("raster.blocks4_partial", s.raster.blocks4_partial, "blocks", "4x4 blocks evaluated per sample");
  add("raster.fragments", s.raster.fragments, "fragments", "covered samples of triangles, lines and points");
  add("setup.lines_out", s.setup.lines_out, "lines", "lines sent to the rasterizer");
  add("setup.points_out", s.setup.points_out, "points", "points sent to the rasterizer");
  add("fragment.blocks", s.fragment.blocks, "blocks", "4x4 blocks shaded");
  add("fragment.fragments_shaded", s.fragment.fragments_shaded, "fragments", "fragments whose colour was computed");
  add("depth.tested", s.depth.tested, "fragments", "fragments depth-tested");
  add("depth.passed", s.depth.passed, "fragments", "fragments that passed the depth test");
  add("depth.writes", s.depth.writes, "fragments", "depth values written");
  add("rop.pixels_written", s.rop.pixels_written, "pixels", "colour writes");
  add("rop.pixels_blended", s.rop.pixels_blended, "pixels", "colour writes that blended with the destination");
  add("clear.clears", s.clear.clears, "clears", "glClear commands");
  add("clear.color_pixels", s.clear.color_pixels, "pixels", "colour pixels cleared");
  add("clear.depth_pixels", s.clear.depth_pixels, "pixels", "depth pixels cleared");
  if (s.aa.active) for_each_aa_stat(s.aa, add);
  return t;
}

StatTable stat_delta(const StatTable& a, const StatTable& b) {
  StatTable d = a;
  for (auto& [k, v] : d) {
    auto it = b.find(k);
    if (it != b.end()) v.value -= it->second.value;
  }
  return d;
}

}  // namespace gfx
