// The GL front end: evaluators (glMap1/2, glMapGrid, glEvalCoord,
// glEvalPoint, glEvalMesh, GL_AUTO_NORMAL) and the GL_SELECT and
// GL_FEEDBACK render modes.
#include <fmt/format.h>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;

void GlFrontEnd::eval_call(const Call& c) { unmodelled(c, std::string(trace::call_info(c.id).name)); }

bool GlFrontEnd::eval_enable(const Call& c, GLenum cap, bool on) {
  const bool map1 = cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4;
  const bool map2 = cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4;
  if (!map1 && !map2 && cap != GL_AUTO_NORMAL) return false;
  if (on) unmodelled(c, fmt::format("glEnable({})", enum_text(cap)));
  return true;
}

}  // namespace gfx
