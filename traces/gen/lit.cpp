// Lit scene state and frames, and the sphere scene.
#include "lit.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "emit.h"

namespace gfx::gen {
namespace {

using trace::CallId;
using trace::ElemType;

// glFrustum with a vertical half-angle of atan(1/2) at any aspect, using
// only dyadic values: with 2^(k-1) <= H < 2^k, near = H/2^k in [0.5, 1).
void perspective(Emitter& em, int width, int height) {
  const int k = std::bit_width(static_cast<unsigned>(height));
  const double near_plane = std::ldexp(height, -k);
  const double top = near_plane / 2, right = std::ldexp(width, -(k + 1));
  em(CallId::glMatrixMode, {double(gl("GL_PROJECTION"))});
  em(CallId::glLoadIdentity);
  em(CallId::glFrustum, {-right, right, -top, top, near_plane, 16});
  em(CallId::glMatrixMode, {double(gl("GL_MODELVIEW"))});
  em(CallId::glLoadIdentity);
}

void light(Emitter& em, const char* which, const char* pname, std::initializer_list<double> v) {
  std::vector<double> args = {double(gl(which)), double(gl(pname))};
  args.insert(args.end(), v);
  em.write(trace::make_call(CallId::glLightfv, args.data(), args.size()));
}

void material(Emitter& em, const char* pname, std::initializer_list<double> v) {
  std::vector<double> args = {double(gl("GL_FRONT_AND_BACK")), double(gl(pname))};
  args.insert(args.end(), v);
  em.write(trace::make_call(CallId::glMaterialfv, args.data(), args.size()));
}

// Lights are given while the modelview is the identity, so they stay put in
// eye space while the object turns: light 0 above right in front of the
// object, light 1 a dim bluish fill from the lower left.
void lighting(Emitter& em) {
  em(CallId::glLightModelfv, {double(gl("GL_LIGHT_MODEL_AMBIENT")), 0.125, 0.125, 0.125, 1});
  em(CallId::glLightModeli, {double(gl("GL_LIGHT_MODEL_LOCAL_VIEWER")), 0});
  em(CallId::glLightModeli, {double(gl("GL_LIGHT_MODEL_TWO_SIDE")), 0});
  light(em, "GL_LIGHT0", "GL_POSITION", {2, 2, 0, 1});
  light(em, "GL_LIGHT0", "GL_AMBIENT", {0, 0, 0, 1});
  light(em, "GL_LIGHT0", "GL_DIFFUSE", {1, 1, 1, 1});
  light(em, "GL_LIGHT0", "GL_SPECULAR", {1, 1, 1, 1});
  light(em, "GL_LIGHT1", "GL_POSITION", {-1, -0.5, 1, 0});
  light(em, "GL_LIGHT1", "GL_AMBIENT", {0, 0, 0, 1});
  light(em, "GL_LIGHT1", "GL_DIFFUSE", {0.25, 0.25, 0.375, 1});
  light(em, "GL_LIGHT1", "GL_SPECULAR", {0, 0, 0, 1});
  material(em, "GL_AMBIENT", {0.25, 0.25, 0.25, 1});
  material(em, "GL_DIFFUSE", {0.75, 0.5, 0.25, 1});
  material(em, "GL_SPECULAR", {0.5, 0.5, 0.5, 1});
  material(em, "GL_EMISSION", {0, 0, 0, 1});
  material(em, "GL_SHININESS", {32});
  for (auto cap : {"GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1"}) em.enable(cap);
  em.disable("GL_COLOR_MATERIAL");
}

void depth_and_raster_state(Emitter& em, const LitView& view) {
  em(CallId::glShadeModel, {double(gl("GL_SMOOTH"))});
  em.enable("GL_DEPTH_TEST");
  em(CallId::glDepthFunc, {double(gl("GL_LESS"))});
  em(CallId::glDepthMask, {1});
  em(CallId::glClearDepth, {1});
  em(CallId::glClearColor, {0, 0, 0, 1});
  if (view.cull_back) {
    em.enable("GL_CULL_FACE");
    em(CallId::glCullFace, {double(gl("GL_BACK"))});
    em(CallId::glFrontFace, {double(gl("GL_CCW"))});
  } else {
    em.disable("GL_CULL_FACE");
  }
  if (view.normalize) em.enable("GL_NORMALIZE"); else em.disable("GL_NORMALIZE");
  em.disable("GL_BLEND");
  em.disable("GL_DITHER");
}

uint32_t client_arrays(Emitter& em, const IndexedMesh& mesh) {
  const uint32_t pos = em.data(ElemType::F32, mesh.positions.data(), mesh.positions.size() * 4);
  const uint32_t nrm = em.data(ElemType::F32, mesh.normals.data(), mesh.normals.size() * 4);
  const uint32_t idx = em.data(ElemType::U32, mesh.indices.data(), mesh.indices.size() * 4);
  em(CallId::glEnableClientState, {double(gl("GL_VERTEX_ARRAY"))});
  em(CallId::glEnableClientState, {double(gl("GL_NORMAL_ARRAY"))});
  em(CallId::glVertexPointer, {3, double(gl("GL_FLOAT")), 0, double(pos)});
  em(CallId::glNormalPointer, {double(gl("GL_FLOAT")), 0, double(nrm)});
  return idx;
}

}  // namespace

float turn_degrees(int frame, int frames) {
  const int64_t steps = (int64_t{360} * 256 * frame * 2 + frames) / (int64_t{2} * frames);
  return static_cast<float>(steps) / 256.0f;
}

void emit_lit(const GenOptions& opts, const IndexedMesh& mesh, const LitView& view,
              trace::TraceWriter& out) {
  Emitter em(out);
  em(CallId::window, {double(opts.width), double(opts.height)});
  em(CallId::glViewport, {0, 0, double(opts.width), double(opts.height)});
  perspective(em, opts.width, opts.height);
  lighting(em);
  depth_and_raster_state(em, view);
  const uint32_t indices = client_arrays(em, mesh);
  for (int f = 0; f < opts.frames; ++f) {
    clear(em, true);
    em(CallId::glMatrixMode, {double(gl("GL_MODELVIEW"))});
    em(CallId::glLoadIdentity);
    em(CallId::glTranslatef, {0, 0, -view.distance});
    em(CallId::glRotatef, {view.tilt_degrees, 1, 0, 0});
    em(CallId::glRotatef, {turn_degrees(f, opts.frames), 0, 1, 0});
    em(CallId::glDrawElements, {kTriangles, double(mesh.indices.size()),
                                double(gl("GL_UNSIGNED_INT")), double(indices)});
    present(em);
  }
}

IndexedMesh make_uv_sphere(uint64_t target) {
  const auto t_real = (1.0 + std::sqrt(1.0 + static_cast<double>(target))) / 2;
  const int64_t stacks = std::max<int64_t>(2, std::llround(t_real));
  const int64_t slices = std::max<int64_t>(
      3, std::llround(static_cast<double>(target) / static_cast<double>(2 * (stacks - 1))));
  // One vertex per pole and no doubled seam column (there are no texture
  // coordinates): triangles that meet share the very same vertex, so the
  // mesh is closed and watertight.
  IndexedMesh m;
  m.positions.reserve(static_cast<size_t>(2 + slices * (stacks - 1)) * 3);
  const auto vertex = [&m](double x, double y, double z) {
    for (double c : {x, y, z}) m.positions.push_back(static_cast<float>(c));
  };
  vertex(0, 1, 0);
  for (int64_t i = 1; i < stacks; ++i) {
    const CosSin phi = turn_fraction(i, 2 * stacks);  // pole to pole is half a turn
    for (int64_t j = 0; j < slices; ++j) {
      const CosSin theta = turn_fraction(j, slices);
      vertex(phi.s * theta.c, phi.c, -phi.s * theta.s + 0.0);
    }
  }
  vertex(0, -1, 0);
  m.normals = m.positions;  // a unit sphere's normal is its position

  const auto s = static_cast<uint32_t>(slices), t = static_cast<uint32_t>(stacks);
  const uint32_t south = 1 + (t - 1) * s;
  const auto ring = [s](uint32_t i, uint32_t j) { return 1 + (i - 1) * s + j % s; };
  m.indices.reserve(size_t{2} * s * (t - 1) * 3);
  for (uint32_t j = 0; j < s; ++j) m.indices.insert(m.indices.end(), {0, ring(1, j), ring(1, j + 1)});
  for (uint32_t i = 1; i + 1 < t; ++i)
    for (uint32_t j = 0; j < s; ++j) {
      const uint32_t a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  for (uint32_t j = 0; j < s; ++j)
    m.indices.insert(m.indices.end(), {ring(t - 1, j), south, ring(t - 1, j + 1)});
  return m;
}

void gen_sphere(const GenOptions& opts, trace::TraceWriter& out) {
  emit_lit(opts, make_uv_sphere(effective_count(opts)),
           {.distance = 3, .tilt_degrees = 20, .cull_back = true, .normalize = false}, out);
}

}  // namespace gfx::gen
