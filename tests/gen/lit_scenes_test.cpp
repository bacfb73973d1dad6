// The lit scenes: sphere tessellation, the bunny through assimp, the client
// arrays the trace carries, and the turn over the frames.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "gen_test_util.h"
#include "lit.h"

namespace gfx::gen::testing {
namespace {

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

using Vec = std::array<double, 3>;
Vec at(const std::vector<float>& p, uint32_t i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
Vec sub(Vec a, Vec b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(Vec a, Vec b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(Vec a, Vec b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void expect_unit_normals(const IndexedMesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    const Vec n = at(m.normals, static_cast<uint32_t>(i));
    ASSERT_NEAR(std::sqrt(dot(n, n)), 1.0, 1e-6) << "vertex " << i;
  }
}

class SphereCount : public ::testing::TestWithParam<uint64_t> {};

TEST_P(SphereCount, NearTheRequestedCountClosedAndOutward) {
  const uint64_t target = GetParam();
  const IndexedMesh m = make_uv_sphere(target);
  const double n = double(m.triangle_count());
  EXPECT_NEAR(n, double(target), std::max(0.02 * target, 4.0)) << target;
  expect_unit_normals(m);
  // Every edge is shared by exactly two triangles, once in each direction:
  // closed and consistently wound.
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const uint32_t* v = &m.indices[3 * t];
    for (int k = 0; k < 3; ++k) ++edges[{v[k], v[(k + 1) % 3]}];
    const Vec a = at(m.positions, v[0]), b = at(m.positions, v[1]), c = at(m.positions, v[2]);
    const Vec centroid = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    EXPECT_GT(dot(cross(sub(b, a), sub(c, a)), centroid), 0) << "triangle " << t << " faces in";
  }
  for (const auto& [e, uses] : edges) {
    EXPECT_EQ(uses, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
}

INSTANTIATE_TEST_SUITE_P(Gen, SphereCount, ::testing::Values(8, 9, 100, 1000, 20000, 100000));

TEST(SphereScene, TraceCarriesTheArraysAndTurnsOncePerRun) {
  GenOptions o = options("sphere");
  o.frames = 8;
  const auto calls = record(o);
  const auto pos = block<float>(calls, ref_of(calls, CallId::glVertexPointer, 3));
  const auto nrm = block<float>(calls, ref_of(calls, CallId::glNormalPointer, 2));
  const auto idx = block<uint32_t>(calls, ref_of(calls, CallId::glDrawElements, 3));
  const IndexedMesh m = make_uv_sphere(20000);
  EXPECT_EQ(pos, m.positions);
  EXPECT_EQ(nrm, m.normals);
  EXPECT_EQ(idx, m.indices);
  EXPECT_NEAR(double(idx.size() / 3), 20000, 400);
  for (uint32_t i : idx) ASSERT_LT(i, pos.size() / 3);
  std::vector<float> turns;
  bool depth = false, lighting = false, positional = false;
  for (const Call& c : calls) {
    if (c.id == CallId::glDrawElements) { EXPECT_EQ(c[1].i, int64_t(idx.size())); }
    if (c.id == CallId::glRotatef && c[2].f == 1) turns.push_back(c[0].f);
    if (c.id == CallId::glEnable && c[0].u == 0xB71) depth = true;     // GL_DEPTH_TEST
    if (c.id == CallId::glEnable && c[0].u == 0xB50) lighting = true;  // GL_LIGHTING
    if (c.id == CallId::glLightfv && c[1].u == 0x1203) positional |= c[5].f == 1;
    if (c.id == CallId::glDepthFunc) { EXPECT_EQ(c[0].u, 0x201u); }       // GL_LESS
  }
  EXPECT_TRUE(depth && lighting && positional);
  ASSERT_EQ(turns.size(), 8u);
  for (int f = 0; f < 8; ++f) EXPECT_EQ(turns[f], 45.0f * f);
}

TEST(SphereScene, TurnAnglesAreOnTheQuarterDegreeGrid) {
  for (int frames : {1, 3, 7, 1000})
    for (int f = 0; f < frames; ++f) {
      const float a = turn_degrees(f, frames);
      EXPECT_EQ(a * 256, std::floor(a * 256));
      EXPECT_NEAR(a, 360.0 * f / frames, 1.0 / 512);
    }
}

TEST(SphereScene, FrustumIsDyadicWithTheWindowsAspect) {
  for (auto [w, h] : {std::pair{640, 480}, {1920, 1080}, {1, 1}, {16384, 16384}, {100, 3000}}) {
    GenOptions o = options("sphere");
    o.width = w, o.height = h, o.count = 8;
    for (const Call& c : record(o)) {
      if (c.id != CallId::glFrustum) continue;
      const double right = c[1].d, top = c[3].d, near_plane = c[4].d;
      EXPECT_EQ(right / top, double(w) / h);
      EXPECT_EQ(top / near_plane, 0.5);
      EXPECT_GE(near_plane, 0.5);
      EXPECT_LT(near_plane, 1.0);
      EXPECT_EQ(std::ldexp(near_plane, 20), std::floor(std::ldexp(near_plane, 20)));
    }
  }
}

TEST(MeshScene, BunnyHasAllItsTrianglesInTheUnitCube) {
  const IndexedMesh m = load_mesh(kBunny);
  EXPECT_EQ(m.triangle_count(), 69666u);
  expect_unit_normals(m);
  std::array<float, 3> lo{1, 1, 1}, hi{-1, -1, -1};
  for (size_t i = 0; i < m.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], m.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], m.positions[i]);
  }
  float side = 0;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lo[k] + hi[k], 0, 1e-6);  // centred
    side = std::max(side, hi[k] - lo[k]);
  }
  EXPECT_NEAR(side, 1, 1e-6);
  for (uint32_t i : m.indices) ASSERT_LT(i, m.vertex_count());
}

TEST(MeshScene, TraceDrawsTheBunnyEveryFrame) {
  GenOptions o = options("mesh");
  o.frames = 4;
  o.count = 5;  // ignored
  const auto calls = record(o);
  EXPECT_EQ(count_of(calls, CallId::glDrawElements), 4u);
  EXPECT_EQ(block<uint32_t>(calls, ref_of(calls, CallId::glDrawElements, 3)).size(), 3u * 69666);
  bool normalize = false;
  for (const Call& c : calls) normalize |= c.id == CallId::glEnable && c[0].u == 0xBA1;
  EXPECT_TRUE(normalize);
}

TEST(MeshScene, OtherFormatsLoad) {
  const IndexedMesh m = load_mesh("/usr/share/glmark2/models/cube.3ds");
  EXPECT_EQ(m.triangle_count(), 12u);
  expect_unit_normals(m);
}

std::string load_error(const std::string& path) {
  try {
    load_mesh(path);
  } catch (const GenError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshScene, UnreadableFilesAreNamedInTheError) {
  EXPECT_EQ(load_error("/nonexistent/bunny.obj"),
            "/nonexistent/bunny.obj: cannot read the mesh: no such file");
  EXPECT_EQ(load_error("/tmp"), "/tmp: cannot read the mesh: not a regular file");
  const auto dir = std::filesystem::temp_directory_path();
  const std::string junk = (dir / "gfx_gen_junk_test.obj").string();
  const std::string empty = (dir / "gfx_gen_empty_test.off").string();
  std::ofstream(junk) << "\x01\x02\x03 this is not a mesh\n";
  std::ofstream(empty) << "OFF\n0 0 0\n";
  for (const auto& p : {junk, empty}) {
    const std::string msg = load_error(p);
    EXPECT_EQ(msg.rfind(p + ": ", 0), 0u) << msg;
    std::filesystem::remove(p);
  }
}

}  // namespace
}  // namespace gfx::gen::testing
