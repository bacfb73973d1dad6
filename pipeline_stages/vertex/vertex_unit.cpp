#include "vertex_unit.h"

#include <algorithm>

#include "common/fp_env.h"

namespace gfx {

VertexUnit::VertexUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const VertexParams& p,
                       const Grain& grain, BusPort& bus, float guard_band)
    : PipelineUnit(name, clock, quantum), p_(p), grain_(grain), bus_(bus), master_(bus.master("vertex_fetch")),
      guard_band_(guard_band) {
  SC_THREAD(run);
}

void VertexUnit::run() {
  while (true) {
    Work w = take();
    if (w.kind != WorkKind::Draw) {
      if (pass_on(std::move(w))) return;
      continue;
    }
    draw(w);
    if (on_draw_consumed) on_draw_consumed(w.draw->sequence);
  }
}

void VertexUnit::fetch_batch(const DrawWork& d, uint32_t from, uint32_t to) {
  const DrawCommand& c = d.cmd;
  uint32_t misses = 0;
  for (uint32_t p = from; p < to; ++p) {
    const uint32_t index = c.indices ? c.indices[p] : c.first + p;
    if (std::find(cache_tags_.begin(), cache_tags_.begin() + cache_fill_, index) != cache_tags_.begin() + cache_fill_) {
      ++ustats_.cache_hits;
      continue;
    }
    ++misses;
    ++ustats_.cache_misses;
    if (!cache_tags_.empty()) {
      cache_tags_[cache_next_] = index;
      cache_next_ = (cache_next_ + 1) % cache_tags_.size();
      cache_fill_ = std::min(cache_fill_ + 1, cache_tags_.size());
    }
  }
  // Double-buffered fetch: this batch's reads went out when the previous
  // batch's shading started (or at the draw's start), so their latency hides
  // behind that work; the unit stalls only for what is left of it.
  const sc_time issue = std::max(fetch_issue_, sc_core::sc_time_stamp());
  sc_time ready = issue;
  if (c.indices) {
    const MemAccess ia{d.index_addr + static_cast<uint64_t>(from) * c.index_bytes, (to - from) * c.index_bytes, 1, 0};
    ready = std::max(ready, bus_.read(master_, ia, issue));
  }
  if (misses > 0) {
    // The missing vertices' bytes, one read per stream, from the first one.
    const uint32_t first_index = c.indices ? c.indices[from] : c.first + from;
    for (const DrawWork::Stream& s : d.streams) {
      const MemAccess a{s.addr + static_cast<uint64_t>(first_index) * s.stride, misses * s.element_bytes, 1, 0};
      ustats_.fetched_bytes += a.bytes();
      ready = std::max(ready, bus_.read(master_, a, issue));
    }
  }
  stall_until(ready);
  fetch_issue_ = local_time();
  work(misses * (p_.cycles_per_vertex + p_.cycles_per_light * stage_.active_lights()));
}

void VertexUnit::draw(const Work& w) {
  const DenormalsAreZero daz;
  const DrawWork& d = *w.draw;
  stage_.bind(*w.state);
  outcodes_.set_viewport(w.state->viewport, 1, guard_band_);
  stage_.shade(d.cmd);
  cache_tags_.assign(static_cast<size_t>(p_.cache_entries), 0);
  cache_next_ = cache_fill_ = 0;
  fetch_issue_ = local_time();
  const uint32_t batch = static_cast<uint32_t>(p_.batch_vertices);
  const size_t per_item = grain_.primitives_per_item();
  uint32_t fetched_to = 0;
  Work out;
  const auto fresh = [&] {
    out = Work{};
    out.kind = WorkKind::Primitives;
    out.state = w.state;
  };
  fresh();
  // Positions are fetched in order; a primitive goes out once its last
  // vertex has been shaded.
  stage_.assemble_primitives(d.cmd, outcodes_, [&](const Primitive& prim, uint32_t last) {
    while (fetched_to <= last) {
      const uint32_t to = std::min(d.cmd.count, fetched_to + batch);
      fetch_batch(d, fetched_to, to);
      fetched_to = to;
    }
    out.primitives.push_back(prim);
    if (out.primitives.size() >= per_item) {
      give(std::move(out));
      fresh();
    }
  });
  if (fetched_to < d.cmd.count) fetch_batch(d, fetched_to, d.cmd.count);
  if (!out.primitives.empty()) give(std::move(out));
}

}  // namespace gfx
