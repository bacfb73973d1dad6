#include "vertex_core.h"

#include <algorithm>
#include <cmath>

namespace gfx {
namespace {

Vec3 xyz(const Vec4& v) { return {v.x, v.y, v.z}; }
Vec3 mul3(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

// Clamps to [0, 1]; NaN becomes 0 so that no NaN reaches the rasterizer's
// colour conversion.
float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
Vec4 clamp01(const Vec4& c) { return {clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(c.w)}; }

Vec3 transform_normal(const Mat4& m, const Vec3& n) {
  return {m.at(0, 0) * n.x + m.at(0, 1) * n.y + m.at(0, 2) * n.z,
          m.at(1, 0) * n.x + m.at(1, 1) * n.y + m.at(1, 2) * n.z,
          m.at(2, 0) * n.x + m.at(2, 1) * n.y + m.at(2, 2) * n.z};
}

// GL's (N.H)^shininess with 0^0 = 1, as the LIT instruction.
float spec_power(float n_dot_h, float shininess) {
  if (n_dot_h <= 0.0f) return shininess == 0.0f ? 1.0f : 0.0f;
  return std::pow(n_dot_h, shininess);
}

}  // namespace

void VertexCore::prepare(const RenderState& s) {
  state_ = &s;
  const LightingState& l = s.lighting;
  lighting_ = l.enabled;
  two_side_ = l.two_side;
  local_viewer_ = l.local_viewer;
  color_material_ = l.color_material;
  cm_front_ = l.color_material_face != GL_BACK;
  cm_back_ = l.color_material_face != GL_FRONT;
  cm_mode_ = l.color_material_mode;
  material_[0] = l.front;
  material_[1] = l.back;
  num_lights_ = 0;
  need_eye_ = local_viewer_;
  if (!lighting_) return;

  if (s.transform.rescale_normal && !s.transform.normalize) {
    // GL 1.5 2.11.3: f = 1/sqrt(m31^2 + m32^2 + m33^2) of the inverse
    // modelview's upper 3x3, whose transpose is the normal matrix.
    const Mat4& n = s.transform.normal_matrix;
    const float len2 = n.at(0, 2) * n.at(0, 2) + n.at(1, 2) * n.at(1, 2) + n.at(2, 2) * n.at(2, 2);
    rescale_ = len2 > 0.0f ? 1.0f / std::sqrt(len2) : 1.0f;
  } else {
    rescale_ = 1.0f;
  }

  for (int face = 0; face < 2; ++face) {
    const MaterialParams& m = material_[face];
    scene_color_[face] = xyz(m.emission) + mul3(xyz(l.model_ambient), xyz(m.ambient));
    alpha_[face] = m.diffuse.w;
  }
  for (const LightParams& p : l.lights) {
    if (!p.enabled) continue;
    Light& L = lights_[num_lights_++];
    L.positional = p.position.w != 0.0f;
    L.spot = L.positional && p.spot_cutoff != 180.0f;
    if (L.positional) {
      L.position = xyz(p.position) * (1.0f / p.position.w);
      need_eye_ = true;
    } else {
      L.position = normalize(xyz(p.position));
      L.half_infinite = normalize(L.position + Vec3{0, 0, 1});
    }
    L.spot_direction = normalize(p.spot_direction);
    L.spot_cos_cutoff = static_cast<float>(std::cos(p.spot_cutoff * M_PI / 180.0));
    L.spot_exponent = p.spot_exponent;
    L.k0 = p.constant_attenuation;
    L.k1 = p.linear_attenuation;
    L.k2 = p.quadratic_attenuation;
    L.light_ambient = xyz(p.ambient);
    L.light_diffuse = xyz(p.diffuse);
    L.light_specular = xyz(p.specular);
    for (int face = 0; face < 2; ++face) {
      const MaterialParams& m = material_[face];
      L.ambient[face] = mul3(L.light_ambient, xyz(m.ambient));
      L.diffuse[face] = mul3(L.light_diffuse, xyz(m.diffuse));
      L.specular[face] = mul3(L.light_specular, xyz(m.specular));
    }
  }
}

Vec4 VertexCore::light_face(int face, const Vec3& n, const Vec3& eye, const Vec4& color) const {
  const bool track = color_material_ && (face == 0 ? cm_front_ : cm_back_);
  const MaterialParams& m = material_[face];
  // With glColorMaterial the tracked material colours are the vertex colour,
  // so the light products must be formed per vertex.
  const bool t_amb = track && (cm_mode_ == GL_AMBIENT || cm_mode_ == GL_AMBIENT_AND_DIFFUSE);
  const bool t_dif = track && (cm_mode_ == GL_DIFFUSE || cm_mode_ == GL_AMBIENT_AND_DIFFUSE);
  const bool t_spe = track && cm_mode_ == GL_SPECULAR;
  const bool t_emi = track && cm_mode_ == GL_EMISSION;
  const Vec3 c = xyz(color);
  const Vec3 mat_amb = t_amb ? c : xyz(m.ambient);
  const Vec3 mat_dif = t_dif ? c : xyz(m.diffuse);
  const Vec3 mat_spe = t_spe ? c : xyz(m.specular);
  const Vec3 mat_emi = t_emi ? c : xyz(m.emission);

  Vec3 sum = (t_amb || t_emi)
                 ? mat_emi + mul3(xyz(state_->lighting.model_ambient), mat_amb)
                 : scene_color_[face];
  const Vec3 view = local_viewer_ ? normalize(-eye) : Vec3{0, 0, 1};
  for (int i = 0; i < num_lights_; ++i) {
    const Light& L = lights_[i];
    Vec3 vp;
    float att = 1.0f;
    if (L.positional) {
      vp = L.position - eye;
      const float d2 = dot(vp, vp);
      const float d = std::sqrt(d2);
      vp = d > 0.0f ? vp * (1.0f / d) : vp;
      att = 1.0f / (L.k0 + L.k1 * d + L.k2 * d2);
      if (L.spot) {
        const float sd = dot(-vp, L.spot_direction);
        att = sd >= L.spot_cos_cutoff ? att * std::pow(std::max(sd, 0.0f), L.spot_exponent) : 0.0f;
      }
    } else {
      vp = L.position;
    }
    if (att == 0.0f) continue;
    const Vec3 h = (L.positional || local_viewer_) ? normalize(vp + view) : L.half_infinite;
    const float n_dot_l = dot(n, vp);
    Vec3 term = t_amb ? mul3(L.light_ambient, mat_amb) : L.ambient[face];
    if (n_dot_l > 0.0f) {
      term = term + (t_dif ? mul3(L.light_diffuse, mat_dif) : L.diffuse[face]) * n_dot_l;
      const float spec = spec_power(dot(n, h), m.shininess);
      term = term + (t_spe ? mul3(L.light_specular, mat_spe) : L.specular[face]) * spec;
    }
    sum = sum + term * att;
  }
  const float alpha = t_dif ? color.w : alpha_[face];
  return {sum.x, sum.y, sum.z, alpha};
}

ClipVertex VertexCore::process(const InputVertex& in) const {
  const RenderState& s = *state_;
  ClipVertex out;
  out.clip = s.transform.mvp * in.position;
  out.texcoord = in.texcoord;
  if (!lighting_) {
    out.front_color = clamp01(in.color);
    out.back_color = out.front_color;
    return out;
  }
  Vec3 eye{};
  if (need_eye_) {
    const Vec4 e = s.transform.modelview * in.position;
    const float inv_w = e.w != 0.0f ? 1.0f / e.w : 1.0f;
    eye = Vec3{e.x, e.y, e.z} * inv_w;
  }
  Vec3 n = transform_normal(s.transform.normal_matrix, in.normal);
  if (s.transform.normalize)
    n = normalize(n);
  else if (s.transform.rescale_normal)
    n = n * rescale_;
  out.front_color = clamp01(light_face(0, n, eye, in.color));
  out.back_color = two_side_ ? clamp01(light_face(1, -n, eye, in.color)) : out.front_color;
  return out;
}

}  // namespace gfx
