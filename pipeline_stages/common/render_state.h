// The OpenGL 1.x state that the pipeline stages read, captured as one
// immutable snapshot per draw (the front end makes a new snapshot only when
// some state changed), so a draw in flight never sees later state changes.
//
// Fidelity note: defaults are GL's initial values (GL 1.5 spec, section 6.2).
// Positions and directions of lights are stored in eye space, transformed by
// the modelview matrix current when glLight was called, as GL specifies.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>

#include "gl_math.h"

namespace gfx {

inline constexpr int kMaxLights = 8;

struct LightParams {
  bool enabled = false;
  Vec4 ambient{0, 0, 0, 1};
  Vec4 diffuse{0, 0, 0, 1};   // light 0: (1,1,1,1)
  Vec4 specular{0, 0, 0, 1};  // light 0: (1,1,1,1)
  Vec4 position{0, 0, 1, 0};  // eye space
  Vec3 spot_direction{0, 0, -1};  // eye space
  float spot_exponent = 0;
  float spot_cutoff = 180;  // degrees; 180 = not a spot light
  float constant_attenuation = 1;
  float linear_attenuation = 0;
  float quadratic_attenuation = 0;
};

struct MaterialParams {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  Vec4 specular{0, 0, 0, 1};
  Vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

struct LightingState {
  bool enabled = false;
  std::array<LightParams, kMaxLights> lights{};
  MaterialParams front, back;
  Vec4 model_ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
};

struct TransformState {
  Mat4 modelview, projection, texture;
  Mat4 mvp;            // projection * modelview, as Mesa premultiplies it
  Mat4 normal_matrix;  // inverse transpose of modelview (upper 3x3 used)
  bool normalize = false;
  bool rescale_normal = false;
};

struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;
  double near_val = 0.0, far_val = 1.0;
};

struct RasterState {
  bool cull_enabled = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum polygon_mode_front = GL_FILL;
  GLenum polygon_mode_back = GL_FILL;
  GLenum shade_model = GL_SMOOTH;
  float point_size = 1;
  float line_width = 1;
  bool scissor_enabled = false;
  int scissor_x = 0, scissor_y = 0, scissor_w = 0, scissor_h = 0;
};

struct DepthState {
  bool test_enabled = false;
  GLenum func = GL_LESS;
  bool write_mask = true;
};

struct BlendState {
  bool enabled = false;
  GLenum src = GL_ONE;
  GLenum dst = GL_ZERO;
  GLenum equation = GL_FUNC_ADD;
  Vec4 constant{0, 0, 0, 0};
  std::array<bool, 4> color_mask{true, true, true, true};
  bool alpha_test_enabled = false;
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0;
};

struct RenderState {
  TransformState transform;
  LightingState lighting;
  ViewportState viewport;
  RasterState raster;
  DepthState depth;
  BlendState blend;
  // Which vertex outputs later stages need: lets the vertex stage skip work.
  bool needs_texcoord() const { return false; }  // texturing comes with a later issue
};

}  // namespace gfx
