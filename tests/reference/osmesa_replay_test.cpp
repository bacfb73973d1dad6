// gfx_osmesa_replay end to end: hand-written .gtr traces in, PNG frames out,
// and the exit status and message for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "image.h"
#include "trace_io.h"

namespace {

namespace fs = std::filesystem;

// GL's values, spelled here so the test needs no GL header.
constexpr double kGlFloat = 0x1406, kGlVertexArray = 0x8074, kGlQuads = 0x7;

const std::string kReplay = std::string(GFXSIM_BINARY_DIR) + "/gfx_osmesa_replay";

struct Outcome {
  int status = -1;
  std::string out, err;
};

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() / (std::string("gfx_osmesa_replay_test_") + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Outcome replay(const fs::path& dir, const std::string& args) {
  const std::string cmd = kReplay + " " + args + " >" + (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int raw = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

fs::path write_trace(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path p = dir / name;
  std::ofstream(p) << body;
  return p;
}

bool all_pixels(const gfx::Image& im, std::array<uint8_t, 4> rgba) {
  for (size_t i = 0; i < im.rgba.size(); i += 4)
    if (std::memcmp(&im.rgba[i], rgba.data(), 4) != 0) return false;
  return !im.rgba.empty();
}

TEST(OsmesaReplay, ClearFramesOnePerPresent) {
  const fs::path dir = test_dir();
  const fs::path t = write_trace(dir, "clear.gtr",
                                 "gfxtrace 1\n"
                                 "window 64 32\n"
                                 "glClearColor 1 0 0 1\n"
                                 "glClear GL_COLOR_BUFFER_BIT\n"
                                 "present\n"
                                 "glClearColor 0 0 1 1\n"
                                 "glClear GL_COLOR_BUFFER_BIT\n"
                                 "present\n"
                                 "present\n");
  const Outcome r = replay(dir, t.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 frame(s)"), std::string::npos) << r.out;
  const gfx::Image f0 = gfx::read_png((dir / "out/frame_0000.png").string());
  EXPECT_EQ(f0.width, 64u);
  EXPECT_EQ(f0.height, 32u);
  EXPECT_TRUE(all_pixels(f0, {255, 0, 0, 255}));
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0001.png").string()), {0, 0, 255, 255}));
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0002.png").string()), {0, 0, 255, 255}));
  EXPECT_FALSE(fs::exists(dir / "out/frame_0003.png"));
}

TEST(OsmesaReplay, FullViewportRectAndFrameRange) {
  const fs::path dir = test_dir();
  std::string body = "gfxtrace 1\nwindow 40 30\nglClearColor 0 0 0 1\n";
  for (int f = 0; f < 4; ++f)
    body += "glClear GL_COLOR_BUFFER_BIT\nglColor3f 0 " + std::to_string(f * 0.25) + " 0\nglRectf -1 -1 1 1\npresent\n";
  const fs::path t = write_trace(dir, "rect.gtr", body);
  const Outcome r = replay(dir, t.string() + " --out " + (dir / "out").string() + " --frames 1-2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir / "out/frame_0000.png"));
  EXPECT_FALSE(fs::exists(dir / "out/frame_0003.png"));
  // 0.25 * 255 = 63.75 -> 64; 0.5 * 255 = 127.5 -> 128 (GL rounds to nearest).
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0001.png").string()), {0, 64, 0, 255}));
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0002.png").string()), {0, 128, 0, 255}));
}

TEST(OsmesaReplay, VertexArraysFromDataBlocks) {
  const fs::path dir = test_dir();
  const fs::path t = write_trace(dir, "arrays.gtr",
                                 "gfxtrace 1\n"
                                 "window 16 16\n"
                                 "data 1 f32 8\n"
                                 "-1 -1 1 -1 1 1 -1 1\n"
                                 "data 2 u16 6\n"
                                 "0 1 2 0 2 3\n"
                                 "glVertexPointer 2 GL_FLOAT 0 @1\n"
                                 "glEnableClientState GL_VERTEX_ARRAY\n"
                                 "glColor3f 1 1 1\n"
                                 "glDrawElements GL_TRIANGLES 6 GL_UNSIGNED_SHORT @2\n"
                                 "present\n");
  const Outcome r = replay(dir, t.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0000.png").string()), {255, 255, 255, 255}));
}

TEST(OsmesaReplay, BadTracesExitTwoWithTheMessage) {
  const fs::path dir = test_dir();
  const fs::path unknown = write_trace(dir, "unknown.gtr", "gfxtrace 1\nwindow 8 8\nglFrobnicate 1\n");
  Outcome r = replay(dir, unknown.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(unknown.string() + ":3:"), std::string::npos) << r.err;

  const fs::path overrun = write_trace(dir, "overrun.gtr",
                                       "gfxtrace 1\nwindow 8 8\ndata 1 f32 4\n0 0 1 1\n"
                                       "glVertexPointer 2 GL_FLOAT 0 @1\n"
                                       "glEnableClientState GL_VERTEX_ARRAY\n"
                                       "glDrawArrays GL_TRIANGLES 0 3\npresent\n");
  r = replay(dir, overrun.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(overrun.string() + ":7: error: GL_VERTEX_ARRAY elements 0..2"), std::string::npos) << r.err;

  const fs::path early = write_trace(dir, "early.gtr", "gfxtrace 1\nglClear GL_COLOR_BUFFER_BIT\n");
  r = replay(dir, early.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("before the first window"), std::string::npos) << r.err;

  r = replay(dir, (dir / "missing.gtr").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.gtr"), std::string::npos) << r.err;

  r = replay(dir, unknown.string() + " --out " + (dir / "out").string() + " --frames 3-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;

  r = replay(dir, unknown.string());  // no --out
  EXPECT_EQ(r.status, 2);
}

TEST(OsmesaReplay, BinaryTracesFromTheWriter) {
  using gfx::trace::CallId;
  using gfx::trace::make_call;
  const fs::path dir = test_dir();
  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  {
    auto w = gfx::trace::create_trace_writer((dir / "ok.gtrb").string());
    w->write(make_call(CallId::window, {24, 8}));
    w->write(make_call(CallId::glColor3f, {0, 0, 1}));
    w->write(gfx::trace::make_data(1, gfx::trace::ElemType::F32, quad, sizeof quad));
    w->write(make_call(CallId::glVertexPointer, {2, kGlFloat, 0, 1}));
    w->write(make_call(CallId::glEnableClientState, {kGlVertexArray}));
    w->write(make_call(CallId::glDrawArrays, {kGlQuads, 0, 4}));
    w->write(make_call(CallId::present));
    w->write(make_call(CallId::glDrawArrays, {kGlQuads, 0, 5}));  // one vertex too many
    w->write(make_call(CallId::present));
    w->finish();
  }
  const Outcome r = replay(dir, (dir / "ok.gtrb").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("ok.gtrb: offset "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("GL_VERTEX_ARRAY elements 0..4"), std::string::npos) << r.err;
  // The frame before the bad call was written.
  EXPECT_TRUE(all_pixels(gfx::read_png((dir / "out/frame_0000.png").string()), {0, 0, 255, 255}));
}

TEST(OsmesaReplay, BenchPrintsTimePerFrame) {
  const fs::path dir = test_dir();
  const fs::path t = write_trace(dir, "bench.gtr",
                                 "gfxtrace 1\nwindow 32 32\nglRectf -1 -1 1 1\npresent\nglRectf -1 -1 0 0\npresent\n");
  const Outcome r = replay(dir, t.string() + " --bench 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 replays of 2 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("median ms"), std::string::npos) << r.out;
  // 6 frames in all, 3 first frames, 3 later ones.
  EXPECT_NE(r.out.find("\nall                         6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nafter the first             3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
  const Outcome none = replay(dir, write_trace(dir, "none.gtr", "gfxtrace 1\nwindow 8 8\n").string() + " --bench 1");
  EXPECT_EQ(none.status, 2);
}

}  // namespace
