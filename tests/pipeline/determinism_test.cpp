// Determinism: the same trace and configuration give byte-identical frames
// and reports. build/gfxsim generates traces (`gen random`, `gen sphere`,
// `gen tiny`), replays each twice into two folders (timed and functional
// modes, both fidelities, other fill convention and guard band), and every
// file of the two folders is compared byte for byte. The binary form of a
// trace gives the same frames as its text form.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "gfx_determinism_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Runs build/gfxsim with `args` in the temporary folder; its exit status.
  int gfxsim(const std::string& args) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" GFXSIM_BINARY_DIR "/gfxsim' " + args + " >/dev/null 2>&1";
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  // Relative path -> contents of every file under `sub`.
  std::map<std::string, std::string> files(const std::string& sub) const {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / sub)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      out[fs::relative(e.path(), dir_ / sub).string()] = s.str();
    }
    return out;
  }
  void expect_same_runs(const std::string& trace, const std::string& extra = "") {
    ASSERT_EQ(gfxsim("run " + trace + " --out a -q " + extra), 0) << trace;
    ASSERT_EQ(gfxsim("run " + trace + " --out b -q " + extra), 0) << trace;
    const auto a = files("a"), b = files("b");
    ASSERT_TRUE(a.count("report.json") && a.count("report.txt")) << trace;
    ASSERT_TRUE(a.count("frames/frame_0000.png")) << trace;
    ASSERT_EQ(a.size(), b.size()) << trace;
    for (const auto& [name, bytes] : a) {
      ASSERT_TRUE(b.count(name)) << trace << ": " << name << " only in the first run";
      EXPECT_TRUE(bytes == b.at(name)) << trace << ": " << name << " differs between runs";
    }
    fs::remove_all(dir_ / "a");
    fs::remove_all(dir_ / "b");
  }

  fs::path dir_;
};

TEST_F(Determinism, RandomTrianglesTwoRunsAreByteIdentical) {
  ASSERT_EQ(gfxsim("gen random -o random.gtr --seed 7 --size 320x240 --frames 3 -q"), 0);
  expect_same_runs("random.gtr");  // the default: the timed SystemC model
  expect_same_runs("random.gtr", "--set sim.mode=functional");
  expect_same_runs("random.gtr",
                   "--set sim.fidelity=detailed --set raster.fill_convention=top_left --set clip.guard_band=8");
}

TEST_F(Determinism, LitSphereTwoRunsAreByteIdentical) {
  ASSERT_EQ(gfxsim("gen sphere -o sphere.gtr --size 320x240 --frames 3 -q"), 0);
  expect_same_runs("sphere.gtr");
}

TEST_F(Determinism, TinyTrianglesTwoRunsAreByteIdentical) {
  ASSERT_EQ(gfxsim("gen tiny -o tiny.gtr --seed 3 --size 96x64 -q"), 0);
  expect_same_runs("tiny.gtr");
}

// The text and binary forms of one trace are the same calls, so the same frames.
TEST_F(Determinism, TextAndBinaryFormsGiveTheSameFrames) {
  ASSERT_EQ(gfxsim("gen random -o r.gtr --seed 11 --size 200x150 --frames 2 -q"), 0);
  ASSERT_EQ(gfxsim("gen random -o r.gtrb --seed 11 --size 200x150 --frames 2 -q"), 0);
  ASSERT_EQ(gfxsim("run r.gtr --out t -q"), 0);
  ASSERT_EQ(gfxsim("run r.gtrb --out b -q"), 0);
  const auto t = files("t"), b = files("b");
  int frames = 0;
  for (const auto& [name, bytes] : t) {
    if (name.rfind("frames/", 0) != 0) continue;
    ++frames;
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between the text and binary forms";
  }
  EXPECT_EQ(frames, 2);
}

}  // namespace
