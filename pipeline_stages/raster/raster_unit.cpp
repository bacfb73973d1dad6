#include "raster_unit.h"

namespace gfx {

double raster_cycles(const RasterParams& p, const RasterWork& w) {
  const auto d = [](uint64_t v) { return static_cast<double>(v); };
  const RasterStats& t = w.tiled;
  double c = d(t.tiles64) * p.cycles_per_tile + d(t.blocks16) * p.cycles_per_block16 + d(t.blocks4) * p.cycles_per_block;
  const EdgeEquationStats& ee = w.edge_equation;
  c += d(ee.triangles) * p.ee_cycles_per_triangle + d(ee.pixels_tested) * p.ee_cycles_per_pixel +
       d(ee.out.blocks) * p.cycles_per_block;
  const EdgeWalkStats& wk = w.edge_walk;
  c += d(wk.triangles) * p.walk_cycles_per_triangle + d(wk.rows) * p.walk_cycles_per_span +
       d(wk.span_pixels) * p.walk_cycles_per_span_pixel + d(wk.out.blocks) * p.cycles_per_block;
  const SmallTableStats& st = w.small_table;
  c += d(st.lookups) * (p.table_cycles_per_lookup + p.table_latency_cycles) +
       d(st.bytes_read) / p.table_bytes_per_cycle + d(st.fixup_blocks) * p.table_cycles_per_fixup +
       d(st.out.blocks) * p.cycles_per_block;
  const DdaStats& dda = w.dda;
  c += d(dda.lines) * p.dda_cycles_per_line + d(dda.pixels) * p.dda_cycles_per_pixel +
       d(dda.out.blocks) * p.cycles_per_block;
  return c;
}

RasterUnit::RasterUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const RasterParams& p,
                       const Grain& g)
    : PipelineUnit(name, clock, quantum), p_(p), grain_(g) {
  core_.configure(raster_options(p), fill_convention_from_name(p.fill_convention));
  SC_THREAD(run);
}

void RasterUnit::charge() {
  // The cost is monotone in the counters, so the difference is never negative.
  const double now = raster_cycles(p_, core_.work());
  work(now - charged_);
  charged_ = now;
}

void RasterUnit::run() {
  while (true) {
    Work w = take();
    // With antialiasing on, the AA unit tests coverage per sample itself
    // (aa/aa_unit.h): the set-up primitives pass through unrasterized.
    if (w.kind != WorkKind::Setups || p_.aa != "none") {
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
