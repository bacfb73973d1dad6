// VertexCore: the GL 1.x lighting equation on configurations simple enough
// to work out by hand (MESA_RULES.md section 12; GL 1.5 section 2.14.1):
//   colour = emission + scene_ambient * mat_ambient
//          + sum_i att_i * spot_i * (amb_i * mat_amb + max(N.L, 0) * dif_i * mat_dif
//                                    + (N.L > 0) * max(N.H, 0)^shininess * spec_i * mat_spec)
// clamped to [0, 1]; alpha = material diffuse alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vertex/vertex_core.h"

namespace gfx {
namespace {

constexpr float kTol = 2e-6f;

// Lighting on, everything black: each test switches on only what it checks.
RenderState dark_state() {
  RenderState s;
  s.lighting.enabled = true;
  s.lighting.model_ambient = {0, 0, 0, 1};
  for (MaterialParams* m : {&s.lighting.front, &s.lighting.back}) {
    m->ambient = {0, 0, 0, 1};
    m->diffuse = {0, 0, 0, 1};
    m->specular = {0, 0, 0, 1};
    m->emission = {0, 0, 0, 1};
    m->shininess = 0;
  }
  return s;
}

LightParams& light0(RenderState& s) {
  LightParams& L = s.lighting.lights[0];
  L.enabled = true;
  L.ambient = {0, 0, 0, 1};
  L.diffuse = {0, 0, 0, 1};
  L.specular = {0, 0, 0, 1};
  return L;
}

InputVertex vertex(Vec3 normal, Vec4 position = {0, 0, 0, 1}, Vec4 color = {1, 1, 1, 1}) {
  InputVertex v;
  v.position = position;
  v.normal = normal;
  v.color = color;
  return v;
}

ClipVertex run(const RenderState& s, const InputVertex& v) {
  VertexCore core;
  core.prepare(s);
  return core.process(v);
}

void expect_rgb(const Vec4& c, float r, float g, float b, const char* what = "") {
  EXPECT_NEAR(c.x, r, kTol) << what;
  EXPECT_NEAR(c.y, g, kTol) << what;
  EXPECT_NEAR(c.z, b, kTol) << what;
}

// Directional light from +z (position (0,0,1,0)), white diffuse, material
// diffuse 0.8: N at 0 deg: N.L = 1 -> 0.8; at 60 deg N = (sin 60, 0, cos 60):
// N.L = 0.5 -> 0.4; at 90 deg: 0; at 120 deg: N.L < 0 -> 0 (not negative).
TEST(Lighting, DirectionalDiffuseIsCosine) {
  RenderState s = dark_state();
  light0(s).diffuse = {1, 1, 1, 1};
  s.lighting.front.diffuse = {0.8f, 0.8f, 0.8f, 1};
  const float r60 = static_cast<float>(M_PI / 3);
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.8f, 0.8f, 0.8f, "0 deg");
  expect_rgb(run(s, vertex({std::sin(r60), 0, std::cos(r60)})).front_color, 0.4f, 0.4f, 0.4f, "60 deg");
  expect_rgb(run(s, vertex({1, 0, 0})).front_color, 0, 0, 0, "90 deg");
  expect_rgb(run(s, vertex({std::sin(2 * r60), 0, std::cos(2 * r60)})).front_color, 0, 0, 0, "120 deg");
  // The light's direction is normalised: (0, 0, 5, 0) is the same light.
  s.lighting.lights[0].position = {0, 0, 5, 0};
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.8f, 0.8f, 0.8f, "unnormalised direction");
}

// Ambient only: light ambient (0.5, 0.25, 1) x material ambient (0.2, 0.4,
// 0.6) = (0.1, 0.1, 0.6), plus scene ambient (0.1, 0.1, 0.1) x material
// ambient = (0.02, 0.04, 0.06): (0.12, 0.14, 0.66), even facing away.
TEST(Lighting, AmbientOnly) {
  RenderState s = dark_state();
  light0(s).ambient = {0.5f, 0.25f, 1, 1};
  s.lighting.front.ambient = {0.2f, 0.4f, 0.6f, 1};
  s.lighting.model_ambient = {0.1f, 0.1f, 0.1f, 1};
  expect_rgb(run(s, vertex({0, 0, -1})).front_color, 0.12f, 0.14f, 0.66f);
}

// Emission only, no light enabled; alpha is the material diffuse alpha.
TEST(Lighting, EmissionOnlyAndAlpha) {
  RenderState s = dark_state();
  s.lighting.front.emission = {0.3f, 0.6f, 0.9f, 1};
  s.lighting.front.diffuse.w = 0.5f;
  const ClipVertex v = run(s, vertex({0, 0, 1}, {0, 0, 0, 1}, {0.1f, 0.2f, 0.3f, 0.9f}));
  expect_rgb(v.front_color, 0.3f, 0.6f, 0.9f);
  EXPECT_NEAR(v.front_color.w, 0.5f, kTol);
}

// Specular, infinite viewer, light from +z: H = normalize(L + (0,0,1)) =
// (0,0,1). N at 60 deg: N.L = N.H = 0.5; shininess 3: 0.5^3 = 0.125.
// Shininess 0: (N.H)^0 = 1.
TEST(Lighting, SpecularWithShininess) {
  RenderState s = dark_state();
  light0(s).specular = {1, 1, 1, 1};
  s.lighting.front.specular = {1, 0.5f, 0.25f, 1};
  s.lighting.front.shininess = 3;
  const float r60 = static_cast<float>(M_PI / 3);
  const InputVertex v60 = vertex({std::sin(r60), 0, std::cos(r60)});
  expect_rgb(run(s, v60).front_color, 0.125f, 0.0625f, 0.03125f, "N.H = 0.5, s = 3");
  s.lighting.front.shininess = 0;
  expect_rgb(run(s, v60).front_color, 1, 0.5f, 0.25f, "s = 0");
}

// Light from +y (90 deg to the viewer): H = normalize((0,1,0) + (0,0,1)) =
// (0, 0.7071, 0.7071). N = (0, -0.6, 0.8): N.H = 0.1414 > 0 but N.L = -0.6,
// so GL's (N.L > 0) factor removes the specular term.
TEST(Lighting, NoSpecularWhenFacingAwayFromTheLight) {
  RenderState s = dark_state();
  LightParams& L = light0(s);
  L.position = {0, 1, 0, 0};
  L.specular = {1, 1, 1, 1};
  s.lighting.front.specular = {1, 1, 1, 1};
  s.lighting.front.shininess = 1;
  expect_rgb(run(s, vertex({0, -0.6f, 0.8f})).front_color, 0, 0, 0);
  // Facing it (N = (0, 0.6, 0.8)): N.H = (0.6 + 0.8) / sqrt(2) = 0.98995.
  expect_rgb(run(s, vertex({0, 0.6f, 0.8f})).front_color, 0.98994949f, 0.98994949f, 0.98994949f);
}

// Positional light at eye (0, 0, 5), vertex at the origin, N = (0,0,1):
// L = (0,0,1), d = 5; attenuation 1 / (1 + 0.5 * 5 + 0.1 * 25) = 1/6;
// diffuse 0.6 * 1 * (1/6) = 0.1. The light's ambient is attenuated too:
// ambient 0.3 * material ambient 1 / 6 = 0.05.
TEST(Lighting, PositionalLightAttenuation) {
  RenderState s = dark_state();
  LightParams& L = light0(s);
  L.position = {0, 0, 5, 1};
  L.diffuse = {1, 1, 1, 1};
  L.ambient = {0.3f, 0, 0, 1};
  L.constant_attenuation = 1;
  L.linear_attenuation = 0.5f;
  L.quadratic_attenuation = 0.1f;
  s.lighting.front.diffuse = {0.6f, 0.6f, 0.6f, 1};
  s.lighting.front.ambient = {1, 1, 1, 1};
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.15f, 0.1f, 0.1f);
  // w of the position divides: (0, 0, 10, 2) is the same light.
  s.lighting.lights[0].position = {0, 0, 10, 2};
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.15f, 0.1f, 0.1f, "homogeneous position");
}

// Spot light at (0, 0, 5) pointing down -z, cutoff 30 deg, exponent 2.
// Vertex at (5 tan 20deg, 0, 0): the angle from the axis is 20 deg, inside;
// spot = cos(20)^2; L = (-sin 20, 0, cos 20), N = (0,0,1): N.L = cos 20;
// colour = cos(20)^3 = 0.8297694. At 40 deg it is outside: 0.
TEST(Lighting, SpotInsideAndOutsideTheCutoff) {
  RenderState s = dark_state();
  LightParams& L = light0(s);
  L.position = {0, 0, 5, 1};
  L.diffuse = {1, 1, 1, 1};
  L.spot_direction = {0, 0, -1};
  L.spot_cutoff = 30;
  L.spot_exponent = 2;
  s.lighting.front.diffuse = {1, 1, 1, 1};
  const double d20 = 20 * M_PI / 180, d40 = 40 * M_PI / 180;
  const float c20 = static_cast<float>(std::pow(std::cos(d20), 3));
  expect_rgb(run(s, vertex({0, 0, 1}, {static_cast<float>(5 * std::tan(d20)), 0, 0, 1})).front_color, c20, c20, c20,
             "20 deg");
  expect_rgb(run(s, vertex({0, 0, 1}, {static_cast<float>(5 * std::tan(d40)), 0, 0, 1})).front_color, 0, 0, 0,
             "40 deg");
  // On the axis: spot factor 1, N.L = 1.
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 1, 1, 1, "on axis");
  // An unnormalised spot direction means the same cone.
  s.lighting.lights[0].spot_direction = {0, 0, -7};
  expect_rgb(run(s, vertex({0, 0, 1}, {static_cast<float>(5 * std::tan(d20)), 0, 0, 1})).front_color, c20, c20, c20,
             "unnormalised spot direction");
}

// Two-sided: a light behind the surface (from -z). The front colour gets
// only the scene term; the back colour uses -N and the BACK material:
// N.L = 1 there -> back diffuse (0.2, 0.4, 0.6).
TEST(Lighting, TwoSidedBackColour) {
  RenderState s = dark_state();
  LightParams& L = light0(s);
  L.position = {0, 0, -1, 0};
  L.diffuse = {1, 1, 1, 1};
  s.lighting.front.diffuse = {1, 1, 1, 1};
  s.lighting.back.diffuse = {0.2f, 0.4f, 0.6f, 0.5f};
  s.lighting.front.emission = {0.05f, 0, 0, 1};
  s.lighting.two_side = true;
  const ClipVertex v = run(s, vertex({0, 0, 1}));
  expect_rgb(v.front_color, 0.05f, 0, 0, "front");
  expect_rgb(v.back_color, 0.2f, 0.4f, 0.6f, "back");
  EXPECT_NEAR(v.back_color.w, 0.5f, kTol);
  // One-sided: the back colour is the front one.
  s.lighting.two_side = false;
  const ClipVertex one = run(s, vertex({0, 0, 1}));
  expect_rgb(one.back_color, 0.05f, 0, 0, "one-sided back");
}

// An unnormalised normal (0,0,2) doubles N.L: 0.3 * 2 = 0.6; GL_NORMALIZE
// makes it 0.3.
TEST(Lighting, NormalizeVersusUnnormalised) {
  RenderState s = dark_state();
  light0(s).diffuse = {1, 1, 1, 1};
  s.lighting.front.diffuse = {0.3f, 0.3f, 0.3f, 1};
  expect_rgb(run(s, vertex({0, 0, 2})).front_color, 0.6f, 0.6f, 0.6f, "unnormalised");
  s.transform.normalize = true;
  expect_rgb(run(s, vertex({0, 0, 2})).front_color, 0.3f, 0.3f, 0.3f, "GL_NORMALIZE");
}

// Modelview = uniform scale 2: the normal matrix (inverse transpose) is
// 0.5 I, so N = (0,0,1) becomes (0,0,0.5): diffuse 0.8 * 0.5 = 0.4.
// GL_RESCALE_NORMAL multiplies by 1 / |third row of the inverse| = 1/0.5 = 2:
// back to 0.8.
TEST(Lighting, RescaleNormalWithUniformScale) {
  RenderState s = dark_state();
  light0(s).diffuse = {1, 1, 1, 1};
  s.lighting.front.diffuse = {0.8f, 0.8f, 0.8f, 1};
  Mat4 scale2, half;
  for (int i = 0; i < 3; ++i) {
    scale2.at(i, i) = 2;
    half.at(i, i) = 0.5f;
  }
  s.transform.modelview = scale2;
  s.transform.mvp = scale2;
  s.transform.normal_matrix = half;
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.4f, 0.4f, 0.4f, "scaled, no rescale");
  s.transform.rescale_normal = true;
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.8f, 0.8f, 0.8f, "GL_RESCALE_NORMAL");
  // NORMALIZE wins when both are on (same result here).
  s.transform.normalize = true;
  expect_rgb(run(s, vertex({0, 0, 1})).front_color, 0.8f, 0.8f, 0.8f, "both");
}

// glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE): the vertex
// colour (0.5, 0.25, 1, 0.75) is the material ambient and diffuse. With a
// white light from +z on N = +z and scene ambient 0.2:
// 0.2 c + 1 c = 1.2 c = (0.6, 0.3, 1.2 -> clamped 1), alpha = c.a = 0.75.
TEST(Lighting, ColorMaterialTracksTheVertexColour) {
  RenderState s = dark_state();
  light0(s).diffuse = {1, 1, 1, 1};
  s.lighting.model_ambient = {0.2f, 0.2f, 0.2f, 1};
  s.lighting.color_material = true;
  s.lighting.color_material_face = GL_FRONT_AND_BACK;
  s.lighting.color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  const ClipVertex v = run(s, vertex({0, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.25f, 1, 0.75f}));
  expect_rgb(v.front_color, 0.6f, 0.3f, 1);
  EXPECT_NEAR(v.front_color.w, 0.75f, kTol);
  // GL_EMISSION: the colour is the emission; diffuse stays the material's (0).
  s.lighting.color_material_mode = GL_EMISSION;
  expect_rgb(run(s, vertex({0, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.25f, 1, 0.75f})).front_color, 0.5f, 0.25f, 1,
             "emission");
  // GL_FRONT only: the back face keeps its own material.
  s.lighting.two_side = true;
  s.lighting.color_material_face = GL_FRONT;
  s.lighting.color_material_mode = GL_DIFFUSE;
  s.lighting.back.diffuse = {0.1f, 0.1f, 0.1f, 1};
  s.lighting.lights[0].position = {0, 0, -1, 0};
  const ClipVertex b = run(s, vertex({0, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.25f, 1, 0.75f}));
  expect_rgb(b.back_color, 0.1f, 0.1f, 0.1f, "back keeps its material");
}

// Colours are clamped to [0, 1] per channel at the vertex: light diffuse
// (-1, 2, 0.5) on material 1: (0, 1, 0.5). Unlit colours too, NaN -> 0.
TEST(Lighting, ColoursClampedAtTheVertex) {
  RenderState s = dark_state();
  light0(s).diffuse = {-1, 2, 0.5f, 1};
  s.lighting.front.diffuse = {1, 1, 1, 1.5f};
  const ClipVertex v = run(s, vertex({0, 0, 1}));
  expect_rgb(v.front_color, 0, 1, 0.5f);
  EXPECT_EQ(v.front_color.w, 1.0f);
  RenderState unlit;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const ClipVertex u = run(unlit, vertex({0, 0, 1}, {0, 0, 0, 1}, {1.5f, -0.5f, nan, 0.25f}));
  expect_rgb(u.front_color, 1, 0, 0);
  EXPECT_EQ(u.front_color.w, 0.25f);
  expect_rgb(u.back_color, 1, 0, 0);
}

// Several lights add up; disabled ones do not count.
TEST(Lighting, LightsAddUp) {
  RenderState s = dark_state();
  light0(s).diffuse = {0.25f, 0, 0, 1};
  LightParams& L1 = s.lighting.lights[1];
  L1.enabled = true;
  L1.position = {0, 0, 1, 0};
  L1.diffuse = {0, 0.5f, 0, 1};
  LightParams& L2 = s.lighting.lights[2];
  L2.enabled = false;
  L2.position = {0, 0, 1, 0};
  L2.diffuse = {0, 0, 1, 1};
  s.lighting.front.diffuse = {1, 1, 1, 1};
  VertexCore core;
  core.prepare(s);
  EXPECT_EQ(core.active_lights(), 2);
  expect_rgb(core.process(vertex({0, 0, 1})).front_color, 0.25f, 0.5f, 0);
}

// The clip position is MVP * position; with lighting off the colour passes.
TEST(Lighting, ClipPositionIsMvpTimesPosition) {
  RenderState s;
  s.transform.mvp.at(0, 3) = 2;  // translate x by 2
  s.transform.mvp.at(1, 1) = 3;  // scale y by 3
  const ClipVertex v = run(s, vertex({0, 0, 1}, {1, 1, 1, 1}, {0.25f, 0.5f, 0.75f, 1}));
  EXPECT_EQ(v.clip.x, 3.0f);
  EXPECT_EQ(v.clip.y, 3.0f);
  EXPECT_EQ(v.clip.z, 1.0f);
  EXPECT_EQ(v.clip.w, 1.0f);
  expect_rgb(v.front_color, 0.25f, 0.5f, 0.75f);
}

// Local viewer: V = normalize(-eye). Vertex at (0,0,-1) seen from the
// origin: V = (0,0,1); light from +x: L = (1,0,0); H = normalize(L + V) =
// (0.7071, 0, 0.7071). N = H gives N.H = 1 (and N.L = 0.7071 > 0); with
// shininess 8 the specular is 1. An infinite viewer gives the same H here;
// move the vertex to (1, 0, -1): V = (-0.7071, 0, 0.7071), L + V =
// (0.2929, 0, 0.7071), H = (0.3827, 0, 0.9239) = (sin 22.5, 0, cos 22.5);
// N.H with N = (0.7071, 0, 0.7071) is cos(22.5) = 0.92388; ^8 = 0.530719.
TEST(Lighting, LocalViewer) {
  RenderState s = dark_state();
  LightParams& L = light0(s);
  L.position = {1, 0, 0, 0};
  L.specular = {1, 1, 1, 1};
  s.lighting.front.specular = {1, 1, 1, 1};
  s.lighting.front.shininess = 8;
  s.lighting.local_viewer = true;
  const float h = static_cast<float>(M_SQRT1_2);
  expect_rgb(run(s, vertex({h, 0, h}, {0, 0, -1, 1})).front_color, 1, 1, 1, "N = H");
  const float c = static_cast<float>(std::pow(std::cos(22.5 * M_PI / 180), 8));
  const ClipVertex v = run(s, vertex({h, 0, h}, {1, 0, -1, 1}));
  EXPECT_NEAR(v.front_color.x, c, 2e-5f);
}

}  // namespace
}  // namespace gfx
