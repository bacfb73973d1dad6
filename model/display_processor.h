// The display processor (command processor): takes the doorbell, fetches
// each packet from the command ring through the bus (master "cmd_fetch"),
// decodes it (dp.cycles_per_packet + dp.cycles_per_byte) and drives the
// pipeline. After a present it waits until the frame buffer has swapped
// that frame to the front: with double buffering the next frame has nowhere
// to go before (the pipeline drains at every frame: a bubble that shows in
// the per-frame cycles, as on real double-buffered hardware).
#pragma once

#include "common/params.h"
#include "common/unit_base.h"
#include "frame_buffer.h"

namespace gfx {

class DisplayProcessor : public PipelineUnit {
 public:
  SC_HAS_PROCESS(DisplayProcessor);
  DisplayProcessor(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const DpParams& p,
                   BusPort& bus, FrameBuffer& fb);

 private:
  void run();
  DpParams p_;
  BusPort& bus_;
  int master_;
  FrameBuffer& fb_;
};

}  // namespace gfx
