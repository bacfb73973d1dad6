// The rasterizer as a what-if: one of several traversal algorithms
// (raster.algorithm), all with the same fill convention and exact integer
// edge functions and so the same coverage; they differ in the work they do,
// which the raster unit's cost model charges (raster_unit.h). Every
// algorithm emits 4x4 blocks (x, y multiples of 4, y down) with non-empty
// coverage masks, each covered pixel once, in any order within a primitive.
//
//   tiled          64/16/4 hierarchical descent (raster_core.h)
//   edge_equation  bounding-box scan (edge_equation_raster.h)
//   edge_walk      scanline spans (edge_walk_raster.h)
//   small_table    precomputed masks for triangles in a w x h box, tiled
//                  for the others (small_table_raster.h)
//
// Lines (4 edges) take the tiled walk of their GL parallelogram unless
// raster.line_algorithm = dda (dda_raster.h), which may differ from GL;
// points (no edges: a square of whole pixels) always take the tiled walk.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/params.h"
#include "raster/dda_raster.h"
#include "raster/edge_equation_raster.h"
#include "raster/edge_walk_raster.h"
#include "raster/raster_core.h"
#include "raster/small_table_raster.h"

namespace gfx {

enum class RasterAlgorithm : uint8_t { Tiled, EdgeEquation, EdgeWalk, SmallTable };
enum class LineAlgorithm : uint8_t { Gl, Dda };

RasterAlgorithm raster_algorithm_from_name(const std::string& name);
const char* raster_algorithm_name(RasterAlgorithm a);

struct RasterOptions {
  RasterAlgorithm algorithm = RasterAlgorithm::Tiled;
  LineAlgorithm lines = LineAlgorithm::Gl;
  SmallTableShape table;
};
// From the configuration (whose loader has already checked every value).
RasterOptions raster_options(const RasterParams& p);
FillConvention fill_convention_from_name(const std::string& name);

// Every counter of every algorithm: what the cost model charges.
struct RasterWork {
  RasterStats tiled;  // tiled walk: its triangles, fallbacks, GL lines, points
  EdgeEquationStats edge_equation;
  EdgeWalkStats edge_walk;
  SmallTableStats small_table;
  DdaStats dda;
};

// A counter for the report: "raster.NAME", value, unit, description.
struct RasterCounter {
  std::string key;
  uint64_t value;
  const char* unit;
  const char* description;
};

class RasterEngine {
 public:
  // The fill convention is setup's: the DDA needs it to find a line's ends.
  void configure(const RasterOptions& o, FillConvention fill);
  void set_algorithm(RasterAlgorithm a);
  RasterAlgorithm algorithm() const { return options_.algorithm; }
  const RasterOptions& options() const { return options_; }

  template <class EmitBlock>
  void rasterize(const SetupTriangle& t, EmitBlock&& emit) {
    if (t.num_edges == 3) {
      switch (options_.algorithm) {
        case RasterAlgorithm::Tiled: break;
        case RasterAlgorithm::EdgeEquation: return edge_equation_.rasterize(t, emit);
        case RasterAlgorithm::EdgeWalk: return edge_walk_.rasterize(t, emit);
        case RasterAlgorithm::SmallTable:
          if (small_table_.rasterize(t, emit)) return;
          break;
      }
    } else if (t.num_edges == 4 && options_.lines == LineAlgorithm::Dda) {
      if (dda_.rasterize(t, emit)) return;
    }
    tiled_.rasterize(t, emit);
  }

  // The common counters over all algorithms: tiles and 16x16 blocks of the
  // tiled walk, 4x4 blocks and fragments of every algorithm; blocks
  // evaluated per sample include the small table's fix-ups.
  RasterStats stats() const;
  RasterWork work() const;
  // The active algorithm's own counters (and the table's memory), for the report.
  std::vector<RasterCounter> counters() const;
  RasterCore& tiled() { return tiled_; }

 private:
  RasterOptions options_;
  RasterCore tiled_;
  EdgeEquationRaster edge_equation_;
  EdgeWalkRaster edge_walk_;
  SmallTableRaster small_table_;
  DdaLineRaster dda_;
};

}  // namespace gfx
