// The GL front end: texture objects, images, parameters, environments,
// coordinate generation and multitexture.
#include <fmt/format.h>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;

void GlFrontEnd::texture_call(const Call& c) { unmodelled(c, std::string(trace::call_info(c.id).name)); }

bool GlFrontEnd::texture_enable(const Call& c, GLenum cap, bool on) {
  switch (cap) {
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D: case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      if (on) unmodelled(c, fmt::format("glEnable({})", enum_text(cap)));
      return true;
    default:
      return false;
  }
}

}  // namespace gfx
