#include "raster_unit.h"

namespace gfx {

RasterUnit::RasterUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
                       const Grain& g, RasterAlgorithm algorithm)
    : PipelineUnit(name, clock, quantum), p_(p), grain_(g) {
  core_.set_algorithm(algorithm);
  SC_THREAD(run);
}

void RasterUnit::charge() {
  const RasterStats& s = core_.stats();
  work(static_cast<double>(s.tiles64 - charged_.tiles64) * p_.cycles_per_tile +
       static_cast<double>(s.blocks16 - charged_.blocks16) * p_.cycles_per_block16 +
       static_cast<double>(s.blocks4 - charged_.blocks4) * p_.cycles_per_block);
  charged_ = s;
}

void RasterUnit::run() {
  while (true) {
    Work w = take();
    if (w.kind != WorkKind::Setups) {
      const bool end = w.kind == WorkKind::End;
      give(std::move(w));
      if (end) return;
      continue;
    }
    const size_t per_item = grain_.blocks_per_item();
    Work out;
    const auto fresh = [&] {
      out = Work{};
      out.kind = WorkKind::Blocks;
      out.state = w.state;
      out.setups = w.setups;
      out.blocks.reserve(per_item);
    };
    fresh();
    const auto& setups = *w.setups;
    for (uint32_t i = 0; i < setups.size(); ++i) {
      core_.rasterize(setups[i], [&](int x, int y, CoverageMask m) {
        BlockWork b;
        b.primitive = i;
        b.block.x = x;
        b.block.y = y;
        b.block.mask = m;
        out.blocks.push_back(b);
        if (out.blocks.size() >= per_item) {
          charge();
          give(std::move(out));
          fresh();
        }
      });
    }
    charge();
    if (!out.blocks.empty()) give(std::move(out));
  }
}

}  // namespace gfx
