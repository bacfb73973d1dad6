// The fragment unit: colour of the fragments that passed early depth.
// Cost: covered fragments / fragment.fragments_per_cycle per block.
#pragma once

#include "common/params.h"
#include "common/unit_base.h"
#include "fragment/fragment_core.h"

namespace gfx {

class FragmentUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(FragmentUnit);
  FragmentUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const FragmentParams& p);
  FragmentCore& core() { return core_; }

 private:
  void run();
  FragmentParams p_;
  FragmentCore core_;
};

}  // namespace gfx
