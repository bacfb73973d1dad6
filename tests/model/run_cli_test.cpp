// gfxsim run as a user runs it: outputs, frame ranges, determinism, and the
// errors for bad command lines, traces and configurations.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image.h"
#include "test_util.h"
#include "triangle_sizes.h"

namespace gfx {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_gfxsim;
using test::temp_dir;
using test::write_file;

TEST(RunCli, WritesFramesAndReports) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr", test::small_trace(3));
  const auto r = run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "out").string() + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  for (int f = 0; f < 3; ++f) EXPECT_TRUE(fs::exists(dir / "out/frames" / ("frame_000" + std::to_string(f) + ".png")));
  const auto j = nlohmann::json::parse(read_file(dir / "out/report.json"));
  EXPECT_EQ(j["gfxsim_report"], 1);
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["trace"]["width"], 64);
  // One smooth triangle and one rect (two triangles) per frame.
  EXPECT_EQ(j["total"]["assembly.triangles"]["value"], 9);
  EXPECT_EQ(j["frames"][1]["stats"]["assembly.triangles"], 3);
  EXPECT_GT(j["frames"][0]["stats"]["raster.fragments"].get<uint64_t>(), 0u);
  EXPECT_NE(read_file(dir / "out/report.txt").find("per frame"), std::string::npos);
  // Top scanline first: the quad sits in the bottom-left corner of GL.
  const Image img = read_png((dir / "out/frames/frame_0000.png").string());
  EXPECT_EQ(img.pixel(5, 47 - 5)[0], 200);
  EXPECT_EQ(img.pixel(5, 5)[2], 64);  // clear colour 0.25 -> 64 at the top
}

TEST(RunCli, SameInputGivesByteIdenticalOutput) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr", test::small_trace(2));
  ASSERT_EQ(run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "a").string() + " -q").status, 0);
  ASSERT_EQ(run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "b").string() + " -q").status, 0);
  for (const char* f : {"report.json", "report.txt", "frames/frame_0000.png", "frames/frame_0001.png"})
    EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
}

TEST(RunCli, FrameRangeWritesOnlyThoseFrames) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr", test::small_trace(5));
  const auto r = run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "o").string() + " -q --frames 1-2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o/frames/frame_0000.png"));
  EXPECT_TRUE(fs::exists(dir / "o/frames/frame_0001.png"));
  EXPECT_TRUE(fs::exists(dir / "o/frames/frame_0002.png"));
  EXPECT_FALSE(fs::exists(dir / "o/frames/frame_0003.png"));
  const auto j = nlohmann::json::parse(read_file(dir / "o/report.json"));
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["frames"][0]["index"], 1);
  // Frame 1 of the range shows its own quad position, as if all were run.
  const Image a = read_png((dir / "o/frames/frame_0001.png").string());
  EXPECT_EQ(a.pixel(2, 47 - 5)[0], 0);    // the quad starts at x = 3 in frame 1
  EXPECT_EQ(a.pixel(3, 47 - 5)[0], 200);
}

TEST(RunCli, BadCommandLinesExitTwoWithAMessage) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr", test::small_trace(1));
  const std::string t = (dir / "t.gtr").string(), o = " --out " + (dir / "o").string();
  auto r = run_gfxsim("run " + t + o + " --frames 3-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--frames 3-1: expected A-B"), std::string::npos) << r.out;
  r = run_gfxsim("run " + t + o + " --frames x");
  EXPECT_EQ(r.status, 2);
  r = run_gfxsim("run " + t);  // no --out
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  r = run_gfxsim("run " + t + o + " --set raster.nonsense=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown configuration key 'raster.nonsense'"), std::string::npos) << r.out;
  r = run_gfxsim("run " + t + o + " --config " + (dir / "missing.toml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no such configuration file"), std::string::npos) << r.out;
  r = run_gfxsim("frobnicate");
  EXPECT_EQ(r.status, 2);
}

TEST(RunCli, BadTracesExitTwoNamingTheLine) {
  const auto dir = temp_dir("run");
  const std::string o = " --out " + (dir / "o").string() + " -q";
  write_file(dir / "bad.gtr", "gfxtrace 1\nwindow 8 8\nglVertex3f 1 2\n");
  auto r = run_gfxsim("run " + (dir / "bad.gtr").string() + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bad.gtr:3:"), std::string::npos) << r.out;
  // What no GL can define: a draw before any window, an array past its block.
  write_file(dir / "nowin.gtr", "gfxtrace 1\nglBegin GL_TRIANGLES\nglVertex2f 0 0\nglVertex2f 1 0\nglVertex2f 0 1\nglEnd\n");
  r = run_gfxsim("run " + (dir / "nowin.gtr").string() + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("nowin.gtr:6: error: glEnd before the trace's first 'window W H'"), std::string::npos) << r.out;
  write_file(dir / "oob.gtr",
             "gfxtrace 1\nwindow 8 8\ndata 1 f32 6\n0 0 1 0 0 1\nglEnableClientState GL_VERTEX_ARRAY\n"
             "glVertexPointer 2 GL_FLOAT 0 @1\nglDrawArrays GL_TRIANGLES 0 6\n");
  r = run_gfxsim("run " + (dir / "oob.gtr").string() + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("oob.gtr:7: error: vertex array reads 48 bytes of its data block"), std::string::npos) << r.out;
  write_file(dir / "big.gtr", "gfxtrace 1\nwindow 20000 8\n");
  r = run_gfxsim("run " + (dir / "big.gtr").string() + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("big.gtr:2:8: error: window size must be 1..16384 pixels a side, got 20000"), std::string::npos) << r.out;
  r = run_gfxsim("run " + dir.string() + o);  // a folder
  EXPECT_EQ(r.status, 2);
}

TEST(RunCli, TraceErrorKeepsTheFramesBeforeIt) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr", test::small_trace(2) + "glBogus 1\n");
  const auto r = run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "o").string() + " -q");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown call 'glBogus'"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "o/frames/frame_0001.png"));
  const auto j = nlohmann::json::parse(read_file(dir / "o/report.json"));
  EXPECT_EQ(j["frames"].size(), 2u);
  EXPECT_NE(j["error"].get<std::string>().find("glBogus"), std::string::npos);
}

TEST(RunCli, GlErrorsAreIgnoredCountedAndNamedOnce) {
  const auto dir = temp_dir("run");
  write_file(dir / "t.gtr",
             "gfxtrace 1\nwindow 8 8\nglPopMatrix\nglPopMatrix\nglEnable GL_FOG\nglFogf GL_FOG_DENSITY 1\npresent\n");
  const auto r = run_gfxsim("run " + (dir / "t.gtr").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("t.gtr:3: warning: GL error, call ignored: GL_STACK_UNDERFLOW: glPopMatrix"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("t.gtr:4: warning"), std::string::npos) << r.out;  // named once
  const auto j = nlohmann::json::parse(read_file(dir / "o/report.json"));
  EXPECT_EQ(j["diagnostics"]["gl_errors"]["GL_STACK_UNDERFLOW: glPopMatrix"]["count"], 2);
  EXPECT_EQ(j["diagnostics"]["unmodelled"]["glEnable(GL_FOG)"]["count"], 1);
  EXPECT_EQ(j["diagnostics"]["unmodelled"]["glFogf"]["count"], 1);
}

TEST(TriangleSizes, BucketsAndBoxShares) {
  const auto dir = temp_dir("sizes");
  // A 3x3-pixel triangle, a 20x10 one and one culled to nothing off-screen.
  write_file(dir / "t.gtr",
             "gfxtrace 1\nwindow 64 64\nglMatrixMode GL_PROJECTION\nglOrtho 0 64 0 64 -1 1\n"
             "glMatrixMode GL_MODELVIEW\nglBegin GL_TRIANGLES\n"
             "glVertex2f 1 1\nglVertex2f 4 1\nglVertex2f 1 4\n"
             "glVertex2f 10 10\nglVertex2f 30 10\nglVertex2f 10 20\n"
             "glVertex2f 100 100\nglVertex2f 110 100\nglVertex2f 100 110\nglEnd\npresent\n");
  Config c;
  const TriangleSizes z = measure_triangle_sizes((dir / "t.gtr").string(), c);
  EXPECT_EQ(z.triangles, 2u);
  // Pixel centres 1.5..3.5 in x and y: the box is 3x3 pixels.
  EXPECT_EQ(z.by_larger_side[2], 1u);  // 3-4
  EXPECT_EQ(z.by_larger_side[5], 1u);  // 17-32 (20 wide)
  EXPECT_EQ(z.fits[0], 1u);  // 4x4: the small one
  EXPECT_EQ(z.fits[2], 1u);  // 16x16: not the 20x10 one
  EXPECT_EQ(z.fits[3], 2u);  // 40x31: both
  EXPECT_EQ(TriangleSizes::bucket_label(2), "3-4");
  EXPECT_EQ(TriangleSizes::bucket_label(9), "257+");
}

}  // namespace
}  // namespace gfx
