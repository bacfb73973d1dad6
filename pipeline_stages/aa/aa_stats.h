// Counters of the antialiasing modes: the work each mode did, which the AA
// unit's cost model charges and the report lists (as aa.*, only when a mode
// other than none is configured, so the non-AA report is unchanged).
#pragma once

#include <cstdint>

namespace gfx {

struct AaStats {
  bool active = false;
  // Point-sampled modes (ssaa, msaa, analytic's fallback).
  uint64_t prims = 0;
  uint64_t pixels_visited = 0;   // pixels of non-empty 4x4 blocks in the primitive's bounds
  uint64_t pixels_partial = 0;   // of which had samples tested one by one
  uint64_t samples_tested = 0;   // samples of partial pixels
  uint64_t samples_covered = 0;
  uint64_t depth_tested = 0, depth_passed = 0, depth_writes = 0;
  uint64_t shaded = 0;           // colour evaluations (per sample: ssaa; per pixel: msaa)
  uint64_t color_writes = 0, blended = 0;
  uint64_t samples_cleared = 0;
  uint64_t resolve_taps = 0, pixels_resolved = 0;
  // Line samples.
  uint64_t prims_binned = 0;
  uint64_t span_inserts = 0;     // a primitive crossing a scanline (row or column)
  uint64_t span_pieces = 0;      // existing span pieces an insertion edited
  uint64_t segments_filtered = 0;
  uint64_t crossings_weighed = 0;
  uint64_t line_pixels = 0;      // pixels of both passes
  // Analytic reference.
  uint64_t exact_frames = 0, fallback_frames = 0;
  uint64_t polygon_clips = 0;
};

// What a did beyond b, counter by counter (a later snapshot minus an earlier one).
inline AaStats aa_delta(const AaStats& a, const AaStats& b) {
  AaStats d = a;
  d.prims -= b.prims;
  d.pixels_visited -= b.pixels_visited;
  d.pixels_partial -= b.pixels_partial;
  d.samples_tested -= b.samples_tested;
  d.samples_covered -= b.samples_covered;
  d.depth_tested -= b.depth_tested;
  d.depth_passed -= b.depth_passed;
  d.depth_writes -= b.depth_writes;
  d.shaded -= b.shaded;
  d.color_writes -= b.color_writes;
  d.blended -= b.blended;
  d.samples_cleared -= b.samples_cleared;
  d.resolve_taps -= b.resolve_taps;
  d.pixels_resolved -= b.pixels_resolved;
  d.prims_binned -= b.prims_binned;
  d.span_inserts -= b.span_inserts;
  d.span_pieces -= b.span_pieces;
  d.segments_filtered -= b.segments_filtered;
  d.crossings_weighed -= b.crossings_weighed;
  d.line_pixels -= b.line_pixels;
  d.exact_frames -= b.exact_frames;
  d.fallback_frames -= b.fallback_frames;
  d.polygon_clips -= b.polygon_clips;
  return d;
}

// add(key, value, unit, description) for every counter.
template <class Add>
void for_each_aa_stat(const AaStats& s, Add&& add) {
  add("aa.prims", s.prims, "primitives", "primitives drawn into the sample buffers");
  add("aa.pixels_visited", s.pixels_visited, "pixels", "pixels of the 4x4 blocks a primitive's samples were tested in");
  add("aa.pixels_partial", s.pixels_partial, "pixels", "pixels whose samples were tested one by one");
  add("aa.samples_tested", s.samples_tested, "samples", "coverage tests of single samples");
  add("aa.samples_covered", s.samples_covered, "samples", "samples covered by primitives");
  add("aa.depth_tested", s.depth_tested, "samples", "per-sample depth tests");
  add("aa.depth_passed", s.depth_passed, "samples", "samples that passed the depth test");
  add("aa.depth_writes", s.depth_writes, "samples", "per-sample depth writes");
  add("aa.shaded", s.shaded, "fragments", "colour evaluations (per sample in ssaa, per pixel in msaa)");
  add("aa.color_writes", s.color_writes, "samples", "sample colour writes");
  add("aa.blended", s.blended, "samples", "sample colour writes that blended");
  add("aa.samples_cleared", s.samples_cleared, "samples", "samples cleared (colour or depth)");
  add("aa.resolve_taps", s.resolve_taps, "taps", "filter taps of the resolves");
  add("aa.pixels_resolved", s.pixels_resolved, "pixels", "pixels written by resolves into the colour buffer");
  add("aa.prims_binned", s.prims_binned, "primitives", "line: primitives recorded for the scanline passes");
  add("aa.span_inserts", s.span_inserts, "spans", "line: primitive crossings of a scanline or column");
  add("aa.span_pieces", s.span_pieces, "spans", "line: existing span pieces edited by insertions");
  add("aa.segments_filtered", s.segments_filtered, "segments", "line: visible segments through the filter tables");
  add("aa.crossings_weighed", s.crossings_weighed, "edges", "line: edge crossings weighed");
  add("aa.line_pixels", s.line_pixels, "pixels", "line: pixels of the horizontal and vertical passes");
  add("aa.exact_frames", s.exact_frames, "frames", "analytic: frames resolved by exact area coverage");
  add("aa.fallback_frames", s.fallback_frames, "frames", "analytic: frames resolved by 1024x supersampling");
  add("aa.polygon_clips", s.polygon_clips, "clips", "analytic: pixel pieces clipped against primitives");
}

}  // namespace gfx
