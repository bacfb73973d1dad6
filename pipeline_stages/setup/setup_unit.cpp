#include "setup_unit.h"

#include "common/draw_rects.h"

namespace gfx {

SetupUnit::SetupUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const SetupParams& p,
                     FillConvention fill)
    : PipelineUnit(name, clock, quantum), p_(p) {
  stage_.core().set_fill_convention(fill);
  SC_THREAD(run);
}

void SetupUnit::run() {
  while (true) {
    Work w = take();
    if (w.kind != WorkKind::Windows) {
      if (w.kind == WorkKind::Resize) {
        width_ = w.width;
        height_ = w.height;
        bound_ = nullptr;
      }
      if (pass_on(std::move(w))) return;
      continue;
    }
    if (w.state.get() != bound_) {
      bound_ = w.state.get();
      stage_.bind(*w.state, triangle_rect(*w.state, width_, height_), scissor_rect(w.state->raster, width_, height_));
    }
    auto setups = std::make_shared<std::vector<SetupTriangle>>();
    setups->reserve(w.windows.size());
    SetupTriangle t;
    for (const WindowPrimitive& wp : w.windows) {
      if (!stage_.setup(wp, t)) {
        work(p_.cycles_per_rejected);
        continue;
      }
      work(wp.kind == PrimKind::Triangle ? p_.cycles_per_triangle
           : wp.kind == PrimKind::Line   ? p_.cycles_per_line
                                         : p_.cycles_per_point);
      setups->push_back(t);
    }
    if (setups->empty()) continue;
    Work out;
    out.kind = WorkKind::Setups;
    out.state = w.state;
    out.setups = std::move(setups);
    give(std::move(out));
  }
}

}  // namespace gfx
