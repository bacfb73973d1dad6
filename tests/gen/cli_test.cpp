// `gfxsim gen` as a user runs it: build/gfxsim in a subprocess, its status,
// its messages and the files it leaves.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "gen_test_util.h"
#include "trace_io.h"

namespace gfx::gen::testing {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;  // stdout and stderr together
};

Result gfxsim(const std::string& args) {
  const std::string cmd = std::string(GFXSIM_BINARY_DIR) + "/gfxsim " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int raw = ::pclose(p);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class GenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gfx_gen_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  size_t files_in_dir() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

std::vector<trace::Call> read_all(const std::string& file) {
  std::vector<trace::Call> calls;
  auto reader = trace::open_trace(file);
  trace::Call c;
  while (reader->next(c)) calls.push_back(c);
  return calls;
}

// Each scene, in both forms, reads back as exactly the calls the generator made.
TEST_F(GenCli, EverySceneWritesATraceThatReadsBackExactly) {
  for (const auto& s : scenes()) {
    GenOptions o = options(std::string(s.name), 5);
    o.width = 64, o.height = 48, o.frames = 2;
    std::string extra = s.takes_file ? " " + o.mesh_path : "";
    if (s.name == "sphere") o.count = 300, extra += " --count 300";
    if (s.name == "comb") o.count = 10, extra += " --count 10";
    if (s.name == "radial") o.count = 16, extra += " --count 16";
    const auto expected = record(o);
    for (const char* ext : {".gtr", ".gtrb"}) {
      const std::string out = path(std::string(s.name) + ext);
      const Result r = gfxsim(fmt::format("gen {}{} --seed 5 --size 64x48 --frames 2 -o {}",
                                          s.name, extra, out));
      ASSERT_EQ(r.status, 0) << s.name << ": " << r.output;
      EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
      const auto got = read_all(out);
      ASSERT_EQ(got.size(), expected.size()) << s.name << ext;
      for (size_t i = 0; i < got.size(); ++i)
        ASSERT_TRUE(got[i] == expected[i]) << s.name << ext << " call " << i;
    }
  }
}

TEST_F(GenCli, SameSeedSameBytesOtherSeedOtherBytes) {
  for (const char* ext : {".gtr", ".gtrb"}) {
    const auto run = [&](const std::string& name, int seed) {
      const Result r = gfxsim(fmt::format("gen random --seed {} --count 300 -q -o {}", seed, path(name + ext)));
      EXPECT_EQ(r.status, 0) << r.output;
      EXPECT_EQ(r.output, "");  // --quiet
      return slurp(path(name + ext));
    };
    const std::string a = run("a", 11), b = run("b", 11), c = run("c", 12);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

struct BadCase {
  const char* args;
  const char* message;
};

TEST_F(GenCli, BadOptionsExitWithStatusTwoAndSayWhy) {
  const std::string out = path("out.gtr");
  const BadCase cases[] = {
      {"gen nosuch -o OUT", "unknown scene 'nosuch'"},
      {"gen random --size 0x5 -o OUT", "--size 0x5: each side must be 1..16384"},
      {"gen random --size 16385x5 -o OUT", "--size 16385x5: each side must be 1..16384"},
      {"gen random --size 640 -o OUT", "--size 640: expected WIDTHxHEIGHT"},
      {"gen random --size axb -o OUT", "--size axb: expected WIDTHxHEIGHT"},
      {"gen random --count 0 -o OUT", "--count 0: random takes 1..16777216"},
      {"gen random --count 99999999999999999999999 -o OUT", "--count 99999999999999999999999"},
      {"gen sphere --count 100000000 -o OUT", "--count 100000000: sphere takes 8..4194304"},
      {"gen random --count -3 -o OUT", "--count -3: expected a whole number"},
      {"gen random --count 12abc -o OUT", "--count 12abc: expected a whole number"},
      {"gen random --frames 0 -o OUT", "--frames 0: expected 1.."},
      {"gen random --seed x -o OUT", "--seed x: expected a whole number"},
      {"gen random", "--output is required"},
      {"gen random -o OUT.txt", "expected a .gtr (text) or .gtrb (binary) file name"},
      {"gen mesh -o OUT", "mesh needs a file"},
      {"gen mesh /nonexistent/x.obj -o OUT", "/nonexistent/x.obj: cannot read the mesh"},
      {"gen sphere extra.obj -o OUT", "sphere takes no input file"},
      {"gen comb --size 20x20 -o OUT", "the default count 32: comb takes 1..4 teeth"},
  };
  for (const auto& c : cases) {
    std::string args = c.args;
    if (auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, out);
    const Result r = gfxsim(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(files_in_dir(), 0u) << args << " left a file behind";
  }
}

TEST_F(GenCli, AnUnwritableOutputIsStatusOne) {
  const Result r = gfxsim("gen fill -o " + path("no/such/dir/out.gtr"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
}

TEST_F(GenCli, AFailedRunKeepsAnOlderTraceIntact) {
  const std::string out = path("keep.gtr");
  ASSERT_EQ(gfxsim("gen fill -q -o " + out).status, 0);
  const std::string before = slurp(out);
  EXPECT_EQ(gfxsim("gen mesh " + path("missing.obj") + " -o " + out).status, 2);
  EXPECT_EQ(slurp(out), before);
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary left either
}

TEST_F(GenCli, HelpListsTheScenes) {
  const Result r = gfxsim("gen --help");
  EXPECT_EQ(r.status, 0);
  for (const auto& s : scenes()) EXPECT_NE(r.output.find(std::string(s.name)), std::string::npos);
  EXPECT_NE(r.output.find("--count ignored"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gfx::gen::testing
