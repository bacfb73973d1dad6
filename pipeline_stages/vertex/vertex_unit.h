// The vertex unit: fetches a draw's indices and vertex data over the bus
// (master "vertex_fetch"), transforms and lights vertices, assembles
// primitives and sends them on in batches.
//
// Fidelity note: the functional stage shades each distinct vertex of a draw
// once; the cost model runs the index stream through a post-transform cache
// of `vertex.cache_entries` with FIFO replacement (as classic GPUs), and
// every miss costs a fetch of the vertex's bytes and cycles_per_vertex +
// lights * cycles_per_light. Fetches are issued per batch of
// `vertex.batch_vertices` positions, as one read of the batch's missing
// vertices' bytes (the same at both fidelities: it is the hardware's fetch
// grain, not the model's), double-buffered: a batch's reads go out as the
// previous batch's shading starts (BusPort::read_async).
#pragma once

#include <deque>
#include <functional>
#include <unordered_set>

#include "clip/clip_core.h"
#include "common/params.h"
#include "common/unit_base.h"
#include "vertex/vertex_stage.h"

namespace gfx {

struct VertexUnitStats {
  uint64_t cache_hits = 0, cache_misses = 0;
  uint64_t fetched_bytes = 0;
};

class VertexUnit : public PipelineUnit {
 public:
  SC_HAS_PROCESS(VertexUnit);
  VertexUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const VertexParams& p,
             const Grain& grain, BusPort& bus, float guard_band);

  VertexStage& stage() { return stage_; }
  const VertexUnitStats& unit_stats() const { return ustats_; }
  // Called after each draw's vertex data has been read (its heap bytes may be reused).
  std::function<void(uint64_t sequence)> on_draw_consumed;

 private:
  void run();
  void draw(const Work& w);
  // A batch's reads in flight and the vertices it must shade.
  struct InFlight {
    uint32_t to = 0, misses = 0;
    std::vector<std::shared_ptr<BusPort::PendingRead>> reads;
  };
  // Runs positions [from, to) through the post-transform cache and issues
  // the reads of its index and missing vertices at `at`.
  InFlight issue_batch(const DrawWork& d, uint32_t from, uint32_t to, sc_time at);
  // Charges fetch and shading of positions [from, to) of the draw (batches
  // in order), issuing the next batch's reads as this one's shading starts.
  void fetch_batch(const DrawWork& d, uint32_t from, uint32_t to);

  VertexParams p_;
  Grain grain_;
  BusPort& bus_;
  int master_;
  float guard_band_;
  VertexStage stage_;
  ClipCore outcodes_;  // only for the quad-split decision
  // Post-transform cache tags, FIFO replacement: a ring of indices.
  std::vector<uint32_t> cache_tags_;
  size_t cache_next_ = 0, cache_fill_ = 0;
  InFlight next_;  // the next batch's reads (to == 0: none)
  VertexUnitStats ustats_;
};

}  // namespace gfx
