#include "depth_unit.h"

#include "common/draw_rects.h"
#include "common/fp_env.h"

namespace gfx {

DepthUnit::DepthUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const DepthParams& p,
                     double clear_bytes_per_cycle, BusPort& bus, const FrameLayout& fb)
    : PipelineUnit(name, clock, quantum), p_(p), clear_rate_(clear_bytes_per_cycle), bus_(bus),
      master_(bus.master("depth")), fb_(fb),
      cache_(static_cast<int>(p.tile_w), static_cast<int>(p.tile_h), static_cast<int>(p.cache_tiles)) {
  SC_THREAD(run);
}

void DepthUnit::write_back(int64_t tile) {
  bus_.write(master_, cache_.tile_access(tile, fb_.depth_addr, fb_.pitch, 4, fb_.width, fb_.height), local_time());
}

void DepthUnit::flush() {
  for (int64_t t : cache_.flush()) write_back(t);
}

void DepthUnit::blocks(Work& w) {
  if (!w.state->depth.test_enabled) return;  // bypassed: costs nothing
  const DenormalsAreZero daz;
  core_.set_state(w.state->depth);
  const DepthSurface z = fb_.depth();
  const auto& setups = *w.setups;
  size_t kept = 0;
  for (BlockWork& bw : w.blocks) {
    FragmentBlock& b = bw.block;
    const TileCache::Access a = cache_.access(b.x, b.y, w.state->depth.write_mask);
    if (!a.hit) {
      if (a.evict_dirty) write_back(a.evicted_tile);
      const MemAccess tile = cache_.tile_access(cache_.tile_of(b.x, b.y), fb_.depth_addr, fb_.pitch, 4, fb_.width, fb_.height);
      stall_until(bus_.read(master_, tile, local_time()));
    }
    fragment_.compute_depth(setups[bw.primitive], b);
    core_.test(b, z);
    work(p_.cycles_per_block);
    if (b.mask != 0) w.blocks[kept++] = bw;
  }
  w.blocks.resize(kept);
}

void DepthUnit::clear(const Work& w) {
  if (!(w.clear.mask & GL_DEPTH_BUFFER_BIT) || !w.clear.state->depth.write_mask) return;
  ClearCommand c = w.clear;
  c.mask = GL_DEPTH_BUFFER_BIT;
  clear_surfaces(c, fb_.back_color(), fb_.depth(), clear_stats_);
  const PixelRect r = scissor_rect(c.state->raster, fb_.width, fb_.height);
  if (r.empty()) return;
  cache_.invalidate();
  MemAccess a{fb_.depth_addr + static_cast<uint64_t>(r.y0) * fb_.pitch + static_cast<uint64_t>(r.x0) * 4,
              static_cast<uint32_t>((r.x1 - r.x0) * 4), static_cast<uint32_t>(r.y1 - r.y0), fb_.pitch};
  work(static_cast<double>(a.bytes()) / clear_rate_);
  bus_.write(master_, a, local_time());
}

void DepthUnit::run() {
  while (true) {
    Work w = take();
    switch (w.kind) {
      case WorkKind::Blocks:
        blocks(w);
        if (w.blocks.empty()) continue;
        break;
      case WorkKind::Clear: clear(w); break;
      case WorkKind::Present: case WorkKind::Sync: case WorkKind::End: flush(); break;
      case WorkKind::Resize: cache_.invalidate(); break;
      default: break;
    }
    const bool end = w.kind == WorkKind::End;
    give(std::move(w));
    if (end) return;
  }
}

}  // namespace gfx
