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

VertexUnit::InFlight VertexUnit::issue_batch(const DrawWork& d, uint32_t from, uint32_t to, sc_time at) {
  const DrawCommand& c = d.cmd;
  InFlight f;
  f.to = to;
  for (uint32_t p = from; p < to; ++p) {
    const uint32_t index = c.indices ? c.indices[p] : c.first + p;
    if (std::find(cache_tags_.begin(), cache_tags_.begin() + cache_fill_, index) != cache_tags_.begin() + cache_fill_) {
      ++ustats_.cache_hits;
      continue;
    }
    ++f.misses;
    ++ustats_.cache_misses;
    if (!cache_tags_.empty()) {
      cache_tags_[cache_next_] = index;
      cache_next_ = (cache_next_ + 1) % cache_tags_.size();
      cache_fill_ = std::min(cache_fill_ + 1, cache_tags_.size());
    }
  }
  if (c.indices) {
    const MemAccess ia{d.index_addr + static_cast<uint64_t>(from) * c.index_bytes, (to - from) * c.index_bytes, 1, 0};
    f.reads.push_back(bus_.read_async(master_, {ia}, at));
  }
  if (f.misses > 0) {
    // The missing vertices' bytes, one read per stream, from the first one.
    const uint32_t first_index = c.indices ? c.indices[from] : c.first + from;
    for (const DrawWork::Stream& s : d.streams) {
      const MemAccess a{s.addr + static_cast<uint64_t>(first_index) * s.stride, f.misses * s.element_bytes, 1, 0};
      ustats_.fetched_bytes += a.bytes();
      f.reads.push_back(bus_.read_async(master_, {a}, at));
    }
  }
  return f;
}

void VertexUnit::fetch_batch(const DrawWork& d, uint32_t from, uint32_t to) {
  InFlight cur = next_.to == to ? std::move(next_) : issue_batch(d, from, to, local_time());
  next_ = InFlight{};
  stall_until(BusPort::complete(cur.reads, local_time()));
  // Double buffering: the next batch's reads go out as this one's shading
  // starts, so their latency hides behind it.
  const uint32_t batch = static_cast<uint32_t>(p_.batch_vertices);
  if (to < d.cmd.count) next_ = issue_batch(d, to, std::min(d.cmd.count, to + batch), local_time());
  work(cur.misses * (p_.cycles_per_vertex + p_.cycles_per_light * stage_.active_lights()));
}

void VertexUnit::draw(const Work& w) {
  const DenormalsAreZero daz;
  const DrawWork& d = *w.draw;
  stage_.bind(*w.state);
  outcodes_.set_viewport(w.state->viewport, 1, guard_band_);
  stage_.shade(d.cmd);
  cache_tags_.assign(static_cast<size_t>(p_.cache_entries), 0);
  cache_next_ = cache_fill_ = 0;
  next_ = InFlight{};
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
  for (uint32_t to; fetched_to < d.cmd.count; fetched_to = to) {  // positions no primitive used
    to = std::min(d.cmd.count, fetched_to + batch);
    fetch_batch(d, fetched_to, to);
  }
  if (!out.primitives.empty()) give(std::move(out));
}

}  // namespace gfx
