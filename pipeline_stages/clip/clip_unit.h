// The clip unit: clips primitives, maps them to the window and snaps them.
// Cost: clip.cycles_per_primitive each, plus clip.cycles_per_clipped for a
// primitive that is actually cut (the rare case a guard band makes rarer).
#pragma once

#include "clip/clip_stage.h"
#include "common/params.h"
#include "common/unit_base.h"

namespace gfx {

class ClipUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(ClipUnit);
  ClipUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const ClipParams& p, const Grain& g);
  ClipStage& stage() { return stage_; }

 private:
  void run();
  ClipParams p_;
  Grain grain_;
  ClipStage stage_;
  int height_ = 0;
  const RenderState* bound_ = nullptr;
};

}  // namespace gfx
