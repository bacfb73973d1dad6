// The clip stage of a primitive: clipping, viewport transform and snapping,
// fanning of clipped polygons, and glPolygonMode's outlines and vertices.
//
// Fidelity note: a filled triangle is clipped and fanned as Mesa's draw
// module does (clip_core.h). An unfilled one (GL_LINE / GL_POINT) is
// culled by the facing of its first fanned triangle and then drawn as its
// polygon edges (edge flags) or vertices, each clipped as a line or point;
// Mesa does unfilled polygons in its draw module with the float facing,
// which can differ for slivers; not measured against llvmpipe.
#pragma once

#include <cstdint>

#include "clip/clip_core.h"
#include "common/primitive.h"
#include "setup/setup_core.h"

namespace gfx {

class ClipStage {
 public:
  void bind(const RenderState& s, int surface_height, float guard_band) {
    state_ = &s;
    core_.set_viewport(s.viewport, surface_height, guard_band);
  }

  // Calls emit(const WindowPrimitive&) for every window-space primitive.
  template <class Emit>
  void process(const Primitive& p, Emit&& emit);

  ClipCore& core() { return core_; }
  const ClipCore& core() const { return core_; }

 private:
  template <class Emit>
  void triangle(const Primitive& p, Emit& emit);
  template <class Emit>
  void line(const ClipVertex& a, const ClipVertex& b, const Vec4& flat_front, Emit& emit);
  template <class Emit>
  void point(const ClipVertex& a, Emit& emit);
  bool unfilled_culled(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, bool& front) const;

  const RenderState* state_ = nullptr;
  ClipCore core_;
  WindowPrimitive out_;
};

inline bool ClipStage::unfilled_culled(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                                       bool& front) const {
  const int64_t area = (a.fx - b.fx) * (c.fy - a.fy) - (c.fx - a.fx) * (a.fy - b.fy);
  const RasterState& rs = state_->raster;
  front = (rs.front_face == GL_CCW) == (area > 0);
  return area == 0 || (rs.cull_enabled && (rs.cull_face == GL_FRONT_AND_BACK || (rs.cull_face == GL_FRONT) == front));
}

template <class Emit>
void ClipStage::process(const Primitive& p, Emit&& emit) {
  switch (p.kind) {
    case PrimKind::Triangle: return triangle(p, emit);
    case PrimKind::Line: return line(p.v[0], p.v[1], p.flat_front, emit);
    case PrimKind::Point: return point(p.v[0], emit);
  }
}

template <class Emit>
void ClipStage::triangle(const Primitive& p, Emit& emit) {
  ClipPolygon poly;
  const uint64_t cut_before = core_.stats().clipped;
  core_.clip_triangle(p.v[0], p.v[1], p.v[2], poly);
  if (poly.count < 3) return;
  const bool clipped = core_.stats().clipped != cut_before;
  WindowVertex w[ClipPolygon::kMax];
  for (int i = 0; i < poly.count; ++i) w[i] = core_.to_window(poly.v[i]);
  const RasterState& rs = state_->raster;
  if (rs.polygon_mode_front != GL_FILL || rs.polygon_mode_back != GL_FILL) {
    bool front;
    if (unfilled_culled(w[1], w[2], w[0], front)) return;
    const GLenum mode = front ? rs.polygon_mode_front : rs.polygon_mode_back;
    if (mode != GL_FILL) {
      for (int e = 0; e < 3; ++e) {
        if (mode == GL_POINT)
          point(p.v[e], emit);
        else if (p.edge_mask & (1u << e))
          line(p.v[e], p.v[(e + 1) % 3], p.flat_front, emit);
      }
      return;
    }
  }
  out_.kind = PrimKind::Triangle;
  out_.provoking.front_color = p.flat_front;
  out_.provoking.back_color = p.flat_back;
  if (!clipped) {  // an untouched triangle keeps its vertex order
    out_.v[0] = w[0];
    out_.v[1] = w[1];
    out_.v[2] = w[2];
    emit(static_cast<const WindowPrimitive&>(out_));
    return;
  }
  // Mesa's fan of a clipped polygon: (v[i-1], v[i], v[0]).
  for (int i = 2; i < poly.count; ++i) {
    out_.v[0] = w[i - 1];
    out_.v[1] = w[i];
    out_.v[2] = w[0];
    emit(static_cast<const WindowPrimitive&>(out_));
  }
}

template <class Emit>
void ClipStage::line(const ClipVertex& a, const ClipVertex& b, const Vec4& flat_front, Emit& emit) {
  ClipVertex oa, ob;
  if (!core_.clip_line(a, b, oa, ob)) return;
  out_.kind = PrimKind::Line;
  out_.v[0] = core_.to_window(oa);
  out_.v[1] = core_.to_window(ob);
  if (state_->raster.shade_model == GL_FLAT) out_.v[1].front_color = flat_front;
  emit(static_cast<const WindowPrimitive&>(out_));
}

template <class Emit>
void ClipStage::point(const ClipVertex& a, Emit& emit) {
  if (!core_.point_visible(a)) return;
  out_.kind = PrimKind::Point;
  out_.v[0] = core_.to_window(a);
  emit(static_cast<const WindowPrimitive&>(out_));
}

}  // namespace gfx
