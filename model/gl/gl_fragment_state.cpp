// The GL front end: per-fragment state beyond depth and basic blending:
// alpha test, stencil, logic op, separate blend functions and equations,
// fog, and the draw and read buffers.
#include <fmt/format.h>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;
using trace::CallId;

void GlFrontEnd::fragment_state_call(const Call& c) {
  unmodelled(c, std::string(trace::call_info(c.id).name));
}

bool GlFrontEnd::fragment_state_enable(const Call& c, GLenum cap, bool on) {
  switch (cap) {
    case GL_ALPHA_TEST:
      state_.blend.alpha_test_enabled = on;
      dirty_ = true;
      break;
    case GL_STENCIL_TEST: case GL_FOG: case GL_COLOR_LOGIC_OP: case GL_INDEX_LOGIC_OP: case GL_COLOR_SUM:
      break;
    default:
      return false;
  }
  if (on && cap != GL_INDEX_LOGIC_OP) unmodelled(c, fmt::format("glEnable({})", enum_text(cap)));
  return true;
}

}  // namespace gfx
