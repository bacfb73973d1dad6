// Helpers for the tests of the timed model that run build/gfxsim as a
// subprocess (SystemC elaborates one simulation per process): temporary
// folders, small hand-written traces, generated scenes, and report.json.
//
// Scenes are kept small (160x120, two frames) so that the whole folder runs
// in a few minutes on two cores; each test asserts something a bug in the
// model could break.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace gfx::timed_test {

namespace fs = std::filesystem;

inline constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

// A fresh folder under /tmp, removed when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    std::string tmpl = (fs::temp_directory_path() / ("gfx_timed_" + name + "_XXXXXX")).string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  fs::path operator/(const std::string& sub) const { return path_ / sub; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs GFXSIM_BINARY_DIR/gfxsim with `args` (paths here never hold spaces).
inline Result gfxsim(const std::string& args) {
  const std::string cmd = std::string("'") + GFXSIM_BINARY_DIR + "/gfxsim' " + args + " 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// " --set a=b --set c=d" from {"a=b", "c=d"}.
inline std::string sets(const std::vector<std::string>& kv) {
  std::string s;
  for (const std::string& x : kv) s += " --set " + x;
  return s;
}

inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_file(p)); }

// `gfxsim run TRACE --out OUT -q EXTRA`; fails the test on a non-zero status.
inline nlohmann::json run_report(const fs::path& trace, const fs::path& out, const std::string& extra = "") {
  const Result r = gfxsim("run " + trace.string() + " --out " + out.string() + " -q" + extra);
  EXPECT_EQ(r.status, 0) << "gfxsim run " << trace << extra << ":\n" << r.output;
  if (r.status != 0) return nlohmann::json::object();
  return read_json(out / "report.json");
}

// `gfxsim gen ARGS -o OUT`.
inline fs::path gen(const std::string& args, const fs::path& out) {
  const Result r = gfxsim("gen " + args + " -o " + out.string() + " -q");
  EXPECT_EQ(r.status, 0) << "gfxsim gen " << args << ":\n" << r.output;
  return out;
}

// ---- hand-written traces ----

// The start of a 2D trace: a window and an orthographic projection in pixels.
inline std::string trace_header(int w, int h) {
  return "gfxtrace 1\nwindow " + std::to_string(w) + " " + std::to_string(h) +
         "\nglMatrixMode GL_PROJECTION\nglOrtho 0 " + std::to_string(w) + " 0 " + std::to_string(h) +
         " -1 1\nglMatrixMode GL_MODELVIEW\n";
}

// Lines (1 and 3 px wide, strips and loops) and points (1 and 4 px), random
// positions and colours, `frames` frames.
inline std::string lines_points_trace(int w, int h, int frames, unsigned seed = 5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, w), uy(0, h);
  std::uniform_int_distribution<int> uc(0, 255);
  std::ostringstream t;
  t << trace_header(w, h);
  t.setf(std::ios::fixed);
  t.precision(3);
  for (int f = 0; f < frames; ++f) {
    t << "glClearColor 0 0 0 1\nglClear GL_COLOR_BUFFER_BIT\n";
    const std::pair<int, const char*> lines[] = {{1, "GL_LINES"}, {3, "GL_LINE_STRIP"}, {1, "GL_LINE_LOOP"}};
    for (const auto& [width, mode] : lines) {
      t << "glLineWidth " << width << "\nglBegin " << mode << "\n";
      for (int i = 0; i < 40; ++i)
        t << "glColor3ub " << uc(rng) << " " << uc(rng) << " " << uc(rng) << "\nglVertex2f " << ux(rng) << " "
          << uy(rng) << "\n";
      t << "glEnd\n";
    }
    for (int size : {1, 4}) {
      t << "glPointSize " << size << "\nglBegin GL_POINTS\n";
      for (int i = 0; i < 60; ++i) t << "glColor3ub " << uc(rng) << " 255 0\nglVertex2f " << ux(rng) << " " << uy(rng) << "\n";
      t << "glEnd\n";
    }
    t << "present\n";
  }
  return t.str();
}

// `quads` full-screen flat quads per frame after a clear, each frame in its
// own colours; with `blend` the quads are alpha-blended (the ROP reads the
// destination), with `depth` they are depth-tested (and depth is cleared).
struct QuadScene {
  int width = 160, height = 120, frames = 2, quads = 6;
  bool blend = false, depth = false;
};

inline std::string quads_trace(const QuadScene& s) {
  std::ostringstream t;
  t << trace_header(s.width, s.height);
  t << (s.blend ? "glEnable GL_BLEND\nglBlendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA\n" : "glDisable GL_BLEND\n");
  t << (s.depth ? "glEnable GL_DEPTH_TEST\nglDepthFunc GL_LEQUAL\n" : "glDisable GL_DEPTH_TEST\n");
  for (int f = 0; f < s.frames; ++f) {
    t << "glClearColor " << (f % 10) / 10.0 << " 0.5 " << (f % 3) / 3.0 << " 1\n";
    t << "glClear " << (s.depth ? "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT" : "GL_COLOR_BUFFER_BIT") << "\n";
    for (int q = 0; q < s.quads; ++q)
      t << "glColor4ub " << (37 * q + 11 * f) % 256 << " " << (200 - 20 * q) % 256 << " " << (f * 23) % 256
        << " 128\nglRectf 0 0 " << s.width << " " << s.height << "\n";
    t << "present\n";
  }
  return t.str();
}

// ---- report.json ----

inline double num(const nlohmann::json& j) { return j.get<double>(); }

// A key of the configuration the run used, as the report copies it.
inline double config_num(const nlohmann::json& report, const std::string& unit, const std::string& key) {
  return report.at("config").at(unit).at(key).get<double>();
}

// Cycles of a clock of `mhz` in the whole simulated time.
inline double total_cycles_at(const nlohmann::json& report, double mhz) {
  return num(report.at("total").at("simulated_us")) * mhz;
}

// Sum of a per-frame counter over the report's frames.
inline uint64_t frame_stat(const nlohmann::json& frame, const std::string& key) {
  return frame.at("stats").value(key, uint64_t{0});
}

// The relative tolerance for figures that are sums of doubles in the report.
inline double close_tol(double v) { return 1e-9 * std::max(1.0, std::fabs(v)) + 1e-6; }

}  // namespace gfx::timed_test
