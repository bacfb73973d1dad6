// The antialiasing keys of the raster unit beyond raster.aa and
// raster.samples (filters, patterns, line-sample choices and the AA unit's
// costs), kept apart so RasterParams only embeds them. See aa_unit.h for
// what each cost means and docs/AA.md for the modes.
#pragma once

#include <cstdint>
#include <string>

namespace gfx {

struct AaKeys {
  std::string aa_pattern = "ordered", aa_filter = "box", line_blend = "hermite";
  double aa_filter_scale = 1, line_blend_width = 1;
  bool line_color_weight = true;
  double aa_samples_per_cycle = 16, aa_depth_per_cycle = 16, aa_shades_per_cycle = 4, aa_rop_per_cycle = 16,
         aa_blend_per_cycle = 8, aa_resolve_per_cycle = 16, aa_spans_per_cycle = 1, aa_segments_per_cycle = 4,
         aa_line_pixels_per_cycle = 4;
  int64_t aa_cache_kib = 16, aa_prim_bytes = 128, aa_bin_kib = 4096;

  template <class Visitor>
  void visit(Visitor& v) {
    v.field("aa_pattern", aa_pattern, {"ordered", "rotated"},
            "ssaa sample positions: ordered N x N grid, or the grid rotated by atan(1/N) (N-rooks)");
    v.field("aa_filter", aa_filter, {"box", "tent", "mitchell"},
            "resolve filter (ssaa, msaa) and the line samples' 1D filter: box (1 px), tent (2 px), mitchell (B=C=1/3, 4 px)");
    v.field("aa_filter_scale", aa_filter_scale, 0.25, 4, "", "filter support as a multiple of its natural width");
    v.field("line_blend", line_blend, {"hermite", "step", "linear"},
            "line: blend of the horizontal and vertical samples by their weight share t (hermite: cubic ramp)");
    v.field("line_blend_width", line_blend_width, 0.01, 1, "",
            "line: width of the Hermite ramp, centred on t = 1/2 (1: over the whole of [0, 1])");
    v.field("line_color_weight", line_color_weight, "",
            "line: weight each edge crossing by the colour change across it, as well as by sin^2");
    v.field("aa_samples_per_cycle", aa_samples_per_cycle, 0.01, 1e6, "samples/cycle", "AA unit: sample coverage tests");
    v.field("aa_depth_per_cycle", aa_depth_per_cycle, 0.01, 1e6, "samples/cycle", "AA unit: per-sample depth tests");
    v.field("aa_shades_per_cycle", aa_shades_per_cycle, 0.01, 1e6, "fragments/cycle",
            "AA unit: colour evaluations (per sample in ssaa, per pixel in msaa)");
    v.field("aa_rop_per_cycle", aa_rop_per_cycle, 0.01, 1e6, "samples/cycle", "AA unit: sample colour writes");
    v.field("aa_blend_per_cycle", aa_blend_per_cycle, 0.01, 1e6, "samples/cycle", "AA unit: blended sample writes");
    v.field("aa_resolve_per_cycle", aa_resolve_per_cycle, 0.01, 1e6, "taps/cycle", "AA unit: resolve filter taps");
    v.field("aa_spans_per_cycle", aa_spans_per_cycle, 0.01, 1e6, "spans/cycle",
            "line: span insertions (a primitive crossing a scanline or column) and span pieces edited");
    v.field("aa_segments_per_cycle", aa_segments_per_cycle, 0.01, 1e6, "segments/cycle",
            "line: visible segments filtered through the summed filter table, and edge crossings weighed");
    v.field("aa_line_pixels_per_cycle", aa_line_pixels_per_cycle, 0.01, 1e6, "pixels/cycle",
            "line: per-pixel work of a pass (table set-up, weight normalisation, Hermite blend)");
    v.field("aa_cache_kib", aa_cache_kib, 1, 1 << 16, "KiB", "AA unit: each of the sample colour and depth tile caches");
    v.field("aa_prim_bytes", aa_prim_bytes, 16, 4096, "B", "line: a set-up primitive in the scanline bins");
    v.field("aa_bin_kib", aa_bin_kib, 64, 1 << 22, "KiB", "line: memory for the scanline bins (a ring)");
  }
};

}  // namespace gfx
