// What every pipeline unit shares: its input and output FIFOs, the state it
// is bound to, and a batcher that cuts its output into items of the
// fidelity's grain.
#pragma once

#include <memory>
#include <string>

#include "common/timing.h"
#include "common/work.h"

namespace gfx {

using WorkFifo = TimedFifo<Work>;

// Grain of the timing model: approx batches work, detailed sends it one by one.
struct Grain {
  bool detailed = false;
  size_t primitives = 64;  // per item at approx
  size_t blocks = 64;
  size_t primitives_per_item() const { return detailed ? 1 : primitives; }
  size_t blocks_per_item() const { return detailed ? 1 : blocks; }
};

class PipelineUnit : public TimedUnit {
 public:
  PipelineUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum)
      : TimedUnit(name, clock, quantum) {}
  void connect(WorkFifo* in, WorkFifo* out) {
    in_ = in;
    out_ = out;
  }

 protected:
  Work take() {
    Work w = in_->get(*this);
    count_item();
    return w;
  }
  void give(Work w) {
    out_->put(*this, std::move(w));
    sync_if_needed();
  }
  // Passes an item on; true when it was the End of the stream.
  bool pass_on(Work w) {
    const bool end = w.kind == WorkKind::End;
    give(std::move(w));
    return end;
  }
  // `first` and the block batches already waiting behind it, up to
  // `max_blocks` blocks: what a unit that reads ahead has in its queue.
  std::vector<Work> gather_blocks(Work first, size_t max_blocks) {
    std::vector<Work> group;
    size_t blocks = first.blocks.size();
    group.push_back(std::move(first));
    while (blocks < max_blocks) {
      const Work* next = in_->peek();
      if (!next || next->kind != WorkKind::Blocks || next->state != group.back().state) break;
      blocks += next->blocks.size();
      group.push_back(take());
    }
    return group;
  }
  WorkFifo* in_ = nullptr;
  WorkFifo* out_ = nullptr;
};

}  // namespace gfx
