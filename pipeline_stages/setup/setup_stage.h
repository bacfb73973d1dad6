// The setup stage of a window-space primitive: triangle, line or point
// setup with the draw rectangles of the current state.
#pragma once

#include "common/primitive.h"
#include "setup/setup_core.h"

namespace gfx {

class SetupStage {
 public:
  // draw_rect: viewport, scissor and surface (triangles); wide_rect:
  // scissor and surface (wide lines and points may leave the viewport).
  void bind(const RenderState& s, const PixelRect& draw_rect, const PixelRect& wide_rect) {
    state_ = &s;
    core_.set_state(s, draw_rect);
    draw_rect_ = draw_rect;
    wide_rect_ = wide_rect;
  }
  bool setup(const WindowPrimitive& p, SetupTriangle& out) {
    switch (p.kind) {
      case PrimKind::Triangle: return core_.setup(p.v[0], p.v[1], p.v[2], p.provoking, out);
      case PrimKind::Line: return core_.setup_line(p.v[0], p.v[1], state_->raster.line_width, wide_rect_, out);
      default: return core_.setup_point(p.v[0], state_->raster.point_size, wide_rect_, out);
    }
  }
  SetupCore& core() { return core_; }

 private:
  const RenderState* state_ = nullptr;
  SetupCore core_;
  PixelRect draw_rect_, wide_rect_;
};

}  // namespace gfx
