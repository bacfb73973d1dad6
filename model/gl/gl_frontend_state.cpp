// The GL front end: enables and fixed-function state calls.
#include <fmt/format.h>

#include <algorithm>

#include "clip/clip_core.h"
#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;
using trace::CallId;

namespace {

bool is_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool is_blend_factor(GLenum f, bool is_src) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA: case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR:
      return true;
    case GL_SRC_ALPHA_SATURATE: return is_src;
    default: return false;
  }
}

bool is_face(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
double clamp01d(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }

}  // namespace

void GlFrontEnd::enable(const Call& c, GLenum cap, bool on) {
  RenderState& s = state_;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    s.lighting.lights[cap - GL_LIGHT0].enabled = on;
  } else {
    switch (cap) {
      case GL_LIGHTING: s.lighting.enabled = on; break;
      case GL_DEPTH_TEST: s.depth.test_enabled = on; break;
      case GL_CULL_FACE: s.raster.cull_enabled = on; break;
      case GL_BLEND: s.blend.enabled = on; break;
      case GL_NORMALIZE: s.transform.normalize = on; break;
      case GL_RESCALE_NORMAL: s.transform.rescale_normal = on; break;
      case GL_SCISSOR_TEST: s.raster.scissor_enabled = on; break;
      case GL_COLOR_MATERIAL:
        s.lighting.color_material = on;
        if (on) track_color_material();
        break;
      case GL_DITHER:  // llvmpipe does not dither RGBA8; neither do we
      case GL_MULTISAMPLE:
        return;
      // No effect without multisampling, which glretrace's and OSMesa's
      // visuals do not have.
      case GL_SAMPLE_ALPHA_TO_COVERAGE: case GL_SAMPLE_ALPHA_TO_ONE: case GL_SAMPLE_COVERAGE:
        return;
      default:
        if (fragment_state_enable(c, cap, on) || raster_state_enable(c, cap, on) || eval_enable(c, cap, on) ||
            texture_enable(c, cap, on))
          return;
        return gl_error(c, "GL_INVALID_ENUM", enum_text(cap));
    }
  }
  dirty_ = true;
}

void GlFrontEnd::state_call(const Call& c) {
  RenderState& s = state_;
  const auto e = [&](int k) { return c[k].as_enum(); };
  switch (c.id) {
    case CallId::glViewport: {
      const int64_t w = c[2].as_int(), h = c[3].as_int();
      if (w < 0 || h < 0) return gl_error(c, "GL_INVALID_VALUE", "negative size");
      s.viewport.x = static_cast<int>(std::clamp<int64_t>(c[0].as_int(), -2 * kMaxViewportSize, 2 * kMaxViewportSize));
      s.viewport.y = static_cast<int>(std::clamp<int64_t>(c[1].as_int(), -2 * kMaxViewportSize, 2 * kMaxViewportSize));
      s.viewport.width = static_cast<int>(std::min<int64_t>(w, kMaxViewportSize));
      s.viewport.height = static_cast<int>(std::min<int64_t>(h, kMaxViewportSize));
      break;
    }
    case CallId::glDepthRange:
      s.viewport.near_val = clamp01d(c[0].as_double());
      s.viewport.far_val = clamp01d(c[1].as_double());
      break;
    case CallId::glScissor: {
      const int64_t w = c[2].as_int(), h = c[3].as_int();
      if (w < 0 || h < 0) return gl_error(c, "GL_INVALID_VALUE", "negative size");
      const auto lim = [](int64_t v) { return static_cast<int>(std::clamp<int64_t>(v, -(1 << 24), 1 << 24)); };
      s.raster.scissor_x = lim(c[0].as_int());
      s.raster.scissor_y = lim(c[1].as_int());
      s.raster.scissor_w = lim(w);
      s.raster.scissor_h = lim(h);
      break;
    }
    case CallId::glShadeModel:
      if (e(0) != GL_FLAT && e(0) != GL_SMOOTH) return gl_error(c, "GL_INVALID_ENUM", enum_text(e(0)));
      s.raster.shade_model = e(0);
      break;
    case CallId::glDepthFunc:
      if (!is_compare_func(e(0))) return gl_error(c, "GL_INVALID_ENUM", enum_text(e(0)));
      s.depth.func = e(0);
      break;
    case CallId::glDepthMask: s.depth.write_mask = c[0].u != 0; break;
    case CallId::glClearDepth: clear_depth_ = clamp01d(c[0].as_double()); return;
    case CallId::glClearColor:
      clear_color_ = {clamp01(c[0].as_float()), clamp01(c[1].as_float()), clamp01(c[2].as_float()),
                      clamp01(c[3].as_float())};
      return;
    case CallId::glCullFace:
      if (!is_face(e(0))) return gl_error(c, "GL_INVALID_ENUM", enum_text(e(0)));
      s.raster.cull_face = e(0);
      break;
    case CallId::glFrontFace:
      if (e(0) != GL_CW && e(0) != GL_CCW) return gl_error(c, "GL_INVALID_ENUM", enum_text(e(0)));
      s.raster.front_face = e(0);
      break;
    case CallId::glPolygonMode: {
      const GLenum face = e(0), mode = e(1);
      if (!is_face(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
        return gl_error(c, "GL_INVALID_ENUM");
      if (face != GL_BACK) s.raster.polygon_mode_front = mode;
      if (face != GL_FRONT) s.raster.polygon_mode_back = mode;
      break;
    }
    case CallId::glBlendFunc:
      if (!is_blend_factor(e(0), true) || !is_blend_factor(e(1), false))
        return gl_error(c, "GL_INVALID_ENUM");
      s.blend.src = e(0);
      s.blend.dst = e(1);
      break;
    case CallId::glBlendEquation: {
      const GLenum q = e(0);
      if (q != GL_FUNC_ADD && q != GL_FUNC_SUBTRACT && q != GL_FUNC_REVERSE_SUBTRACT && q != GL_MIN &&
          q != GL_MAX)
        return gl_error(c, "GL_INVALID_ENUM", enum_text(q));
      s.blend.equation = q;
      break;
    }
    case CallId::glBlendColor:
      s.blend.constant = {clamp01(c[0].as_float()), clamp01(c[1].as_float()), clamp01(c[2].as_float()),
                          clamp01(c[3].as_float())};
      break;
    case CallId::glAlphaFunc:
      if (!is_compare_func(e(0))) return gl_error(c, "GL_INVALID_ENUM", enum_text(e(0)));
      s.blend.alpha_func = e(0);
      s.blend.alpha_ref = clamp01(c[1].as_float());
      break;
    case CallId::glColorMask:
      for (int k = 0; k < 4; ++k) s.blend.color_mask[k] = c[k].u != 0;
      break;
    case CallId::glPointSize:
      if (!(c[0].as_float() > 0.0f)) return gl_error(c, "GL_INVALID_VALUE", "size <= 0");
      s.raster.point_size = std::min(c[0].as_float(), 255.0f);
      break;
    case CallId::glLineWidth:
      if (!(c[0].as_float() > 0.0f)) return gl_error(c, "GL_INVALID_VALUE", "width <= 0");
      s.raster.line_width = std::min(c[0].as_float(), 255.0f);
      break;
    default:
      return unmodelled(c, std::string(trace::call_info(c.id).name));
  }
  dirty_ = true;
}

}  // namespace gfx
