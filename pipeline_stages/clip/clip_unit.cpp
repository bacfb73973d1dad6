#include "clip_unit.h"

#include "common/fp_env.h"

namespace gfx {

ClipUnit::ClipUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const ClipParams& p,
                   const Grain& g)
    : PipelineUnit(name, clock, quantum), p_(p), grain_(g) {
  SC_THREAD(run);
}

void ClipUnit::run() {
  while (true) {
    Work w = take();
    if (w.kind != WorkKind::Primitives) {
      if (w.kind == WorkKind::Resize) {
        height_ = w.height;
        bound_ = nullptr;
      }
      if (pass_on(std::move(w))) return;
      continue;
    }
    const DenormalsAreZero daz;
    if (w.state.get() != bound_) {
      bound_ = w.state.get();
      stage_.bind(*w.state, height_, static_cast<float>(p_.guard_band));
    }
    Work out;
    out.kind = WorkKind::Windows;
    out.state = w.state;
    const size_t per_item = grain_.primitives_per_item();
    for (const Primitive& prim : w.primitives) {
      const uint64_t clipped = stage_.core().stats().clipped;
      stage_.process(prim, [&](const WindowPrimitive& wp) { out.windows.push_back(wp); });
      work(p_.cycles_per_primitive + (stage_.core().stats().clipped != clipped ? p_.cycles_per_clipped : 0));
      if (out.windows.size() >= per_item) {
        give(std::move(out));
        out = Work{};
        out.kind = WorkKind::Windows;
        out.state = w.state;
      }
    }
    if (!out.windows.empty()) give(std::move(out));
  }
}

}  // namespace gfx
