// Vertex stage core: transform and lighting of one vertex, OpenGL 1.x fixed
// function.
//
// Fidelity note: the full GL 1.x lighting equation (emission, scene ambient,
// per light ambient/diffuse/specular with shininess, attenuation, spot
// cone, local or infinite viewer, two-sided), glColorMaterial, GL_NORMALIZE
// and GL_RESCALE_NORMAL, computed in float in eye space. As Mesa does, the
// clip position is transformed by the premultiplied MVP matrix, light
// products (light colour x material colour) are formed once per state,
// spot lights affect positional lights only, and lit colours are clamped to
// [0, 1] per vertex. Simplified: separate specular colour is summed into the
// primary colour (the same result for non-negative light and material
// colours, i.e. for every colour a recording can sensibly hold); texture
// coordinate generation and fog are not modelled.
#pragma once

#include <cstdint>

#include "common/render_state.h"
#include "common/vertex.h"

namespace gfx {

class VertexCore {
 public:
  // Precomputes what depends only on the state (light products, unit spot
  // directions, half vectors of directional lights); call once per snapshot.
  void prepare(const RenderState& state);
  ClipVertex process(const InputVertex& in) const;

  // Work done per vertex, for the timing model's cost: lights evaluated.
  int active_lights() const { return num_lights_; }
  bool lighting() const { return lighting_; }

 private:
  struct Light {
    bool positional;
    bool spot;
    Vec3 position;       // eye space (positional), or unit direction to it
    Vec3 half_infinite;  // unit half vector for infinite light + viewer
    Vec3 spot_direction; // unit
    float spot_cos_cutoff, spot_exponent;
    float k0, k1, k2;
    // Light colour x material colour, per face (0 front, 1 back).
    Vec3 ambient[2], diffuse[2], specular[2];
    Vec3 light_ambient, light_diffuse, light_specular;
  };
  Vec4 light_face(int face, const Vec3& normal, const Vec3& eye, const Vec4& color) const;

  const RenderState* state_ = nullptr;
  bool lighting_ = false;
  bool need_eye_ = false;
  bool two_side_ = false;
  bool local_viewer_ = false;
  bool color_material_ = false;
  bool cm_front_ = false, cm_back_ = false;
  GLenum cm_mode_ = GL_AMBIENT_AND_DIFFUSE;
  float rescale_ = 1.0f;
  int num_lights_ = 0;
  Light lights_[kMaxLights];
  Vec3 scene_color_[2];    // emission + scene ambient x material ambient
  float alpha_[2];         // material diffuse alpha
  MaterialParams material_[2];
};

}  // namespace gfx
