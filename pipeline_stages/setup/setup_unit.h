// The setup unit: edge functions and attribute planes of triangles, lines
// and points; culled and zero-area primitives end here.
// Cost: setup.cycles_per_triangle / _line / _point, or cycles_per_rejected.
#pragma once

#include "common/params.h"
#include "common/unit_base.h"
#include "setup/setup_stage.h"

namespace gfx {

class SetupUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(SetupUnit);
  SetupUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const SetupParams& p,
            FillConvention fill);
  SetupStage& stage() { return stage_; }

 private:
  void run();
  SetupParams p_;
  SetupStage stage_;
  int width_ = 0, height_ = 0;
  const RenderState* bound_ = nullptr;
};

}  // namespace gfx
