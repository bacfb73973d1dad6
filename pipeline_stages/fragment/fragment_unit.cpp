#include "fragment_unit.h"

#include "common/fp_env.h"

namespace gfx {

FragmentUnit::FragmentUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const FragmentParams& p)
    : PipelineUnit(name, clock, quantum), p_(p) {
  SC_THREAD(run);
}

void FragmentUnit::run() {
  while (true) {
    Work w = take();
    if (w.kind == WorkKind::Blocks) {
      const DenormalsAreZero daz;
      const auto& setups = *w.setups;
      uint64_t fragments = 0;
      for (BlockWork& bw : w.blocks) {
        core_.shade(setups[bw.primitive], bw.block);
        fragments += popcount16(bw.block.mask);
      }
      work(static_cast<double>(fragments) / p_.fragments_per_cycle);
    }
    if (pass_on(std::move(w))) return;
  }
}

}  // namespace gfx
