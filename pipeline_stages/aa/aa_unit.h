// The antialiasing unit. With raster.aa = none it is bypassed: items pass
// through with no cycles, as a disabled stage must. With a mode on, the
// raster unit hands it the set-up primitives (the depth and fragment units
// are bypassed: it tests coverage, depth and colour per sample itself) and
// it writes the resolved frame into the back colour buffer at present.
//
// Cost model (raster.aa_* keys; the AA unit is one pipelined unit, so a
// batch costs its slowest stage):
//   ssaa/msaa  per primitive max(pixels visited / 16 + samples tested /
//              aa_samples_per_cycle, depth tests / aa_depth_per_cycle,
//              colour evaluations / aa_shades_per_cycle, sample writes /
//              aa_rop_per_cycle (aa_blend_per_cycle when blending)); sample
//              colour and depth through two write-back caches of 4x4-pixel
//              tiles (aa_cache_kib each) on the bus masters "color" and
//              "depth"; a clear writes its samples at rop.clear_bytes_per_cycle;
//              the resolve reads every sample once and writes the colour
//              buffer, at aa_resolve_per_cycle taps.
//   line       recording writes each primitive (aa_prim_bytes) into
//              scanline bins in memory; present runs two passes, each
//              reading the bins, inserting spans (aa_spans_per_cycle),
//              filtering segments and weighing crossings
//              (aa_segments_per_cycle) and per-pixel work
//              (aa_line_pixels_per_cycle); the horizontal pass writes an
//              intermediate RGBA8 + weight buffer (8 B/pixel) that the
//              vertical pass reads before writing the colour buffer.
// Bands are double-buffered: band b + 1's reads go out as band b's work
// starts (BusPort::read_async), and posted writes stall the unit only when
// the write buffer is full.
// Simplified: a pass's memory traffic and work are spread evenly over its
// bands of 16 lines; the sample buffers live in the same memory as the
// frame buffer (system, or the dedicated frame-buffer memory).
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "aa/aa_stage.h"
#include "common/frame_layout.h"
#include "common/params.h"
#include "common/tile_cache.h"
#include "common/unit_base.h"

namespace gfx {

// Maps a named region of `bytes` in the frame buffer's memory: its address and data.
using AaMemoryMap = std::function<std::pair<uint64_t, uint8_t*>(const std::string& region, uint64_t bytes)>;

class AaUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(AaUnit);
  // The bypass (raster.aa = none).
  AaUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum);
  AaUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
         double clear_bytes_per_cycle, BusPort& bus, const FrameLayout& fb, AaMemoryMap map);

  AaStage& stage() { return stage_; }
  const TileCacheStats& color_cache_stats() const { return color_cache_.stats(); }
  const TileCacheStats& depth_cache_stats() const { return depth_cache_.stats(); }

 private:
  void run();
  void bypass();
  void primitives(const Work& w);
  void clear(const Work& w);
  void present();
  void flush_caches();
  void resize(int width, int height);
  void present_points();
  void present_lines();
  void line_pass(const AaStats& s, bool horizontal);
  MemAccess rows(uint64_t base, uint64_t pitch, int y0, int y1, uint64_t row_bytes) const;
  uint64_t slot_bytes() const { return static_cast<uint64_t>(stage_.points().slots()) * 4; }

  RasterParams p_;
  double clear_rate_ = 64;
  BusPort* bus_ = nullptr;
  int color_master_ = -1, depth_master_ = -1;
  const FrameLayout* fb_ = nullptr;
  AaMemoryMap map_;
  AaStage stage_;
  TileCache color_cache_{4, 4, 1}, depth_cache_{4, 4, 1};
  uint64_t color_addr_ = 0, depth_addr_ = 0, line_addr_ = 0, bin_addr_ = 0, bin_bytes_ = 0, bin_head_ = 0;
  uint64_t binned_bytes_ = 0;  // bin bytes of the frame (read once per pass)
};

}  // namespace gfx
