// `gfxsim trace info` and `gfxsim trace convert`, run as a user runs them:
// the built binary as a subprocess, checking output and exit status.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cstdlib>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct Result {
  int status = -1;
  std::string out, err;
};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class TraceCli : public ::testing::Test {
 protected:
  Result gfxsim(const std::vector<std::string>& args) {
    std::string cmd = shell_quote(std::string(GFXSIM_BINARY_DIR) + "/gfxsim");
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " >" + shell_quote(dir_.file("stdout")) + " 2>" + shell_quote(dir_.file("stderr"));
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(dir_.file("stdout"));
    r.err = read_file(dir_.file("stderr"));
    return r;
  }

  // A small scene: a window, 2 frames of immediate-mode triangles, one
  // indexed draw and a display list drawn twice.
  std::string scene_text() const {
    return "gfxtrace 1\n"
           "window 320 240\n"
           "glNewList 1 GL_COMPILE\n"
           "glBegin GL_TRIANGLE_STRIP\n"
           "glVertex2f 0 0\nglVertex2f 1 0\nglVertex2f 0 1\nglVertex2f 1 1\n"
           "glEnd\n"
           "glEndList\n"
           "glClear GL_COLOR_BUFFER_BIT\n"
           "glBegin GL_TRIANGLES\n"
           "glColor3ub 255 0 0\nglVertex3f 0 0 0\nglVertex3f 1 0 0\nglVertex3f 0 1 0\n"
           "glEnd\n"
           "glCallList 1\n"
           "present\n"
           "data 1 u16 6\n  0 1 2 2 1 3\n"
           "data 2 f32 8\n  0 0 1 0 0 1 1 1\n"
           "glEnableClientState GL_VERTEX_ARRAY\n"
           "glVertexPointer 2 GL_FLOAT 0 @2\n"
           "glDrawElements GL_TRIANGLES 6 GL_UNSIGNED_SHORT @1\n"
           "glCallList 1\n"
           "unmodelled glXSwapBuffers\n"
           "present\n";
  }

  TempDir dir_;
};

TEST_F(TraceCli, InfoTable) {
  write_file(dir_.file("s.gtr"), scene_text());
  const Result r = gfxsim({"trace", "info", dir_.file("s.gtr")});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("format      text"));
  EXPECT_THAT(r.out, HasSubstr("window      320x240"));
  EXPECT_THAT(r.out, HasSubstr("frames      2\n"));
  EXPECT_THAT(r.out, HasSubstr("primitives  7 triangles, 0 lines, 0 points\n"));
  EXPECT_THAT(r.out, HasSubstr("vertices    17\n"));
  EXPECT_THAT(r.out, HasSubstr("glXSwapBuffers"));
  EXPECT_EQ(r.err, "");
}

TEST_F(TraceCli, InfoJson) {
  write_file(dir_.file("s.gtr"), scene_text());
  const Result r = gfxsim({"trace", "info", "--json", dir_.file("s.gtr")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "text");
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["primitives"]["triangles"], 7);
  EXPECT_EQ(j["vertices"], 17);
  EXPECT_EQ(j["calls_by_name"][0]["name"], "glVertex2f");
  EXPECT_EQ(j["calls_by_name"][0]["count"], 4);
  EXPECT_EQ(j["data_blocks"]["bytes"], 12 + 32);
  EXPECT_EQ(j["unmodelled"][0]["name"], "glXSwapBuffers");
  EXPECT_EQ(j["display_lists"]["executions"], 2);
}

TEST_F(TraceCli, ConvertRoundTrip) {
  write_file(dir_.file("s.gtr"), scene_text());
  const Result to_bin = gfxsim({"trace", "convert", dir_.file("s.gtr"), dir_.file("s.gtrb")});
  ASSERT_EQ(to_bin.status, 0) << to_bin.err;
  EXPECT_THAT(to_bin.out, HasSubstr("binary"));
  const Result to_text = gfxsim({"trace", "convert", "--quiet", dir_.file("s.gtrb"), dir_.file("back.gtr")});
  ASSERT_EQ(to_text.status, 0) << to_text.err;
  EXPECT_EQ(to_text.out, "");
  EXPECT_EQ(read_file(dir_.file("back.gtr")), scene_text());
  const Result info = gfxsim({"trace", "info", dir_.file("s.gtrb")});
  EXPECT_THAT(info.out, HasSubstr("format      binary"));
}

TEST_F(TraceCli, BadInputExitsTwoWithTheMessage) {
  write_file(dir_.file("bad.gtr"), "gfxtrace 1\nglVertex3f 1 2\n");
  const Result info = gfxsim({"trace", "info", dir_.file("bad.gtr")});
  EXPECT_EQ(info.status, 2);
  EXPECT_EQ(info.err, dir_.file("bad.gtr") + ":2:15: error: glVertex3f takes 3 arguments, got 2\n");

  const Result convert = gfxsim({"trace", "convert", dir_.file("bad.gtr"), dir_.file("out.gtrb")});
  EXPECT_EQ(convert.status, 2);
  EXPECT_THAT(convert.err, HasSubstr("glVertex3f takes 3 arguments, got 2"));
  EXPECT_FALSE(std::filesystem::exists(dir_.file("out.gtrb")));  // no half-written output

  const Result missing = gfxsim({"trace", "info", dir_.file("none.gtr")});
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, StartsWith(dir_.file("none.gtr") + ": error: cannot open"));

  write_file(dir_.file("s.gtr"), scene_text());
  const Result ext = gfxsim({"trace", "convert", dir_.file("s.gtr"), dir_.file("s.txt")});
  EXPECT_EQ(ext.status, 2);
  EXPECT_THAT(ext.err, HasSubstr("must end in .gtr (text) or .gtrb (binary)"));

  const Result same = gfxsim({"trace", "convert", dir_.file("s.gtr"), dir_.file("s.gtr")});
  EXPECT_EQ(same.status, 2);
  EXPECT_EQ(read_file(dir_.file("s.gtr")), scene_text());
}

TEST_F(TraceCli, UnwritableOutputExitsOne) {
  write_file(dir_.file("s.gtr"), scene_text());
  const Result r = gfxsim({"trace", "convert", dir_.file("s.gtr"), dir_.file("no/such/dir/o.gtrb")});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot create"));
}

TEST_F(TraceCli, Help) {
  const Result r = gfxsim({"trace", "info", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("--json"));
}

}  // namespace
}  // namespace gfx::trace::test
