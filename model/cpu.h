// The CPU: plays the trace through the GL front end (the driver) and hands
// the graphics hardware its work through memory: vertex data and indices
// copied into a vertex heap, and a command packet per clear, draw and
// present written into a command ring, all through the bus (master "cpu");
// then it rings the display processor's doorbell (the FIFO to it).
//
// Fidelity note: cpu.cycles_per_call per GL call and cpu.cycles_per_byte
// per byte copied; writes are posted. The copy is what a GL driver must do
// with client arrays (the program may change them after the call). The
// ring and heap are circular; the CPU waits when the ring is full (the
// doorbell FIFO) or when the heap space it needs still holds vertex data
// of a draw the vertex unit has not read yet. A packet holds a header
// (opcode, size, sequence) and, for a state change, the bytes of the
// render state; the decoded meaning travels with the doorbell item, so the
// display processor's fetch costs what the bytes cost.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "common/params.h"
#include "common/unit_base.h"
#include "diagnostics.h"
#include "frame_buffer.h"
#include "gl_frontend.h"
#include "memory.h"
#include "trace_io.h"

namespace gfx {

struct CpuStats {
  uint64_t calls = 0, packets = 0;
  uint64_t ring_bytes = 0, vertex_bytes = 0, index_bytes = 0, state_bytes = 0;
  uint64_t heap_waits = 0;
};

class CpuUnit : public TimedUnit, public PipelineSink {
 public:
  SC_HAS_PROCESS(CpuUnit);
  CpuUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const CpuParams& p,
          const MemoryParams& mp, BusPort& bus, Memory& memory, FrameBuffer& fb,
          std::unique_ptr<trace::TraceReader> reader, Diagnostics& diag, WorkFifo& out);

  // The vertex unit has read draw `sequence`'s data.
  void release_draw(uint64_t sequence);
  // The pipeline has done everything before the last Sync.
  void synced();

  const CpuStats& stats() const { return stats_; }
  const GlFrontEnd& front_end() const { return fe_; }
  const std::string& error() const { return error_; }
  // Called at each present with the CPU's time (frame accounting).
  std::function<void(uint64_t frame)> on_present;
  uint64_t frames() const { return frames_; }

  void resize(int width, int height) override;
  void clear(const ClearCommand& c) override;
  void draw(const DrawCommand& d) override;
  void present() override;

 private:
  void run();
  void send(Work w, uint32_t packet_bytes);
  uint64_t heap_alloc(uint64_t bytes, uint64_t sequence);
  void copy_to_heap(uint64_t addr, const uint8_t* src, uint64_t bytes);

  CpuParams p_;
  BusPort& bus_;
  int master_;
  Memory& memory_;
  FrameBuffer& fb_;
  std::unique_ptr<trace::TraceReader> reader_;
  Diagnostics& diag_;
  WorkFifo& out_;
  GlFrontEnd fe_;
  uint64_t ring_base_, ring_size_, ring_pos_ = 0;
  uint64_t heap_base_, heap_size_, heap_pos_ = 0;
  struct Live {
    uint64_t sequence, begin, end;  // heap offsets
  };
  std::deque<Live> live_;
  uint64_t released_ = 0;  // draws up to this sequence have been read
  sc_core::sc_event released_event_, synced_event_;
  bool sync_pending_ = false;
  uint64_t sequence_ = 0;
  const RenderState* last_state_ = nullptr;
  uint64_t frames_ = 0;
  CpuStats stats_;
  std::string error_;
};

}  // namespace gfx
