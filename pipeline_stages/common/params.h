// Parameters of the units: one struct per unit, with defaults in the
// member initialisers and, in visit(), each key's range, unit and a
// one-line description, all in one place. The same visit() drives loading
// (TOML file and --set), validation, `gfxsim config dump` and the copy of
// the configuration in every report.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

#include "aa/aa_params.h"

namespace gfx {

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void field(const char* key, bool& value, const char* unit, const char* description) = 0;
  virtual void field(const char* key, int64_t& value, int64_t min, int64_t max, const char* unit,
                     const char* description) = 0;
  virtual void field(const char* key, double& value, double min, double max, const char* unit,
                     const char* description) = 0;
  // A string from a fixed set of choices.
  virtual void field(const char* key, std::string& value, std::initializer_list<const char*> choices,
                     const char* description) = 0;
};

// The clip stage.
struct ClipParams {
  static constexpr const char* kUnit = "clip";
  double guard_band = 1.0;
  double cycles_per_primitive = 1, cycles_per_clipped = 16;
  void visit(ParamVisitor& v) {
    v.field("guard_band", guard_band, 1.0, 1.0e6, "viewports",
            "x/y clip planes at this multiple of the viewport (1 = exact clipping, as Mesa)");
    v.field("cycles_per_primitive", cycles_per_primitive, 0, 1e6, "cycles", "clip test of one primitive");
    v.field("cycles_per_clipped", cycles_per_clipped, 0, 1e6, "cycles", "extra for a primitive that is cut");
  }
};

// The rasterizer: the traversal algorithm (all give the same coverage),
// the line rule, the small-triangle table's shape, and the cost of each
// algorithm's work. Costs assume the same 16 pixel lanes in every design
// (one 4x4 block, 16 bounding-box pixels or 16 span pixels per cycle) and
// one 4x4 block leaving the unit per cycles_per_block.
struct RasterParams {
  static constexpr const char* kUnit = "raster";
  std::string fill_convention = "bottom_left";
  std::string algorithm = "tiled";
  std::string line_algorithm = "gl";
  std::string aa = "none";
  int64_t samples = 1;
  AaKeys aa_keys;  // the other antialiasing keys (aa/aa_params.h)
  int64_t small_table_w = 8, small_table_h = 8, small_table_index_bits = 1;
  std::string small_table_index = "edge";
  double cycles_per_tile = 1, cycles_per_block16 = 1, cycles_per_block = 1;
  double ee_cycles_per_triangle = 1, ee_cycles_per_pixel = 0.0625;
  double walk_cycles_per_triangle = 2, walk_cycles_per_span = 1, walk_cycles_per_span_pixel = 0.0625;
  double table_cycles_per_lookup = 1, table_latency_cycles = 2, table_bytes_per_cycle = 16,
         table_cycles_per_fixup = 1;
  double dda_cycles_per_line = 1, dda_cycles_per_pixel = 1;
  void visit(ParamVisitor& v) {
    v.field("fill_convention", fill_convention, {"bottom_left", "top_left"},
            "horizontal edge that owns samples exactly on it, in GL's y-up terms (bottom_left: llvmpipe)");
    v.field("algorithm", algorithm, {"tiled", "edge_equation", "edge_walk", "small_table"},
            "triangle traversal, same coverage for all: tiled (64/16/4 descent with trivial accept and reject), "
            "edge_equation (bounding-box scan), edge_walk (scanline spans), small_table (precomputed masks, "
            "tiled for triangles that do not fit)");
    v.field("line_algorithm", line_algorithm, {"gl", "dda"},
            "lines: gl (llvmpipe's parallelogram through the triangle traversal) or dda (midpoint, one pixel "
            "per column of an x-major line; may differ from gl at ties)");
    v.field("aa", aa, {"none", "ssaa", "msaa", "line", "analytic"},
            "antialiasing: none, ssaa (supersampling), msaa (multisampling), line (line samples, Jones & Perry), "
            "analytic (exact box-filtered coverage, the reference; functional only)");
    v.field("samples", samples, 1, 1024, "samples",
            "samples per pixel: ssaa 4|16|64|256 (N x N), msaa 2|4|8|16; 1 for none, line and analytic");
    aa_keys.visit(v);
    v.field("small_table_w", small_table_w, 1, 8, "pixels", "small_table: width of the box a table triangle fits in");
    v.field("small_table_h", small_table_h, 1, 8, "pixels", "small_table: height of that box");
    v.field("small_table_index", small_table_index, {"edge", "triangle"},
            "small_table layout: edge (one entry per pair of vertex cells, three reads per triangle) or triangle "
            "(one entry per triple of cells, one read)");
    v.field("small_table_index_bits", small_table_index_bits, 0, 2, "bits",
            "small_table: sub-pixel bits of the vertex grid the index uses (0: whole-pixel cells); pixels the "
            "cells leave uncertain are corrected with the edge functions");
    v.field("cycles_per_tile", cycles_per_tile, 0, 1e6, "cycles", "tiled: testing a 64x64 tile against the edges");
    v.field("cycles_per_block16", cycles_per_block16, 0, 1e6, "cycles", "tiled: testing a 16x16 block");
    v.field("cycles_per_block", cycles_per_block, 0, 1e6, "cycles",
            "every algorithm: emitting a 4x4 block with its coverage (tiled: includes its test)");
    v.field("ee_cycles_per_triangle", ee_cycles_per_triangle, 0, 1e6, "cycles",
            "edge_equation: bounding box and edge values at its corner");
    v.field("ee_cycles_per_pixel", ee_cycles_per_pixel, 0, 1e6, "cycles/pixel",
            "edge_equation: testing one bounding-box pixel (1/16: 16 evaluators)");
    v.field("walk_cycles_per_triangle", walk_cycles_per_triangle, 0, 1e6, "cycles",
            "edge_walk: ordering the edges and setting up their x steppers");
    v.field("walk_cycles_per_span", walk_cycles_per_span, 0, 1e6, "cycles",
            "edge_walk: stepping to the next scanline and computing its span ends (empty rows too)");
    v.field("walk_cycles_per_span_pixel", walk_cycles_per_span_pixel, 0, 1e6, "cycles/pixel",
            "edge_walk: filling one span pixel (1/16: 16 pixels per cycle)");
    v.field("table_cycles_per_lookup", table_cycles_per_lookup, 0, 1e6, "cycles",
            "small_table: fit test and index arithmetic of one triangle");
    v.field("table_latency_cycles", table_latency_cycles, 0, 1e6, "cycles",
            "small_table: table read latency not hidden, per lookup (on-chip SRAM; raise for an off-chip table)");
    v.field("table_bytes_per_cycle", table_bytes_per_cycle, 1, 1e6, "B/cycle", "small_table: table read port width");
    v.field("table_cycles_per_fixup", table_cycles_per_fixup, 0, 1e6, "cycles",
            "small_table: evaluating the edges on a 4x4 block the table leaves uncertain");
    v.field("dda_cycles_per_line", dda_cycles_per_line, 0, 1e6, "cycles", "dda: set-up of one line (slope, first pixel)");
    v.field("dda_cycles_per_pixel", dda_cycles_per_pixel, 0, 1e6, "cycles/pixel", "dda: one step of the midpoint loop");
  }
};

// The simulation as a whole.
struct SimParams {
  static constexpr const char* kUnit = "sim";
  std::string mode = "timed";
  std::string fidelity = "approx";
  double quantum_ns = 1000;
  double gpu_clock_mhz = 500;
  void visit(ParamVisitor& v) {
    v.field("mode", mode, {"timed", "functional"},
            "timed: the SystemC model with cycles, bandwidth and scan-out; functional: frames and counters only");
    v.field("fidelity", fidelity, {"approx", "detailed"},
            "work-item grain: approx (batches of primitives and blocks, bus chunks) or detailed (one primitive, one block, one bus burst)");
    v.field("quantum_ns", quantum_ns, 1, 1e9, "ns", "how far a unit may run ahead of SystemC's time before it yields");
    v.field("gpu_clock_mhz", gpu_clock_mhz, 1, 1e5, "MHz", "clock of the display processor and the pipeline units");
  }
};

// The host processor that plays the trace (the GL driver).
struct CpuParams {
  static constexpr const char* kUnit = "cpu";
  double clock_mhz = 2000;
  double cycles_per_call = 40;
  double cycles_per_byte = 0.25;
  void visit(ParamVisitor& v) {
    v.field("clock_mhz", clock_mhz, 1, 1e5, "MHz", "CPU clock");
    v.field("cycles_per_call", cycles_per_call, 0, 1e9, "cycles", "driver work per GL call");
    v.field("cycles_per_byte", cycles_per_byte, 0, 1e6, "cycles/B", "copying vertex data and commands");
  }
};

// System memory (and the dedicated frame-buffer memory, which is the same kind).
struct MemoryParams {
  static constexpr const char* kUnit = "memory";
  std::string frame_buffer = "system";
  double clock_mhz = 800;
  int64_t bytes_per_cycle = 8;
  int64_t banks = 8;
  int64_t row_bytes = 2048;
  int64_t cas_cycles = 14;
  int64_t row_miss_cycles = 28;
  int64_t ring_kib = 1024;
  int64_t vertex_heap_kib = 16384;
  void visit(ParamVisitor& v) {
    v.field("frame_buffer", frame_buffer, {"system", "dedicated"},
            "where colour and depth buffers live: system memory, or a memory of their own on its own bus");
    v.field("clock_mhz", clock_mhz, 1, 1e5, "MHz", "memory clock");
    v.field("bytes_per_cycle", bytes_per_cycle, 1, 4096, "B/cycle", "data transferred per memory cycle");
    v.field("banks", banks, 1, 256, "banks", "independent banks, each with one open row");
    v.field("row_bytes", row_bytes, 64, 1 << 20, "B", "bytes of one row of a bank");
    v.field("cas_cycles", cas_cycles, 0, 1000, "cycles", "read latency on an open row");
    v.field("row_miss_cycles", row_miss_cycles, 0, 1000, "cycles", "extra time to close a row and open another");
    v.field("ring_kib", ring_kib, 4, 1 << 20, "KiB", "size of the command ring");
    v.field("vertex_heap_kib", vertex_heap_kib, 64, 1 << 22, "KiB", "size of the vertex data heap the driver copies into");
  }
};

// The system bus (and the frame-buffer memory's bus when it is dedicated).
struct BusParams {
  static constexpr const char* kUnit = "bus";
  int64_t width_bytes = 16;
  double clock_mhz = 500;
  int64_t burst_bytes = 64;
  int64_t chunk_bytes = 1024;
  std::string arbitration = "round_robin";
  int64_t write_buffer = 16;
  // Fixed priority (lower wins) and weights, per master.
  int64_t priority_video = 0, priority_cpu = 1, priority_cmd_fetch = 2, priority_vertex_fetch = 3,
          priority_texture = 4, priority_depth = 5, priority_color = 6;
  int64_t weight_video = 1, weight_cpu = 1, weight_cmd_fetch = 1, weight_vertex_fetch = 1, weight_texture = 1,
          weight_depth = 1, weight_color = 1;
  void visit(ParamVisitor& v) {
    v.field("width_bytes", width_bytes, 1, 4096, "B", "bytes moved per bus cycle");
    v.field("clock_mhz", clock_mhz, 1, 1e5, "MHz", "bus clock");
    v.field("burst_bytes", burst_bytes, 4, 4096, "B", "bytes of one memory burst (row hits are decided per burst)");
    v.field("chunk_bytes", chunk_bytes, 4, 1 << 20, "B", "bytes granted at once at approx fidelity");
    v.field("arbitration", arbitration, {"round_robin", "fixed_priority", "weighted"},
            "who gets the bus when several masters wait");
    v.field("write_buffer", write_buffer, 1, 1 << 16, "requests", "posted writes a master may have outstanding");
    const char* pd = "fixed-priority rank of the master (0 = highest)";
    v.field("priority.video", priority_video, 0, 100, "", pd);
    v.field("priority.cpu", priority_cpu, 0, 100, "", pd);
    v.field("priority.cmd_fetch", priority_cmd_fetch, 0, 100, "", pd);
    v.field("priority.vertex_fetch", priority_vertex_fetch, 0, 100, "", pd);
    v.field("priority.texture", priority_texture, 0, 100, "", pd);
    v.field("priority.depth", priority_depth, 0, 100, "", pd);
    v.field("priority.color", priority_color, 0, 100, "", pd);
    const char* wd = "weighted arbitration: chunks granted per round";
    v.field("weight.video", weight_video, 1, 1000, "", wd);
    v.field("weight.cpu", weight_cpu, 1, 1000, "", wd);
    v.field("weight.cmd_fetch", weight_cmd_fetch, 1, 1000, "", wd);
    v.field("weight.vertex_fetch", weight_vertex_fetch, 1, 1000, "", wd);
    v.field("weight.texture", weight_texture, 1, 1000, "", wd);
    v.field("weight.depth", weight_depth, 1, 1000, "", wd);
    v.field("weight.color", weight_color, 1, 1000, "", wd);
  }
  int64_t priority_of(const std::string& m) const;
  int64_t weight_of(const std::string& m) const;
};

// The display: video timings and the scan-out FIFO.
struct DisplayParams {
  static constexpr const char* kUnit = "display";
  double refresh_hz = 60;
  bool vsync = true;
  int64_t h_front_porch = 16, h_sync = 96, h_back_porch = 48;
  int64_t v_front_porch = 10, v_sync = 2, v_back_porch = 33;
  int64_t fifo_bytes = 8192;
  int64_t fetch_bytes = 1024;
  void visit(ParamVisitor& v) {
    v.field("refresh_hz", refresh_hz, 1, 1000, "Hz", "refreshes per second (sets the pixel clock with the timings)");
    v.field("vsync", vsync, "", "swap buffers only at vertical blanking (off: at once, with tearing)");
    v.field("h_front_porch", h_front_porch, 0, 1 << 16, "pixels", "blank pixels after the active line");
    v.field("h_sync", h_sync, 0, 1 << 16, "pixels", "horizontal sync pulse");
    v.field("h_back_porch", h_back_porch, 0, 1 << 16, "pixels", "blank pixels before the active line");
    v.field("v_front_porch", v_front_porch, 0, 1 << 16, "lines", "blank lines after the active frame");
    v.field("v_sync", v_sync, 0, 1 << 16, "lines", "vertical sync pulse");
    v.field("v_back_porch", v_back_porch, 0, 1 << 16, "lines", "blank lines before the active frame");
    v.field("fifo_bytes", fifo_bytes, 64, 1 << 24, "B", "scan-out line FIFO");
    v.field("fetch_bytes", fetch_bytes, 16, 1 << 20, "B", "bytes the video controller asks for at once (refill grain)");
  }
};

// Per-item costs of the display processor and the pipeline units, in GPU clock cycles.
struct DpParams {
  static constexpr const char* kUnit = "dp";
  double cycles_per_packet = 8, cycles_per_byte = 0.125;
  void visit(ParamVisitor& v) {
    v.field("cycles_per_packet", cycles_per_packet, 0, 1e6, "cycles", "decoding one command packet");
    v.field("cycles_per_byte", cycles_per_byte, 0, 1e6, "cycles/B", "parsing packet payload");
  }
};

struct VertexParams {
  static constexpr const char* kUnit = "vertex";
  double cycles_per_vertex = 4, cycles_per_light = 8;
  int64_t cache_entries = 32;
  int64_t batch_vertices = 32;
  void visit(ParamVisitor& v) {
    v.field("cycles_per_vertex", cycles_per_vertex, 0, 1e6, "cycles", "transform of one vertex");
    v.field("cycles_per_light", cycles_per_light, 0, 1e6, "cycles", "lighting of one vertex by one light");
    v.field("cache_entries", cache_entries, 0, 1 << 16, "vertices", "post-transform cache (FIFO replacement; 0 = none)");
    v.field("batch_vertices", batch_vertices, 1, 1 << 20, "vertices", "positions whose vertex data one bus request fetches");
  }
};

struct SetupParams {
  static constexpr const char* kUnit = "setup";
  double cycles_per_triangle = 2, cycles_per_line = 4, cycles_per_point = 1, cycles_per_rejected = 1;
  void visit(ParamVisitor& v) {
    v.field("cycles_per_triangle", cycles_per_triangle, 0, 1e6, "cycles", "edge and plane set-up of a triangle");
    v.field("cycles_per_line", cycles_per_line, 0, 1e6, "cycles", "set-up of a line");
    v.field("cycles_per_point", cycles_per_point, 0, 1e6, "cycles", "set-up of a point");
    v.field("cycles_per_rejected", cycles_per_rejected, 0, 1e6, "cycles", "a culled or zero-area primitive");
  }
};

struct DepthParams {
  static constexpr const char* kUnit = "depth";
  double cycles_per_block = 1;
  int64_t tile_w = 8, tile_h = 8, cache_tiles = 64, prefetch_blocks = 16;
  void visit(ParamVisitor& v) {
    v.field("prefetch_blocks", prefetch_blocks, 1, 1 << 16, "blocks",
            "blocks read ahead: their tile misses go to memory as one request");
    v.field("cycles_per_block", cycles_per_block, 0, 1e6, "cycles", "depth test of one 4x4 block");
    v.field("tile_w", tile_w, 4, 256, "pixels", "width of a depth cache tile");
    v.field("tile_h", tile_h, 1, 256, "pixels", "height of a depth cache tile");
    v.field("cache_tiles", cache_tiles, 1, 1 << 16, "tiles", "depth cache size (LRU, write-back)");
  }
};

struct FragmentParams {
  static constexpr const char* kUnit = "fragment";
  double fragments_per_cycle = 4;
  void visit(ParamVisitor& v) {
    v.field("fragments_per_cycle", fragments_per_cycle, 0.01, 1e6, "fragments/cycle", "colour interpolation rate");
  }
};

struct RopParams {
  static constexpr const char* kUnit = "rop";
  double cycles_per_block = 1, blend_cycles_per_block = 2, clear_bytes_per_cycle = 64;
  int64_t tile_w = 8, tile_h = 8, cache_tiles = 64, prefetch_blocks = 16;
  void visit(ParamVisitor& v) {
    v.field("prefetch_blocks", prefetch_blocks, 1, 1 << 16, "blocks",
            "blocks read ahead: their tile misses go to memory as one request");
    v.field("cycles_per_block", cycles_per_block, 0, 1e6, "cycles", "writing one 4x4 block");
    v.field("blend_cycles_per_block", blend_cycles_per_block, 0, 1e6, "cycles", "blending one 4x4 block");
    v.field("clear_bytes_per_cycle", clear_bytes_per_cycle, 1, 1e6, "B/cycle", "clear rate of colour and depth");
    v.field("tile_w", tile_w, 4, 256, "pixels", "width of a colour cache tile");
    v.field("tile_h", tile_h, 1, 256, "pixels", "height of a colour cache tile");
    v.field("cache_tiles", cache_tiles, 1, 1 << 16, "tiles", "colour cache size (LRU, write-back)");
  }
};

// Depths of the FIFOs between units, and the batch sizes of approx fidelity.
struct FifoParams {
  static constexpr const char* kUnit = "fifo";
  int64_t commands = 64, primitives = 16, blocks = 32;
  int64_t batch_primitives = 64, batch_blocks = 64;
  void visit(ParamVisitor& v) {
    v.field("commands", commands, 1, 1 << 20, "items", "display processor to vertex unit");
    v.field("primitives", primitives, 1, 1 << 20, "items", "between vertex, clip, setup and raster");
    v.field("blocks", blocks, 1, 1 << 20, "items", "between raster, depth, fragment, AA and ROP");
    v.field("batch_primitives", batch_primitives, 1, 1 << 16, "primitives", "primitives per item at approx fidelity");
    v.field("batch_blocks", batch_blocks, 1, 1 << 16, "blocks", "4x4 blocks per item at approx fidelity");
  }
};

}  // namespace gfx
