#include "vertex_stage.h"

namespace gfx {
namespace {

// Largest index range of one draw for which the post-transform cache is a
// flat table (4 bytes per index); beyond it every position is shaded.
constexpr uint32_t kMaxCachedRange = 1u << 24;

}  // namespace

void VertexStage::shade(const DrawCommand& d) {
  const uint32_t n = d.count;
  slot_of_position_.resize(n);
  shaded_.clear();
  ++stats_.draws;
  if (!d.indices) {
    shaded_.reserve(n);
    for (uint32_t p = 0; p < n; ++p) {
      shaded_.push_back(core_.process(fetch_vertex(*d.arrays, d.first + p)));
      slot_of_position_[p] = p;
    }
  } else if (d.max_index - d.min_index < kMaxCachedRange) {
    slot_of_index_.assign(d.max_index - d.min_index + 1, -1);
    for (uint32_t p = 0; p < n; ++p) {
      int32_t& slot = slot_of_index_[d.indices[p] - d.min_index];
      if (slot < 0) {
        slot = static_cast<int32_t>(shaded_.size());
        shaded_.push_back(core_.process(fetch_vertex(*d.arrays, d.indices[p])));
      }
      slot_of_position_[p] = static_cast<uint32_t>(slot);
    }
  } else {
    shaded_.reserve(n);
    for (uint32_t p = 0; p < n; ++p) {
      shaded_.push_back(core_.process(fetch_vertex(*d.arrays, d.indices[p])));
      slot_of_position_[p] = p;
    }
  }
  stats_.vertices_in += n;
  stats_.vertices_shaded += shaded_.size();
  stats_.lights_evaluated += static_cast<uint64_t>(shaded_.size()) * core_.active_lights();
}

}  // namespace gfx
