#include "aa/aa_unit.h"

#include <algorithm>
#include <cmath>

#include "common/fp_env.h"

namespace gfx {
namespace {

constexpr int kBandLines = 16;   // lines of a resolve or line-pass band
constexpr size_t kWindow = 64;   // 4x4 blocks whose misses make one bus request

int cache_entries(int64_t kib, uint64_t tile_bytes) {
  return static_cast<int>(std::max<uint64_t>(1, static_cast<uint64_t>(kib) * 1024 / std::max<uint64_t>(1, tile_bytes)));
}

}  // namespace

AaUnit::AaUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum) : PipelineUnit(name, clock, quantum) {
  SC_THREAD(run);
}

AaUnit::AaUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
               double clear_bytes_per_cycle, BusPort& bus, const FrameLayout& fb, AaMemoryMap map)
    : PipelineUnit(name, clock, quantum), p_(p), clear_rate_(clear_bytes_per_cycle), bus_(&bus), fb_(&fb),
      map_(std::move(map)) {
  stage_.configure(aa_options(p));
  if (stage_.active()) {
    color_master_ = bus.master("color");
    depth_master_ = bus.master("depth");
    stage_.set_storage([this](const std::string& region, uint64_t bytes) {
      const auto [addr, data] = map_(region, bytes);
      if (region == "aa_color") color_addr_ = addr;
      if (region == "aa_depth") depth_addr_ = addr;
      return data;
    });
  }
  SC_THREAD(run);
}

MemAccess AaUnit::rows(uint64_t base, uint64_t pitch, int y0, int y1, uint64_t row_bytes) const {
  MemAccess a;
  a.addr = base + static_cast<uint64_t>(y0) * pitch;
  a.row_bytes = static_cast<uint32_t>(row_bytes);
  a.rows = static_cast<uint32_t>(std::max(0, y1 - y0));
  a.pitch = pitch;
  return a;
}

void AaUnit::resize(int width, int height) {
  stage_.resize(width, height);
  const uint64_t tile_bytes = 16 * slot_bytes();
  color_cache_ = TileCache(4, 4, cache_entries(p_.aa_keys.aa_cache_kib, tile_bytes));
  depth_cache_ = TileCache(4, 4, cache_entries(p_.aa_keys.aa_cache_kib, tile_bytes));
  if (stage_.options().mode == AaMode::Line) {
    line_addr_ = map_("aa_line", static_cast<uint64_t>(width) * height * 8).first;
    bin_bytes_ = static_cast<uint64_t>(p_.aa_keys.aa_bin_kib) * 1024;
    bin_addr_ = map_("aa_bins", bin_bytes_).first;
    bin_head_ = 0;
  }
}

void AaUnit::flush_caches() {
  if (!fb_ || !stage_.active()) return;
  const int w = stage_.width(), h = stage_.height();
  const uint64_t pitch = static_cast<uint64_t>(w) * slot_bytes();
  std::vector<MemAccess> c, z;
  for (int64_t t : color_cache_.flush()) c.push_back(color_cache_.tile_access(t, color_addr_, pitch, static_cast<int>(slot_bytes()), w, h));
  for (int64_t t : depth_cache_.flush()) z.push_back(depth_cache_.tile_access(t, depth_addr_, pitch, static_cast<int>(slot_bytes()), w, h));
  if (!c.empty()) stall_until(bus_->write(color_master_, c, local_time()));
  if (!z.empty()) stall_until(bus_->write(depth_master_, z, local_time()));
}

void AaUnit::primitives(const Work& w) {
  const DenormalsAreZero daz;
  const RenderState& state = *w.state;
  const auto& setups = *w.setups;
  if (stage_.options().mode == AaMode::Line || stage_.options().mode == AaMode::Analytic) {
    // Recorded for the passes at present; the records go to the bins.
    for (const SetupTriangle& t : setups) stage_.draw(t, state);
    const uint64_t bytes = setups.size() * static_cast<uint64_t>(p_.aa_keys.aa_prim_bytes);
    if (bin_bytes_ > 0 && bytes > 0) {
      stall_until(bus_->write(color_master_, MemAccess{bin_addr_ + bin_head_ % bin_bytes_, static_cast<uint32_t>(std::min(bytes, bin_bytes_)), 1, 0},
                  local_time()));
      bin_head_ += bytes;
    }
    work(static_cast<double>(setups.size()));
    return;
  }
  PointSampler& ps = stage_.points();
  ps.set_record_touches(true);
  const auto& m = state.blend.color_mask;
  const bool reads_dst = state.blend.enabled || !(m[0] && m[1] && m[2] && m[3]);
  double cycles = 0;
  std::vector<TouchedBlock> touches;
  for (const SetupTriangle& t : setups) {
    const AaStats before = stage_.stats();
    stage_.draw(t, state);
    const AaStats d = aa_delta(stage_.stats(), before);
    const double cover = static_cast<double>(d.pixels_visited) / 16 + static_cast<double>(d.samples_tested) / p_.aa_keys.aa_samples_per_cycle;
    const double depth = static_cast<double>(d.depth_tested) / p_.aa_keys.aa_depth_per_cycle;
    const double shade = static_cast<double>(d.shaded) / p_.aa_keys.aa_shades_per_cycle;
    const double rop = static_cast<double>(d.color_writes) / (state.blend.enabled ? p_.aa_keys.aa_blend_per_cycle : p_.aa_keys.aa_rop_per_cycle);
    cycles += std::max({cover, depth, shade, rop});
    touches.insert(touches.end(), ps.touches().begin(), ps.touches().end());
  }
  const int width = stage_.width(), height = stage_.height();
  const uint64_t pitch = static_cast<uint64_t>(width) * slot_bytes();
  const int bpp = static_cast<int>(slot_bytes());
  const bool depth_writes = state.depth.test_enabled && state.depth.write_mask;
  if (touches.empty()) {
    work(cycles);
    return;
  }
  for (size_t first = 0; first < touches.size(); first += kWindow) {
    const size_t last = std::min(touches.size(), first + kWindow);
    std::vector<MemAccess> c_reads, c_writes, z_reads, z_writes;
    for (size_t k = first; k < last; ++k) {
      const TouchedBlock& tb = touches[k];
      if (tb.depth_accessed) {
        const TileCache::Access a = depth_cache_.access(tb.x, tb.y, depth_writes);
        if (!a.hit) {
          if (a.evict_dirty) z_writes.push_back(depth_cache_.tile_access(a.evicted_tile, depth_addr_, pitch, bpp, width, height));
          z_reads.push_back(depth_cache_.tile_access(depth_cache_.tile_of(tb.x, tb.y), depth_addr_, pitch, bpp, width, height));
        }
      }
      if (tb.color_written) {
        const TileCache::Access a = color_cache_.access(tb.x, tb.y, true);
        if (!a.hit) {
          if (a.evict_dirty) c_writes.push_back(color_cache_.tile_access(a.evicted_tile, color_addr_, pitch, bpp, width, height));
          if (reads_dst) c_reads.push_back(color_cache_.tile_access(color_cache_.tile_of(tb.x, tb.y), color_addr_, pitch, bpp, width, height));
        }
      }
    }
    if (!z_writes.empty()) stall_until(bus_->write(depth_master_, z_writes, local_time()));
    if (!c_writes.empty()) stall_until(bus_->write(color_master_, c_writes, local_time()));
    if (!z_reads.empty()) stall_until(bus_->read(depth_master_, z_reads, local_time()));
    if (!c_reads.empty()) stall_until(bus_->read(color_master_, c_reads, local_time()));
    work(cycles * static_cast<double>(last - first) / static_cast<double>(touches.size()));
  }
}

void AaUnit::clear(const Work& w) {
  const int width = stage_.width(), height = stage_.height();
  if (width <= 0 || height <= 0) return;
  if (stage_.options().mode == AaMode::Line || stage_.options().mode == AaMode::Analytic) {
    stage_.clear(w.clear);
    if (bin_bytes_ > 0) {
      stall_until(bus_->write(color_master_, MemAccess{bin_addr_ + bin_head_ % bin_bytes_, static_cast<uint32_t>(p_.aa_keys.aa_prim_bytes), 1, 0}, local_time()));
      bin_head_ += static_cast<uint64_t>(p_.aa_keys.aa_prim_bytes);
    }
    work(1);
    return;
  }
  stage_.clear(w.clear);
  const AaClear a = make_aa_clear(w.clear, width, height);
  const PixelRect& r = a.rect;
  if (r.empty() || (!a.color && !a.depth)) return;
  color_cache_.invalidate();
  depth_cache_.invalidate();
  const uint64_t pitch = static_cast<uint64_t>(width) * slot_bytes();
  const uint64_t row_bytes = static_cast<uint64_t>(r.x1 - r.x0) * slot_bytes();
  const uint64_t x_off = static_cast<uint64_t>(r.x0) * slot_bytes();
  uint64_t bytes = 0;
  if (a.color) {
    stall_until(bus_->write(color_master_, rows(color_addr_ + x_off, pitch, r.y0, r.y1, row_bytes), local_time()));
    bytes += row_bytes * static_cast<uint64_t>(r.y1 - r.y0);
  }
  if (a.depth) {
    stall_until(bus_->write(depth_master_, rows(depth_addr_ + x_off, pitch, r.y0, r.y1, row_bytes), local_time()));
    bytes += row_bytes * static_cast<uint64_t>(r.y1 - r.y0);
  }
  work(static_cast<double>(bytes) / clear_rate_);
}

void AaUnit::present_points() {
  flush_caches();
  const AaStats before = stage_.stats();
  stage_.resolve(fb_->back_color());
  const AaStats d = aa_delta(stage_.stats(), before);
  const int width = stage_.width(), height = stage_.height();
  const uint64_t pitch = static_cast<uint64_t>(width) * slot_bytes();
  // Double-buffered: a band's samples are read while the one before resolves.
  const auto issue = [&](int y0) {
    return bus_->read_async(color_master_, {rows(color_addr_, pitch, y0, std::min(height, y0 + kBandLines), pitch)},
                            local_time());
  };
  std::shared_ptr<BusPort::PendingRead> next = height > 0 ? issue(0) : nullptr;
  for (int y0 = 0; y0 < height; y0 += kBandLines) {
    const int y1 = std::min(height, y0 + kBandLines);
    stall_until(BusPort::complete(*next));
    if (y1 < height) next = issue(y1);
    work(static_cast<double>(d.resolve_taps) * (y1 - y0) / height / p_.aa_keys.aa_resolve_per_cycle);
    stall_until(bus_->write(color_master_, rows(fb_->back_addr(), fb_->pitch, y0, y1, static_cast<uint64_t>(width) * 4),
                            local_time()));
  }
}

void AaUnit::line_pass(const AaStats& s, bool horizontal) {
  const int width = stage_.width(), height = stage_.height();
  const int lines = horizontal ? height : width;
  const int bands = (lines + kBandLines - 1) / kBandLines;
  if (bands == 0) return;
  const double compute = static_cast<double>(s.span_inserts + s.span_pieces) / p_.aa_keys.aa_spans_per_cycle +
                         static_cast<double>(s.segments_filtered + s.crossings_weighed) / p_.aa_keys.aa_segments_per_cycle +
                         static_cast<double>(s.line_pixels) / p_.aa_keys.aa_line_pixels_per_cycle;
  const uint64_t bins = std::min(binned_bytes_, bin_bytes_);
  const uint64_t inter_pitch = static_cast<uint64_t>(width) * 8;
  // A band's reads: the bins of the primitives that start in it (read once
  // per pass) and, in the vertical pass, the horizontal results of its
  // columns. Double-buffered: band b + 1's go out as band b's work starts.
  const auto issue = [&](int b) {
    std::vector<std::shared_ptr<BusPort::PendingRead>> r;
    const int v0 = b * kBandLines, v1 = std::min(lines, v0 + kBandLines);
    const uint64_t lo = bins * static_cast<uint64_t>(b) / bands, hi = bins * static_cast<uint64_t>(b + 1) / bands;
    if (hi > lo)
      r.push_back(bus_->read_async(color_master_, {MemAccess{bin_addr_ + lo, static_cast<uint32_t>(hi - lo), 1, 0}},
                                   local_time()));
    if (!horizontal) {
      const MemAccess a{line_addr_ + static_cast<uint64_t>(v0) * 8, static_cast<uint32_t>((v1 - v0) * 8),
                        static_cast<uint32_t>(height), inter_pitch};
      r.push_back(bus_->read_async(color_master_, {a}, local_time()));
    }
    return r;
  };
  auto next = issue(0);
  for (int b = 0; b < bands; ++b) {
    const int v0 = b * kBandLines, v1 = std::min(lines, v0 + kBandLines);
    stall_until(BusPort::complete(next, local_time()));
    if (b + 1 < bands) next = issue(b + 1);
    work(compute / bands);
    if (horizontal) {
      stall_until(bus_->write(color_master_, rows(line_addr_, inter_pitch, v0, v1, inter_pitch), local_time()));
    } else {
      MemAccess a{fb_->back_addr() + static_cast<uint64_t>(v0) * 4, static_cast<uint32_t>((v1 - v0) * 4),
                  static_cast<uint32_t>(height), fb_->pitch};
      stall_until(bus_->write(color_master_, a, local_time()));
    }
  }
}

void AaUnit::present_lines() {
  binned_bytes_ = stage_.frame().commands().size() * static_cast<uint64_t>(p_.aa_keys.aa_prim_bytes);
  stage_.resolve(fb_->back_color());
  line_pass(stage_.lines().pass_stats(true), true);
  line_pass(stage_.lines().pass_stats(false), false);
}

void AaUnit::present() {
  if (stage_.width() <= 0 || stage_.height() <= 0 || !fb_->valid()) return;
  if (stage_.options().mode == AaMode::Line) present_lines();
  else if (stage_.options().mode == AaMode::Analytic) stage_.resolve(fb_->back_color());
  else present_points();
}

void AaUnit::bypass() {
  while (true) {
    Work w = take();
    const bool end = w.kind == WorkKind::End;
    give(std::move(w));
    if (end) return;
  }
}

void AaUnit::run() {
  if (!stage_.active()) return bypass();
  while (true) {
    Work w = take();
    switch (w.kind) {
      case WorkKind::Setups: primitives(w); continue;
      case WorkKind::Clear: clear(w); continue;  // the AA buffers are the image: nothing for the ROP to clear
      case WorkKind::Present: present(); break;
      case WorkKind::Sync: case WorkKind::End: flush_caches(); break;
      case WorkKind::Resize: resize(w.width, w.height); break;
      default: break;
    }
    const bool end = w.kind == WorkKind::End;
    give(std::move(w));
    if (end) return;
  }
}

}  // namespace gfx
