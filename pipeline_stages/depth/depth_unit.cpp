#include "depth_unit.h"

#include <algorithm>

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
  stall_until(bus_.write(master_, cache_.tile_access(tile, fb_.depth_addr, fb_.pitch, 4, fb_.width, fb_.height), local_time()));
}

void DepthUnit::flush() {
  for (int64_t t : cache_.flush()) write_back(t);
  // A frame's depth traffic belongs to that frame: it has moved before the
  // frame's end passes on.
  stall_until(bus_.drain(master_, local_time()));
}

void DepthUnit::blocks(std::vector<Work>& group) {
  const RenderState& state = *group.front().state;
  if (!state.depth.test_enabled) return;  // bypassed: costs nothing
  const DenormalsAreZero daz;
  core_.set_state(state.depth);
  const DepthSurface z = fb_.depth();
  const auto tile = [&](int64_t t) { return cache_.tile_access(t, fb_.depth_addr, fb_.pitch, 4, fb_.width, fb_.height); };
  const size_t window = static_cast<size_t>(p_.prefetch_blocks);
  const sc_time arrived = local_time();
  // Blocks in order across the group, `window` at a time: their misses as
  // one request, then the tests.
  std::vector<BlockWork*> pending;
  std::vector<const FragmentBlock*> blocks;
  std::vector<const std::vector<SetupTriangle>*> setups;
  const auto run_window = [&] {
    window_traffic(cache_, blocks, state.depth.write_mask, true, tile, bus_, master_, *this, prefetch_issue_, arrived);
    work(p_.cycles_per_block * static_cast<double>(pending.size()));
    for (size_t k = 0; k < pending.size(); ++k) {
      fragment_.compute_depth((*setups[k])[pending[k]->primitive], pending[k]->block);
      core_.test(pending[k]->block, z);
    }
    pending.clear();
    blocks.clear();
    setups.clear();
  };
  for (Work& w : group)
    for (BlockWork& bw : w.blocks) {
      pending.push_back(&bw);
      blocks.push_back(&bw.block);
      setups.push_back(w.setups.get());
      if (pending.size() >= window) run_window();
    }
  if (!pending.empty()) run_window();
  // Fully hidden blocks go no further.
  for (Work& w : group)
    w.blocks.erase(std::remove_if(w.blocks.begin(), w.blocks.end(), [](const BlockWork& b) { return b.block.mask == 0; }),
                   w.blocks.end());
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
  stall_until(bus_.write(master_, a, local_time()));
}

void DepthUnit::run() {
  while (true) {
    Work w = take();
    switch (w.kind) {
      case WorkKind::Blocks: {
        std::vector<Work> group = gather_blocks(std::move(w), static_cast<size_t>(p_.prefetch_blocks));
        blocks(group);
        for (Work& g : group)
          if (!g.blocks.empty()) give(std::move(g));
        continue;
      }
      case WorkKind::Clear: clear(w); break;
      case WorkKind::Present: case WorkKind::Sync: case WorkKind::End: flush(); break;
      case WorkKind::Resize: cache_.invalidate(); break;
      default: break;
    }
    if (pass_on(std::move(w))) return;
  }
}

}  // namespace gfx
