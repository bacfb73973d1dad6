// The golden machinery itself, without llvmpipe: the comparison finds and
// locates a difference, refuses frame lists that do not pair up, and the
// primitive scene keeps the promises its header makes.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>
#include <stdexcept>

#include "call_recorder.h"
#include "golden_compare.h"
#include "primitive_scene.h"

namespace gfx::golden {
namespace {

using trace::Call;
using trace::CallId;

TEST(GoldenCompare, LocatesTheFirstDifferingPixelAcrossFrames) {
  const Image black(8, 4, {0, 0, 0, 255});
  Image changed = black;
  changed.pixel(5, 2)[1] = 3;
  changed.pixel(6, 3)[0] = 1;
  const SceneDiff d = compare_frames({black, black}, {black, changed});
  EXPECT_EQ(d.frames, 2u);
  EXPECT_EQ(d.pixels, 64u);
  EXPECT_EQ(d.differing_pixels, 2u);
  EXPECT_EQ(d.max_abs_diff, 3);
  ASSERT_TRUE(d.has_first);
  EXPECT_EQ(d.first_frame, 1u);
  EXPECT_EQ(d.first_x, 5u);
  EXPECT_EQ(d.first_y, 2u);
  EXPECT_EQ(d.expected[1], 0);
  EXPECT_EQ(d.got[1], 3);
  EXPECT_LT(d.min_psnr_db, 100);
}

TEST(GoldenCompare, IdenticalFramesHaveInfinitePsnr) {
  const Image img(3, 3, {1, 2, 3, 255});
  const SceneDiff d = compare_frames({img}, {img});
  EXPECT_EQ(d.differing_pixels, 0u);
  EXPECT_FALSE(d.has_first);
  EXPECT_TRUE(std::isinf(d.min_psnr_db));
}

TEST(GoldenCompare, RefusesFramesThatDoNotPairUp) {
  const Image a(2, 2), b(3, 2);
  EXPECT_THROW(compare_frames({a}, {a, a}), std::runtime_error);
  EXPECT_THROW(compare_frames({a}, {b}), std::invalid_argument);
}

std::vector<Call> record(const PrimitiveSceneOptions& o) {
  gen::CallRecorder rec;
  gen_primitives(o, rec);
  return std::move(rec.calls);
}

TEST(PrimitiveScene, SameSeedSameCalls) {
  PrimitiveSceneOptions o;
  o.modes = kPolygonModes;
  const auto a = record(o), b = record(o);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].id, b[i].id) << i;
  o.seed = 2;
  EXPECT_NE(record(o).size(), a.size());
}

// Counts, per glBegin/glEnd, the vertices and whether a state change came
// before it since the previous glEnd.
struct Batch {
  GLenum mode;
  int vertices;
  bool separated;
};
std::vector<Batch> batches(const std::vector<Call>& calls) {
  std::vector<Batch> out;
  bool separated = false;
  for (const Call& c : calls) {
    if (c.id == CallId::glDepthFunc) separated = true;
    if (c.id == CallId::glBegin) out.push_back({static_cast<GLenum>(c[0].u), 0, separated});
    if (c.id == CallId::glVertex2f) ++out.back().vertices;
    if (c.id == CallId::glEnd) separated = false;
  }
  return out;
}

TEST(PrimitiveScene, NoNineVertexTriangleDrawsAndOneDrawPerBatch) {
  PrimitiveSceneOptions o;
  o.modes = kPolygonModes;
  o.batches = 2000;
  int triangle_batches = 0;
  for (const Batch& b : batches(record(o))) {
    EXPECT_TRUE(b.separated);
    if (b.mode != GL_TRIANGLES) continue;
    ++triangle_batches;
    EXPECT_NE(b.vertices, 9);
    EXPECT_EQ(b.vertices % 3, 0);
  }
  EXPECT_GT(triangle_batches, 100);
  o.separate_draws = false;
  for (const Batch& b : batches(record(o))) EXPECT_FALSE(b.separated);
}

TEST(PrimitiveScene, StayInsideKeepsEveryVertexInTheWindow) {
  PrimitiveSceneOptions o;
  o.stay_inside = true;
  o.width = 50;
  o.height = 30;
  for (const Call& c : record(o))
    if (c.id == CallId::glVertex2f) {
      EXPECT_GE(c[0].f, 0.0f);
      EXPECT_LE(c[0].f, 50.0f);
      EXPECT_GE(c[1].f, 0.0f);
      EXPECT_LE(c[1].f, 30.0f);
    }
}

}  // namespace
}  // namespace gfx::golden
