#include "raster_engine.h"

#include <stdexcept>

namespace gfx {

RasterAlgorithm raster_algorithm_from_name(const std::string& name) {
  if (name == "tiled") return RasterAlgorithm::Tiled;
  if (name == "edge_equation") return RasterAlgorithm::EdgeEquation;
  if (name == "edge_walk") return RasterAlgorithm::EdgeWalk;
  if (name == "small_table") return RasterAlgorithm::SmallTable;
  throw std::invalid_argument("unknown raster algorithm " + name);
}

const char* raster_algorithm_name(RasterAlgorithm a) {
  switch (a) {
    case RasterAlgorithm::Tiled: return "tiled";
    case RasterAlgorithm::EdgeEquation: return "edge_equation";
    case RasterAlgorithm::EdgeWalk: return "edge_walk";
    case RasterAlgorithm::SmallTable: return "small_table";
  }
  return "?";
}

RasterOptions raster_options(const RasterParams& p) {
  RasterOptions o;
  o.algorithm = raster_algorithm_from_name(p.algorithm);
  o.lines = p.line_algorithm == "dda" ? LineAlgorithm::Dda : LineAlgorithm::Gl;
  o.table.w = static_cast<int>(p.small_table_w);
  o.table.h = static_cast<int>(p.small_table_h);
  o.table.index_bits = static_cast<int>(p.small_table_index_bits);
  o.table.per_triangle = p.small_table_index == "triangle";
  return o;
}

FillConvention fill_convention_from_name(const std::string& name) {
  return name == "top_left" ? FillConvention::TopLeft : FillConvention::BottomLeft;
}

void RasterEngine::configure(const RasterOptions& o, FillConvention fill) {
  options_ = o;
  dda_.set_fill_convention(fill);
  // The table is built only when it is used.
  if (o.algorithm == RasterAlgorithm::SmallTable) small_table_.configure(o.table);
}

void RasterEngine::set_algorithm(RasterAlgorithm a) {
  RasterOptions o = options_;
  o.algorithm = a;
  configure(o, dda_.fill_convention());
}

RasterStats RasterEngine::stats() const {
  RasterStats s = tiled_.stats();
  for (const EmitTally* t : {&edge_equation_.stats().out, &edge_walk_.stats().out, &small_table_.stats().out,
                             &dda_.stats().out}) {
    s.blocks4 += t->blocks;
    s.fragments += t->fragments;
  }
  s.blocks4_partial += small_table_.stats().fixup_blocks;
  return s;
}

RasterWork RasterEngine::work() const {
  return {tiled_.stats(), edge_equation_.stats(), edge_walk_.stats(), small_table_.stats(), dda_.stats()};
}

std::vector<RasterCounter> RasterEngine::counters() const {
  std::vector<RasterCounter> c;
  const auto add = [&](const char* key, uint64_t v, const char* unit, const char* d) {
    c.push_back({std::string("raster.") + key, v, unit, d});
  };
  switch (options_.algorithm) {
    case RasterAlgorithm::Tiled: break;
    case RasterAlgorithm::EdgeEquation: {
      const EdgeEquationStats& s = edge_equation_.stats();
      add("ee_triangles", s.triangles, "triangles", "edge_equation: triangles scanned");
      add("ee_pixels_tested", s.pixels_tested, "pixels", "edge_equation: bounding-box pixels tested");
      break;
    }
    case RasterAlgorithm::EdgeWalk: {
      const EdgeWalkStats& s = edge_walk_.stats();
      add("walk_triangles", s.triangles, "triangles", "edge_walk: triangles walked");
      add("walk_rows", s.rows, "rows", "edge_walk: scanlines stepped");
      add("walk_spans", s.spans, "spans", "edge_walk: scanlines with a non-empty span");
      add("walk_span_pixels", s.span_pixels, "pixels", "edge_walk: pixels of all spans");
      break;
    }
    case RasterAlgorithm::SmallTable: {
      const SmallTableStats& s = small_table_.stats();
      const SmallTable& t = *small_table_.table();
      const bool tri = options_.table.per_triangle;
      add("table_lookups", s.lookups, "triangles", "small_table: triangles that fit the box (table hits)");
      add("table_fallbacks", s.fallbacks, "triangles", "small_table: triangles too big for the box, walked tiled");
      const uint64_t tried = s.lookups + s.fallbacks;
      add("table_hit_ppm", tried ? s.lookups * 1000000 / tried : 0, "ppm",
          "small_table: hit rate, table hits per million triangles rasterized (rounded down)");
      add("table_exact", s.exact, "triangles", "small_table: hits the table resolved without fix-up");
      add("table_reads", s.reads, "entries", "small_table: table entries read");
      add("table_bytes_read", s.bytes_read, "B", "small_table: bytes read from the table");
      add("table_fixup_blocks", s.fixup_blocks, "blocks", "small_table: 4x4 blocks corrected with the edge functions");
      add("table_uncertain_pixels", s.uncertain_pixels, "pixels", "small_table: pixels the table left to the edge functions");
      add("table_entries", t.entries(tri), "entries", "small_table: entries in the table (its layout)");
      add("table_bytes", t.memory_bytes(tri), "B", "small_table: memory the table needs");
      break;
    }
  }
  if (options_.lines == LineAlgorithm::Dda) {
    const DdaStats& s = dda_.stats();
    add("dda_lines", s.lines, "lines", "dda: lines drawn by the midpoint algorithm");
    add("dda_pixels", s.pixels, "pixels", "dda: pixels stepped");
    add("dda_fallbacks", s.fallbacks, "lines", "dda: degenerate lines left to the GL rule");
  }
  return c;
}

}  // namespace gfx
