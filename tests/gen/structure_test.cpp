// What every scene shares: the trace's frame structure, determinism, the
// seed's reach, and option checking.
#include <gtest/gtest.h>

#include <cmath>

#include "gen_test_util.h"

namespace gfx::gen::testing {
namespace {

std::vector<std::string> all_scene_names() {
  std::vector<std::string> names;
  for (const auto& s : scenes()) names.emplace_back(s.name);
  return names;
}

class EveryScene : public ::testing::TestWithParam<std::string> {
 protected:
  GenOptions small() const {
    GenOptions o = options(GetParam());
    o.width = 96;
    o.height = 64;
    o.frames = 3;
    if (GetParam() == "sphere") o.count = 500;
    if (GetParam() == "random" || GetParam() == "tiny") o.count = 200;
    if (GetParam() == "comb") o.count = 10;
    return o;
  }
};

TEST_P(EveryScene, StartsWithWindowAndEndsEachFrameWithPresent) {
  const auto calls = record(small());
  ASSERT_FALSE(calls.empty());
  ASSERT_EQ(calls.front().id, CallId::window);
  EXPECT_EQ(calls.front()[0].i, 96);
  EXPECT_EQ(calls.front()[1].i, 64);
  EXPECT_EQ(calls.back().id, CallId::present);
  EXPECT_EQ(count_of(calls, CallId::present), 3u);
  EXPECT_EQ(count_of(calls, CallId::window), 1u);
  // Each frame draws: a glClear opens it, and something is drawn before present.
  size_t clears = 0, draws_in_frame = 0;
  for (const Call& c : calls) {
    if (c.id == CallId::glClear) ++clears, draws_in_frame = 0;
    if (c.id == CallId::glVertex2f || c.id == CallId::glDrawElements) ++draws_in_frame;
    if (c.id == CallId::present) { EXPECT_GT(draws_in_frame, 0u); }
  }
  EXPECT_EQ(clears, 3u);
}

TEST_P(EveryScene, SetsViewportAndProjectionBeforeDrawing) {
  const auto calls = record(small());
  bool viewport = false, projection = false;
  for (const Call& c : calls) {
    if (c.id == CallId::glViewport) viewport = c[2].i == 96 && c[3].i == 64;
    if (c.id == CallId::glOrtho || c.id == CallId::glFrustum) projection = true;
    if (c.id == CallId::glBegin || c.id == CallId::glDrawElements) break;
  }
  EXPECT_TRUE(viewport);
  EXPECT_TRUE(projection);
}

TEST_P(EveryScene, SameOptionsGiveTheSameCalls) {
  EXPECT_EQ(record(small()), record(small()));
}

TEST_P(EveryScene, OnlyTheSeededScenesDependOnTheSeed) {
  GenOptions other = small();
  other.seed = 2;
  const bool differs = record(small()) != record(other);
  EXPECT_EQ(differs, find_scene(GetParam())->uses_seed);
}

TEST_P(EveryScene, EveryFloatIsFinite) {
  for (const Call& c : record(small()))
    for (size_t k = 0; k < c.argc; ++k) {
      if (c[k].kind == trace::ArgKind::Float) { EXPECT_TRUE(std::isfinite(c[k].f)); }
      if (c[k].kind == trace::ArgKind::Double) { EXPECT_TRUE(std::isfinite(c[k].d)); }
    }
}

TEST_P(EveryScene, OnePixelWindowWorks) {
  GenOptions o = small();
  o.width = o.height = 1;
  if (GetParam() == "radial") o.count = 8;  // a 1 px star has room for 22 spokes
  if (GetParam() == "comb") {
    EXPECT_THROW(validate(o), GenError);  // no room for a tooth
    return;
  }
  EXPECT_NO_THROW(record(o));
}

INSTANTIATE_TEST_SUITE_P(Gen, EveryScene, ::testing::ValuesIn(all_scene_names()));

TEST(GenOptionsCheck, RejectsBadValuesWithAMessage) {
  const auto message = [](GenOptions o) -> std::string {
    try {
      validate(o);
    } catch (const GenError& e) {
      return e.what();
    }
    return "";
  };
  GenOptions o = options("random");
  o.width = 0;
  EXPECT_NE(message(o).find("--size 0x480"), std::string::npos) << message(o);
  o.width = 16385;
  EXPECT_NE(message(o).find("1..16384"), std::string::npos);
  o = options("random");
  o.count = 0;
  EXPECT_NE(message(o).find("--count 0"), std::string::npos) << message(o);
  o.count = uint64_t{1} << 40;
  EXPECT_NE(message(o).find("--count"), std::string::npos);
  o = options("nosuch");
  EXPECT_NE(message(o).find("unknown scene 'nosuch'"), std::string::npos);
  o = options("random");
  o.frames = 0;
  EXPECT_NE(message(o).find("--frames 0"), std::string::npos);
  o = options("random");
  o.count = 1 << 24;
  o.frames = 16;
  EXPECT_NE(message(o).find("at most"), std::string::npos) << message(o);
  o = options("comb");
  o.width = 40;  // room for 9 teeth, not the default 32
  EXPECT_NE(message(o).find("default count 32"), std::string::npos) << message(o);
  o = options("mesh");
  o.mesh_path.clear();
  EXPECT_NE(message(o).find("needs a file"), std::string::npos);
  o = options("sphere");
  o.mesh_path = "x.obj";
  EXPECT_NE(message(o).find("takes no input file"), std::string::npos);
  o = options("sphere");
  o.count = 7;
  EXPECT_NE(message(o).find("8.."), std::string::npos);
}

TEST(GenOptionsCheck, LargestWindowIsAccepted) {
  GenOptions o = options("random");
  o.width = o.height = kMaxWindowSide;
  o.count = 2000;
  const auto tris = triangles_2d(record(o));  // would throw if a vertex were inexact
  EXPECT_EQ(tris.size(), 2000u);
}

TEST(GenOptionsCheck, GenerateValidatesFirst) {
  GenOptions o = options("fill");
  o.count = 0;
  CallRecorder rec;
  EXPECT_THROW(generate(o, rec), GenError);
  EXPECT_TRUE(rec.calls.empty());
}

}  // namespace
}  // namespace gfx::gen::testing
