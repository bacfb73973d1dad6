// The antialiasing unit. Until antialiasing modes exist (raster.aa), it is
// bypassed: blocks pass through with no cycles, as a disabled stage must.
#pragma once

#include "common/unit_base.h"

namespace gfx {

class AaUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(AaUnit);
  AaUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum) : PipelineUnit(name, clock, quantum) {
    SC_THREAD(run);
  }

 private:
  void run() {
    while (true) {
      Work w = take();
      const bool end = w.kind == WorkKind::End;
      give(std::move(w));
      if (end) return;
    }
  }
};

}  // namespace gfx
