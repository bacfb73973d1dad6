// Helpers of the antialiasing tests: run gfxsim on a trace with a mode's
// keys and read back a frame, tiny 2D traces of white shapes on black (so a
// pixel's value is 255 times its coverage under a box filter), and the RMSE
// of two frames. Built on the timed tests' subprocess helpers.
#pragma once

#include <string>
#include <vector>

#include "../timed/timed_test_util.h"
#include "image.h"

namespace gfx::aa_test {

using timed_test::gfxsim;
using timed_test::Result;
using timed_test::TempDir;
using timed_test::write_file;
namespace fs = std::filesystem;

// "--set raster.aa=MODE --set raster.samples=N" plus extra "key=value"s.
inline std::string mode_sets(const std::string& mode, int samples, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> kv = {"raster.aa=" + mode, "raster.samples=" + std::to_string(samples)};
  kv.insert(kv.end(), extra.begin(), extra.end());
  return timed_test::sets(kv);
}

// Frame `frame` of `gfxsim run trace` with `args`, in functional mode
// unless `args` set sim.mode (the last --set wins); an empty image (and a
// test failure) when the run fails.
inline Image render(const fs::path& trace, const std::string& args, const TempDir& dir, const std::string& tag,
                    int frame = 0) {
  const fs::path out = dir / tag;
  const Result r = gfxsim("run " + trace.string() + " --out " + out.string() + " -q --set sim.mode=functional" + args);
  EXPECT_EQ(r.status, 0) << "gfxsim run " << trace << args << ":\n" << r.output;
  if (r.status != 0) return {};
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return read_png((out / "frames" / name).string());
}

// A w x h window in pixel units with GL's y up, cleared to black, one frame
// of white polygons (each a GL_POLYGON of x, y pairs) and a present.
inline std::string white_polygons_trace(int w, int h, const std::vector<std::vector<double>>& polygons) {
  std::ostringstream t;
  t << timed_test::trace_header(w, h) << "glClearColor 0 0 0 1\nglClear GL_COLOR_BUFFER_BIT\nglColor3f 1 1 1\n";
  t.precision(17);
  for (const auto& p : polygons) {
    t << "glBegin GL_POLYGON\n";
    for (size_t i = 0; i + 1 < p.size(); i += 2) t << "glVertex2f " << p[i] << " " << p[i + 1] << "\n";
    t << "glEnd\n";
  }
  t << "present\n";
  return t.str();
}

// Coverage (0..1) of pixel (x, y) in GL window coordinates (y up: row 0 is
// the bottom), read from a top-first image's red channel.
inline double coverage_at(const Image& im, int x, int y_up) {
  return im.pixel(static_cast<uint32_t>(x), im.height - 1 - static_cast<uint32_t>(y_up))[0] / 255.0;
}

inline double total_coverage(const Image& im) {
  double s = 0;
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x) s += im.pixel(x, y)[0] / 255.0;
  return s;
}

inline double rmse(const Image& a, const Image& b) { return compare_images(a, b).rmse; }

}  // namespace gfx::aa_test
