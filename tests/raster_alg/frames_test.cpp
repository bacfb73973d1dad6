// Whole runs of build/gfxsim under every raster.algorithm: the frames are
// bit-identical to the tiled walk's on `gen random`, `gen tiny` (the fill
// convention scene), the glmark2 bunny through `gen mesh`, and every
// recorded apitrace trace, in functional mode; in timed mode the frames
// stay identical while the raster unit's cycles change. The report holds
// the small table's hit rate, memory and fallbacks, in both modes and in
// report.txt as in report.json.
//
// A run is a subprocess (SystemC elaborates one simulation per process);
// scenes are small so that the whole file runs in seconds.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const char* const kAlgorithms[] = {"tiled", "edge_equation", "edge_walk", "small_table"};
constexpr const char* kBunnyObj = "/usr/share/glmark2/models/bunny.obj";

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Result {
  int status = -1;
  std::string output;
};

Result gfxsim(const std::string& args) {
  const std::string cmd = "'" GFXSIM_BINARY_DIR "/gfxsim' " + args + " 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// Frame file name -> bytes (PNG encoding is deterministic: same pixels, same bytes).
std::map<std::string, std::string> frames(const fs::path& out) {
  std::map<std::string, std::string> f;
  if (!fs::exists(out / "frames")) return f;
  for (const auto& e : fs::directory_iterator(out / "frames")) f[e.path().filename().string()] = read_file(e.path());
  return f;
}

uint64_t total(const nlohmann::json& report, const std::string& key) {
  return report.at("total").at(key).at("value").get<uint64_t>();
}

class Frames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "gfx_raster_alg_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = new fs::path(tmpl);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path dir() { return *dir_; }

  static fs::path gen(const std::string& name, const std::string& args) {
    const fs::path out = dir() / (name + ".gtr");
    const Result r = gfxsim("gen " + args + " -o " + out.string() + " -q");
    EXPECT_EQ(r.status, 0) << "gen " << args << ":\n" << r.output;
    return out;
  }
  // Runs `trace` with `algorithm` into a folder of its own; the report.
  static nlohmann::json run(const fs::path& trace, const std::string& algorithm, const std::string& extra,
                            fs::path* out_dir = nullptr) {
    const fs::path out = dir() / (trace.stem().string() + "_" + algorithm + "_" + std::to_string(runs_++));
    const Result r = gfxsim("run " + trace.string() + " --out " + out.string() + " -q --set raster.algorithm=" +
                            algorithm + " " + extra);
    EXPECT_EQ(r.status, 0) << trace << " " << algorithm << " " << extra << ":\n" << r.output;
    if (out_dir) *out_dir = out;
    if (r.status != 0) return nlohmann::json::object();
    return nlohmann::json::parse(read_file(out / "report.json"));
  }

  // Every algorithm against tiled on `trace`: same frames, same fragments.
  static void expect_identical_frames(const fs::path& trace, const std::string& extra) {
    fs::path base_dir;
    const nlohmann::json base = run(trace, "tiled", extra, &base_dir);
    ASSERT_TRUE(base.contains("total")) << trace;
    const auto want = frames(base_dir);
    ASSERT_FALSE(want.empty()) << trace << ": no frames written";
    ASSERT_GT(total(base, "raster.fragments"), 0u) << trace << ": nothing drawn, the test would be empty";
    for (const char* a : kAlgorithms) {
      if (std::string(a) == "tiled") continue;
      fs::path got_dir;
      const nlohmann::json got = run(trace, a, extra, &got_dir);
      ASSERT_TRUE(got.contains("total")) << trace << " " << a;
      const auto have = frames(got_dir);
      ASSERT_EQ(have.size(), want.size()) << trace << " " << a;
      for (const auto& [name, bytes] : want) {
        ASSERT_TRUE(have.count(name)) << trace << " " << a << ": no " << name;
        EXPECT_TRUE(have.at(name) == bytes) << trace << " " << a << ": " << name << " differs from tiled";
      }
      EXPECT_EQ(total(got, "raster.fragments"), total(base, "raster.fragments")) << trace << " " << a;
      EXPECT_EQ(total(got, "raster.blocks4"), total(base, "raster.blocks4"))
          << trace << " " << a << ": the same coverage packs into the same 4x4 blocks";
    }
  }

  static fs::path* dir_;
  static int runs_;
};
fs::path* Frames::dir_ = nullptr;
int Frames::runs_ = 0;

const std::string kFunctional = "--set sim.mode=functional";

TEST_F(Frames, RandomScene) {
  expect_identical_frames(gen("random", "random --size 320x240 --frames 2 --count 1500"), kFunctional);
}

TEST_F(Frames, RandomSceneTopLeftFillConvention) {
  expect_identical_frames(gen("random_tl", "random --size 200x150 --seed 7"),
                          kFunctional + " --set raster.fill_convention=top_left");
}

TEST_F(Frames, TinyTrianglesOnPixelCentres) {
  expect_identical_frames(gen("tiny", "tiny --size 160x120"), kFunctional);
}

TEST_F(Frames, GeneratedBunny) {
  if (!fs::exists(kBunnyObj)) GTEST_SKIP() << kBunnyObj << " missing (Debian package glmark2-data)";
  expect_identical_frames(gen("bunny", std::string("mesh ") + kBunnyObj + " --size 320x240 --frames 2"), kFunctional);
}

// The small table at other shapes and in its triangle layout.
TEST_F(Frames, GeneratedBunnyOtherTableShapes) {
  if (!fs::exists(kBunnyObj)) GTEST_SKIP() << kBunnyObj << " missing (Debian package glmark2-data)";
  const fs::path t = gen("bunny_shapes", std::string("mesh ") + kBunnyObj + " --size 320x240");
  fs::path base_dir;
  run(t, "tiled", kFunctional, &base_dir);
  const auto want = frames(base_dir);
  ASSERT_FALSE(want.empty());
  for (const char* shape : {"--set raster.small_table_w=4 --set raster.small_table_h=4 --set raster.small_table_index_bits=2",
                            "--set raster.small_table_w=5 --set raster.small_table_h=3 --set raster.small_table_index=triangle",
                            "--set raster.small_table_index_bits=0"}) {
    fs::path got_dir;
    run(t, "small_table", kFunctional + " " + shape, &got_dir);
    EXPECT_TRUE(frames(got_dir) == want) << shape;
  }
}

class RecordedTrace : public Frames, public ::testing::WithParamInterface<const char*> {};

TEST_P(RecordedTrace, IdenticalFrames) {
  expect_identical_frames(fs::path(GFXSIM_SOURCE_DIR) / "traces/recorded" / (std::string(GetParam()) + ".trace"),
                          kFunctional);
}

INSTANTIATE_TEST_SUITE_P(Raster, RecordedTrace, ::testing::Values("bunny", "demo", "gears", "piglit_tri"),
                         [](const auto& info) { return std::string(info.param); });

// Every recorded trace is covered by the list above.
TEST(RecordedTraces, AllAreListed) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(fs::path(GFXSIM_SOURCE_DIR) / "traces/recorded"))
    if (e.path().extension() == ".trace") found.push_back(e.path().stem().string());
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::string>{"bunny", "demo", "gears", "piglit_tri"}));
}

// Timed: the same frames, but the raster unit's work differs per algorithm.
TEST_F(Frames, TimedModeSameFramesOtherCycles) {
  const fs::path t = gen("timed", "random --size 200x150 --count 400");
  fs::path base_dir;
  const nlohmann::json base = run(t, "tiled", "--set sim.mode=timed", &base_dir);
  ASSERT_TRUE(base.contains("units")) << "not a timed report";
  const auto want = frames(base_dir);
  ASSERT_FALSE(want.empty());
  const double base_busy = base["units"]["raster"]["busy_cycles"].get<double>();
  EXPECT_GT(base_busy, 0);
  for (const char* a : kAlgorithms) {
    if (std::string(a) == "tiled") continue;
    fs::path got_dir;
    const nlohmann::json got = run(t, a, "--set sim.mode=timed", &got_dir);
    ASSERT_TRUE(got.contains("units")) << a;
    EXPECT_TRUE(frames(got_dir) == want) << a << ": frames differ from tiled";
    EXPECT_NE(got["units"]["raster"]["busy_cycles"].get<double>(), base_busy) << a << ": same raster cycles as tiled";
  }
}

// raster.line_algorithm = dda in a whole run: lines of every slope, 1 and 3
// pixels wide, are drawn by the DDA (none left to the GL rule), and the
// frame differs from GL's only in a few pixels.
TEST_F(Frames, DdaLinesInAWholeRun) {
  std::ostringstream t;
  t << "gfxtrace 1\nwindow 160 120\nglMatrixMode GL_PROJECTION\nglOrtho 0 160 0 120 -1 1\nglMatrixMode GL_MODELVIEW\n"
    << "glClearColor 0 0 0 1\nglClear GL_COLOR_BUFFER_BIT\nglColor3ub 255 255 255\n";
  for (int width : {1, 3}) {
    t << "glLineWidth " << width << "\nglBegin GL_LINES\n";
    for (int k = 0; k < 24; ++k) {
      const double a = k * 2 * M_PI / 24;
      t << "glVertex2f " << 80 + 10 * std::cos(a) << " " << 60 + 10 * std::sin(a) << "\nglVertex2f "
        << 80 + 55 * std::cos(a) << " " << 60 + 55 * std::sin(a) << "\n";
    }
    t << "glEnd\n";
  }
  t << "present\n";
  const fs::path trace = dir() / "lines.gtr";
  std::ofstream(trace) << t.str();
  fs::path gl_dir, dda_dir;
  const nlohmann::json gl = run(trace, "tiled", kFunctional, &gl_dir);
  const nlohmann::json dda = run(trace, "tiled", kFunctional + " --set raster.line_algorithm=dda", &dda_dir);
  ASSERT_TRUE(gl.contains("total") && dda.contains("total"));
  EXPECT_EQ(total(dda, "raster.dda_lines"), 48u);
  EXPECT_EQ(total(dda, "raster.dda_fallbacks"), 0u);
  EXPECT_FALSE(gl.at("total").contains("raster.dda_lines"));
  const double g = static_cast<double>(total(gl, "raster.fragments")), d = static_cast<double>(total(dda, "raster.fragments"));
  EXPECT_GT(g, 2000);
  EXPECT_NEAR(d, g, 0.05 * g) << "one pixel per column, as GL's diamond exit";
}

// The small table's counters: in report.json's total and in report.txt,
// in both modes; the hit rate and the fallbacks add up to the triangles
// the rasterizer received, the memory is the 8x8 edge table's.
TEST_F(Frames, ReportHoldsTheTableCounters) {
  const fs::path t = gen("counters", "random --size 200x150 --count 300");
  for (const char* mode : {"functional", "timed"}) {
    fs::path out;
    const nlohmann::json j = run(t, "small_table", std::string("--set sim.mode=") + mode, &out);
    ASSERT_TRUE(j.contains("total")) << mode;
    const uint64_t hits = total(j, "raster.table_lookups"), fallbacks = total(j, "raster.table_fallbacks");
    EXPECT_EQ(hits + fallbacks, total(j, "setup.triangles_out")) << mode;
    EXPECT_GT(hits, 0u) << mode;
    EXPECT_GT(fallbacks, 0u) << mode;
    EXPECT_EQ(total(j, "raster.table_hit_ppm"), hits * 1000000 / (hits + fallbacks)) << mode;
    EXPECT_EQ(total(j, "raster.table_bytes"), 1679616u) << mode << ": (9 * 2)^4 entries of 16 B";
    EXPECT_EQ(total(j, "raster.table_bytes_read"), 3 * 16 * hits) << mode;
    const std::string txt = read_file(out / "report.txt");
    for (const char* key : {"raster.table_lookups", "raster.table_fallbacks", "raster.table_hit_ppm", "raster.table_bytes"})
      EXPECT_NE(txt.find(key), std::string::npos) << mode << ": report.txt lacks " << key;
  }
  // Tiled reports no table.
  const nlohmann::json tiled = run(t, "tiled", kFunctional);
  EXPECT_FALSE(tiled.at("total").contains("raster.table_lookups"));
}

}  // namespace

namespace {

// A bad raster.* value is refused with exit status 2 and a message that
// names the key and what was expected.
TEST(RasterConfig, BadValuesAreRefused) {
  const fs::path trace = fs::path(GFXSIM_SOURCE_DIR) / "traces/recorded/demo.trace";
  const std::pair<const char*, const char*> cases[] = {
      {"raster.algorithm=scanline", "expected one of tiled edge_equation edge_walk small_table"},
      {"raster.line_algorithm=bresenham", "expected one of gl dda"},
      {"raster.small_table_w=9", "1..8"},
      {"raster.small_table_h=0", "1..8"},
      {"raster.small_table_index_bits=3", "0..2"},
      {"raster.small_table_index=vertex", "expected one of edge triangle"}};
  for (const auto& [set, expected] : cases) {
    const Result r = gfxsim("run " + trace.string() + " --out /nonexistent/never -q --set " + set);
    EXPECT_EQ(r.status, 2) << set << ":\n" << r.output;
    EXPECT_NE(r.output.find(std::string(set).substr(0, std::string(set).find('='))), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << set << ":\n" << r.output;
  }
}

}  // namespace
