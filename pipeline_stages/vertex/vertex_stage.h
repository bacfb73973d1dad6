// The vertex stage of one draw: fetch, transform and lighting through a
// post-transform cache, then primitive assembly.
//
// Fidelity note: vertices of an indexed draw are shaded once each (a cache
// over the draw's whole index range, an idealised post-transform cache; the
// timing model counts what a finite cache would refetch). Quads are split
// on the diagonal llvmpipe would use (see assembly/primitive_assembly.h),
// which depends on whether any vertex of the draw needs clipping.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "clip/clip_core.h"
#include "common/commands.h"
#include "common/primitive.h"
#include "vertex/vertex_core.h"

namespace gfx {

struct VertexStats {
  uint64_t draws = 0;
  uint64_t vertices_in = 0;        // vertex positions in draws
  uint64_t vertices_shaded = 0;    // transformed and lit (after cache)
  uint64_t lights_evaluated = 0;   // vertex x light evaluations
};

struct AssemblyStats {
  uint64_t triangles = 0, lines = 0, points = 0;
};

class VertexStage {
 public:
  void bind(const RenderState& s) { core_.prepare(s); state_ = &s; }

  // Shades the draw's vertices; then assemble() yields its primitives.
  void shade(const DrawCommand& d);
  // Calls emit(const Primitive&, uint32_t last) for every primitive of the
  // last shaded draw; `last` is the highest draw position it uses.
  template <class Emit>
  void assemble_primitives(const DrawCommand& d, const ClipCore& clip, Emit&& emit);

  int active_lights() const { return core_.active_lights(); }
  uint32_t shaded_count() const { return static_cast<uint32_t>(shaded_.size()); }
  VertexStats& stats() { return stats_; }
  AssemblyStats& assembly_stats() { return astats_; }

 private:
  const ClipVertex& at(uint32_t pos) const { return shaded_[slot_of_position_[pos]]; }
  VertexCore core_;
  const RenderState* state_ = nullptr;
  std::vector<ClipVertex> shaded_;
  std::vector<uint32_t> slot_of_position_;
  std::vector<int32_t> slot_of_index_;
  VertexStats stats_;
  AssemblyStats astats_;
};

template <class Emit>
void VertexStage::assemble_primitives(const DrawCommand& d, const ClipCore& clip, Emit&& emit) {
  QuadSplit split = QuadSplit::BD;
  if (d.mode == GL_QUADS || d.mode == GL_QUAD_STRIP) {
    bool clipped = false;
    for (const ClipVertex& v : shaded_) clipped = clipped || clip.needs_clipping(v);
    const bool fast_quads = d.mode == GL_QUADS && state_->raster.shade_model == GL_SMOOTH && !d.indices;
    if (!clipped && (fast_quads || d.mode == GL_QUAD_STRIP)) split = QuadSplit::AC;
  }
  Primitive p;
  assemble(d.mode, d.count, split, [&](const AssembledPrim& a) {
    p.kind = a.kind;
    p.edge_mask = a.edge_mask;
    const int n = a.kind == PrimKind::Triangle ? 3 : a.kind == PrimKind::Line ? 2 : 1;
    for (int i = 0; i < n; ++i) p.v[i] = at(a.v[i]);
    const ClipVertex& prov = at(a.provoking);
    p.flat_front = prov.front_color;
    p.flat_back = prov.back_color;
    switch (a.kind) {
      case PrimKind::Triangle: ++astats_.triangles; break;
      case PrimKind::Line: ++astats_.lines; break;
      case PrimKind::Point: ++astats_.points; break;
    }
    emit(static_cast<const Primitive&>(p), std::max({a.v[0], a.v[1], a.v[2]}));
  });
}

}  // namespace gfx
