// Helpers shared by the model tests: temporary folders, files, running the
// gfxsim binary as a user would.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace gfx::test {

inline std::filesystem::path temp_dir(const std::string& name) {
  static std::mt19937_64 rng(std::random_device{}());
  auto p = std::filesystem::temp_directory_path() / ("gfxsim_" + name + "_" + std::to_string(rng()));
  std::filesystem::create_directories(p);
  return p;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Result {
  int status;
  std::string out;  // stdout and stderr together
};

// Runs build/gfxsim with `args` (already shell-quoted where needed).
inline Result run_gfxsim(const std::string& args) {
  const std::string cmd = std::string(GFXSIM_BINARY_DIR) + "/gfxsim " + args + " 2>&1";
  Result r{0, {}};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// A small trace: a 64x48 window, one smooth triangle and one flat quad per
// frame, `frames` frames.
inline std::string small_trace(int frames) {
  std::string t = "gfxtrace 1\nwindow 64 48\nglMatrixMode GL_PROJECTION\nglOrtho 0 64 0 48 -1 1\n"
                  "glMatrixMode GL_MODELVIEW\n";
  for (int f = 0; f < frames; ++f) {
    t += "glClearColor 0 0 0.25 1\nglClear GL_COLOR_BUFFER_BIT\n";
    t += "glBegin GL_TRIANGLES\nglColor3f 1 0 0\nglVertex2f 4 4\nglColor3f 0 1 0\nglVertex2f 60 8\n"
         "glColor3f 0 0 1\nglVertex2f 30 44\nglEnd\n";
    t += "glShadeModel GL_FLAT\nglColor3ub 200 200 0\nglRectf " + std::to_string(2 + f) + " 2 10 10\n";
    t += "glShadeModel GL_SMOOTH\npresent\n";
  }
  return t;
}

}  // namespace gfx::test
