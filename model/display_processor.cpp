#include "display_processor.h"

namespace gfx {

DisplayProcessor::DisplayProcessor(sc_core::sc_module_name name, const Clock& clock, sc_time quantum,
                                   const DpParams& p, BusPort& bus, FrameBuffer& fb)
    : PipelineUnit(name, clock, quantum), p_(p), bus_(bus), master_(bus.master("cmd_fetch")), fb_(fb) {
  SC_THREAD(run);
}

void DisplayProcessor::run() {
  while (true) {
    Work w = take();
    stall_until(bus_.read(master_, MemAccess{w.ring_addr, w.packet_bytes, 1, 0}, local_time()));
    work(p_.cycles_per_packet + p_.cycles_per_byte * w.packet_bytes);
    const WorkKind kind = w.kind;
    const uint64_t frame = w.frame;
    give(std::move(w));
    if (kind == WorkKind::End) return;
    if (kind == WorkKind::Present) {
      fb_.wait_swapped(frame);
      stall_until(sc_core::sc_time_stamp());  // blocked by the display
    }
  }
}

}  // namespace gfx
