// The GL front end: glLight*, glLightModel*, glMaterial*, glColorMaterial.
#include <cmath>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::ArgKind;
using trace::Call;
using trace::CallId;

namespace {

Vec3 transform_direction(const Mat4& m, const Vec4& d) {
  return {m.at(0, 0) * d.x + m.at(0, 1) * d.y + m.at(0, 2) * d.z,
          m.at(1, 0) * d.x + m.at(1, 1) * d.y + m.at(1, 2) * d.z,
          m.at(2, 0) * d.x + m.at(2, 1) * d.y + m.at(2, 2) * d.z};
}

// The values after the enum arguments: a colour given as integers maps the
// integer range onto [-1, 1] (GL 1.5 2.14.2); other integers are plain.
void params(const Call& c, int first, bool is_color, float out[4]) {
  for (int k = 0; k < 4; ++k) out[k] = 0.0f;
  for (int k = first; k < c.argc && k - first < 4; ++k) {
    const auto& a = c[k];
    out[k - first] = (is_color && a.kind == ArgKind::Int) ? arg_to_float(a, true) : a.as_float();
  }
}

bool is_color_pname(GLenum p) {
  return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
         p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

}  // namespace

void GlFrontEnd::lighting_call(const Call& c) {
  LightingState& l = state_.lighting;
  switch (c.id) {
    case CallId::glLightf: case CallId::glLighti: case CallId::glLightfv: case CallId::glLightiv: {
      const GLenum light = c[0].as_enum(), pname = c[1].as_enum();
      if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return gl_error(c, "GL_INVALID_ENUM", enum_text(light));
      const bool scalar_call = c.id == CallId::glLightf || c.id == CallId::glLighti;
      const bool vector_pname = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
                                pname == GL_POSITION || pname == GL_SPOT_DIRECTION;
      if (scalar_call && vector_pname) return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
      LightParams& L = l.lights[light - GL_LIGHT0];
      float v[4];
      params(c, 2, is_color_pname(pname), v);
      switch (pname) {
        case GL_AMBIENT: L.ambient = {v[0], v[1], v[2], v[3]}; break;
        case GL_DIFFUSE: L.diffuse = {v[0], v[1], v[2], v[3]}; break;
        case GL_SPECULAR: L.specular = {v[0], v[1], v[2], v[3]}; break;
        case GL_POSITION: L.position = modelview_stack_.back() * Vec4{v[0], v[1], v[2], v[3]}; break;
        case GL_SPOT_DIRECTION:
          L.spot_direction = transform_direction(modelview_stack_.back(), {v[0], v[1], v[2], 0});
          break;
        case GL_SPOT_EXPONENT:
          if (v[0] < 0 || v[0] > 128) return gl_error(c, "GL_INVALID_VALUE", "spot exponent outside [0, 128]");
          L.spot_exponent = v[0];
          break;
        case GL_SPOT_CUTOFF:
          if ((v[0] < 0 || v[0] > 90) && v[0] != 180)
            return gl_error(c, "GL_INVALID_VALUE", "spot cutoff outside [0, 90] and not 180");
          L.spot_cutoff = v[0];
          break;
        case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
          if (v[0] < 0) return gl_error(c, "GL_INVALID_VALUE", "negative attenuation");
          (pname == GL_CONSTANT_ATTENUATION ? L.constant_attenuation
           : pname == GL_LINEAR_ATTENUATION ? L.linear_attenuation
                                            : L.quadratic_attenuation) = v[0];
          break;
        default: return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
      }
      break;
    }
    case CallId::glLightModelf: case CallId::glLightModeli: case CallId::glLightModelfv:
    case CallId::glLightModeliv: {
      const GLenum pname = c[0].as_enum();
      float v[4];
      params(c, 1, is_color_pname(pname), v);
      switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT:
          if (c.argc < 5) return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
          l.model_ambient = {v[0], v[1], v[2], v[3]};
          break;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: l.local_viewer = v[0] != 0; break;
        case GL_LIGHT_MODEL_TWO_SIDE: l.two_side = v[0] != 0; break;
        case GL_LIGHT_MODEL_COLOR_CONTROL: {
          const auto mode = static_cast<GLenum>(v[0]);
          if (mode != GL_SINGLE_COLOR && mode != GL_SEPARATE_SPECULAR_COLOR)
            return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
          l.separate_specular = mode == GL_SEPARATE_SPECULAR_COLOR;
          break;
        }
        default: return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
      }
      break;
    }
    case CallId::glMaterialf: case CallId::glMateriali: case CallId::glMaterialfv:
    case CallId::glMaterialiv: {
      const GLenum face = c[0].as_enum(), pname = c[1].as_enum();
      if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return gl_error(c, "GL_INVALID_ENUM", enum_text(face));
      float v[4];
      params(c, 2, is_color_pname(pname), v);
      const Vec4 col{v[0], v[1], v[2], v[3]};
      if (pname == GL_SHININESS && (v[0] < 0 || v[0] > 128))
        return gl_error(c, "GL_INVALID_VALUE", "shininess outside [0, 128]");
      if (pname == GL_COLOR_INDEXES) return;  // colour-index mode only
      const bool scalar_call = c.id == CallId::glMaterialf || c.id == CallId::glMateriali;
      if (scalar_call && pname != GL_SHININESS) return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
      for (MaterialParams* m : {&l.front, &l.back}) {
        if ((m == &l.front && face == GL_BACK) || (m == &l.back && face == GL_FRONT)) continue;
        switch (pname) {
          case GL_AMBIENT: m->ambient = col; break;
          case GL_DIFFUSE: m->diffuse = col; break;
          case GL_SPECULAR: m->specular = col; break;
          case GL_EMISSION: m->emission = col; break;
          case GL_AMBIENT_AND_DIFFUSE: m->ambient = col; m->diffuse = col; break;
          case GL_SHININESS: m->shininess = v[0]; break;
          default: return gl_error(c, "GL_INVALID_ENUM", enum_text(pname));
        }
      }
      if (in_begin_) unmodelled(c, "glMaterial between glBegin and glEnd (applied to the whole primitive)");
      break;
    }
    case CallId::glColorMaterial: {
      const GLenum face = c[0].as_enum(), mode = c[1].as_enum();
      if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return gl_error(c, "GL_INVALID_ENUM");
      if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
          mode != GL_AMBIENT_AND_DIFFUSE)
        return gl_error(c, "GL_INVALID_ENUM");
      l.color_material_face = face;
      l.color_material_mode = mode;
      track_color_material();
      break;
    }
    default:
      return;
  }
  dirty_ = true;
}

}  // namespace gfx
