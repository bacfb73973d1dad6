#include "rop_unit.h"

#include "common/draw_rects.h"

namespace gfx {

RopUnit::RopUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RopParams& p, BusPort& bus,
                 const FrameLayout& fb)
    : PipelineUnit(name, clock, quantum), p_(p), bus_(bus), master_(bus.master("color")), fb_(fb),
      cache_(static_cast<int>(p.tile_w), static_cast<int>(p.tile_h), static_cast<int>(p.cache_tiles)) {
  SC_THREAD(run);
}

void RopUnit::flush() {
  std::vector<MemAccess> writes;
  for (int64_t t : cache_.flush())
    writes.push_back(cache_.tile_access(t, fb_.back_addr(), fb_.pitch, 4, fb_.width, fb_.height));
  stall_until(bus_.write(master_, writes, local_time()));
  // Done means in memory: whoever reads the frame (the swap, the video
  // controller) must not see it before its last posted write has moved.
  stall_until(bus_.drain(master_, local_time()));
}

void RopUnit::blocks(const std::vector<Work>& group) {
  const auto& state = group.front().state;
  if (state.get() != bound_) {
    bound_ = state.get();
    core_.set_state(state->blend);
  }
  const ColorSurface color = fb_.back_color();
  const bool reads_dst = core_.reads_destination();
  const double cycles = state->blend.enabled ? p_.blend_cycles_per_block : p_.cycles_per_block;
  const auto tile = [&](int64_t t) { return cache_.tile_access(t, fb_.back_addr(), fb_.pitch, 4, fb_.width, fb_.height); };
  std::vector<const FragmentBlock*> pending;
  const size_t window = static_cast<size_t>(p_.prefetch_blocks);
  const sc_time arrived = local_time();
  const auto run_window = [&] {
    window_traffic(cache_, pending, true, reads_dst, tile, bus_, master_, *this, prefetch_issue_, arrived);
    work(cycles * static_cast<double>(pending.size()));
    for (const FragmentBlock* b : pending) core_.write(*b, color);
    pending.clear();
  };
  for (const Work& w : group)
    for (const BlockWork& bw : w.blocks) {
      pending.push_back(&bw.block);
      if (pending.size() >= window) run_window();
    }
  if (!pending.empty()) run_window();
}

void RopUnit::clear(const Work& w) {
  // Every glClear reaches the ROP, whichever buffers it names: the command
  // count lives here, the depth unit's clear_stats count only its pixels.
  if (fb_.back_color().valid()) ++clear_commands_;
  const auto& cm = w.clear.state->blend.color_mask;
  if (!(w.clear.mask & GL_COLOR_BUFFER_BIT) || !(cm[0] || cm[1] || cm[2] || cm[3])) return;
  ClearCommand c = w.clear;
  c.mask = GL_COLOR_BUFFER_BIT;
  clear_surfaces(c, fb_.back_color(), fb_.depth(), clear_stats_);
  const PixelRect r = scissor_rect(c.state->raster, fb_.width, fb_.height);
  if (r.empty()) return;
  cache_.invalidate();
  MemAccess a{fb_.back_addr() + static_cast<uint64_t>(r.y0) * fb_.pitch + static_cast<uint64_t>(r.x0) * 4,
              static_cast<uint32_t>((r.x1 - r.x0) * 4), static_cast<uint32_t>(r.y1 - r.y0), fb_.pitch};
  work(static_cast<double>(a.bytes()) / p_.clear_bytes_per_cycle);
  stall_until(bus_.write(master_, a, local_time()));
}

void RopUnit::run() {
  while (true) {
    Work w = take();
    switch (w.kind) {
      case WorkKind::Blocks: {
        const std::vector<Work> group = gather_blocks(std::move(w), static_cast<size_t>(p_.prefetch_blocks));
        blocks(group);
        break;
      }
      case WorkKind::Clear: clear(w); break;
      case WorkKind::Present:
        flush();
        cache_.invalidate();  // the back buffer changes at the swap
        if (on_present) on_present(w.frame, local_time());
        break;
      case WorkKind::Sync:
        flush();
        if (on_sync) on_sync(local_time());
        break;
      case WorkKind::Resize:
        cache_.invalidate();
        bound_ = nullptr;
        break;
      case WorkKind::End:
        flush();
        if (on_end) on_end(local_time());
        return;
      default: break;
    }
    sync_if_needed();
  }
}

}  // namespace gfx
