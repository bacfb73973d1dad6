// The GL front end: rasterization state beyond culling and polygon modes:
// line and polygon stipple, polygon offset, smooth points, lines and
// polygons, point parameters and sprites, user clip planes.
#include <fmt/format.h>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;
using trace::CallId;

void GlFrontEnd::raster_state_call(const Call& c) {
  // glPolygonOffset changes nothing until GL_POLYGON_OFFSET_* is enabled,
  // which is reported.
  if (c.id == CallId::glPolygonOffset) return;
  unmodelled(c, std::string(trace::call_info(c.id).name));
}

bool GlFrontEnd::raster_state_enable(const Call& c, GLenum cap, bool on) {
  switch (cap) {
    case GL_LINE_STIPPLE: case GL_POLYGON_STIPPLE: case GL_POINT_SMOOTH: case GL_LINE_SMOOTH:
    case GL_POLYGON_SMOOTH: case GL_POLYGON_OFFSET_FILL: case GL_POLYGON_OFFSET_LINE:
    case GL_POLYGON_OFFSET_POINT: case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2:
    case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5: case GL_POINT_SPRITE:
      if (on) unmodelled(c, fmt::format("glEnable({})", enum_text(cap)));
      return true;
    default:
      return false;
  }
}

}  // namespace gfx
