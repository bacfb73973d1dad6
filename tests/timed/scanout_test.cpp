// What reaches the display: the --scanout log (a PNG per refresh and
// scanlines.csv, one row per active line per refresh, exactly one line
// period apart), tearing with vsync off and never with it on, and the
// configuration keys issue 4 requires.
#include <fmt/format.h>

#include <map>
#include <set>

#include "image.h"
#include "timed_test_util.h"

namespace gfx::timed_test {
namespace {

struct ScanLine {
  uint64_t refresh;
  int line;
  uint64_t sent_ps;
  int64_t fifo_bytes;
  uint64_t underruns;
};

// "123.456" ns -> 123456 ps, exactly (the log prints three decimals).
uint64_t ns_text_to_ps(const std::string& s) {
  const auto dot = s.find('.');
  EXPECT_NE(dot, std::string::npos) << s;
  EXPECT_EQ(s.size() - dot - 1, 3u) << s;
  return std::stoull(s.substr(0, dot)) * 1000 + std::stoull(s.substr(dot + 1));
}

std::vector<ScanLine> read_scanlines(const fs::path& csv) {
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "refresh,line,sent_ns,fifo_bytes,underruns");
  std::vector<ScanLine> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (f.size() != 5) {
      ADD_FAILURE() << "bad scanline row: " << line;
      continue;
    }
    out.push_back({std::stoull(f[0]), std::stoi(f[1]), ns_text_to_ps(f[2]), std::stoll(f[3]), std::stoull(f[4])});
  }
  return out;
}

// The pixel period the display timings give, computed here from the
// configuration: refresh_hz * htotal * vtotal pixels per second, rounded to ps.
uint64_t pixel_ps(const nlohmann::json& j) {
  const double hz = config_num(j, "display", "refresh_hz");
  const double pixels = static_cast<double>(j["video"]["htotal"].get<int>()) * j["video"]["vtotal"].get<int>();
  return static_cast<uint64_t>(std::llround(1e12 / (hz * pixels)));
}

TEST(Scanout, LogHasOneRowPerActiveLinePerRefreshOneLinePeriodApart) {
  TempDir dir("scanout");
  write_file(dir / "t.gtr", lines_points_trace(96, 40, 3));
  // Odd porches, so that a line or refresh length from the wrong terms shows.
  const auto j = run_report(dir / "t.gtr", dir / "out",
                            " --scanout " + (dir / "scan").string() +
                                sets({"display.h_front_porch=5", "display.h_sync=7", "display.h_back_porch=11",
                                      "display.v_front_porch=3", "display.v_sync=2", "display.v_back_porch=13",
                                      "display.refresh_hz=120"}));
  ASSERT_TRUE(j.contains("video"));
  const auto& v = j["video"];
  const int w = 96, h = 40;
  ASSERT_EQ(v["htotal"].get<int>(), w + 5 + 7 + 11);
  ASSERT_EQ(v["vtotal"].get<int>(), h + 3 + 2 + 13);
  const uint64_t line_ps = pixel_ps(j) * static_cast<uint64_t>(w + 23);
  const uint64_t refresh_ps = line_ps * static_cast<uint64_t>(h + 18);
  const uint64_t refreshes = v["refreshes"].get<uint64_t>();
  ASSERT_GE(refreshes, 3u);

  const std::vector<ScanLine> log = read_scanlines(dir / "scan/scanlines.csv");
  ASSERT_EQ(log.size(), refreshes * h) << "one row per active line per refresh";
  uint64_t underruns = 0;
  for (size_t i = 0; i < log.size(); ++i) {
    const ScanLine& s = log[i];
    EXPECT_EQ(s.refresh, i / h);
    EXPECT_EQ(s.line, static_cast<int>(i % h));
    EXPECT_GE(s.fifo_bytes, 0);
    EXPECT_LE(s.fifo_bytes, config_num(j, "display", "fifo_bytes"));
    underruns += s.underruns;
    if (i == 0) continue;
    // Within a refresh one line apart; across refreshes, the blanking lines too.
    const uint64_t expected = s.line == 0 ? line_ps * (h + 18 - (h - 1)) : line_ps;
    EXPECT_EQ(s.sent_ps - log[i - 1].sent_ps, expected) << "row " << i;
    if (s.line == 0) {
      EXPECT_EQ(s.sent_ps - log[i - h].sent_ps, refresh_ps) << "refresh " << s.refresh;
    }
  }
  EXPECT_EQ(underruns, v["underruns"].get<uint64_t>());
  // The refresh images: one per refresh, the window's size, and the last one
  // is the last frame (vsync on: whole frames only).
  std::set<std::string> pngs;
  for (const auto& e : fs::directory_iterator(dir / "scan"))
    if (e.path().extension() == ".png") pngs.insert(e.path().filename().string());
  ASSERT_EQ(pngs.size(), refreshes);
  for (uint64_t r = 0; r < refreshes; ++r) EXPECT_TRUE(pngs.count(fmt::format("refresh_{:05}.png", r))) << r;
  const Image last = read_png((dir / "scan" / fmt::format("refresh_{:05}.png", refreshes - 1)).string());
  EXPECT_EQ(last.width, static_cast<uint32_t>(w));
  EXPECT_EQ(last.height, static_cast<uint32_t>(h));
  EXPECT_TRUE(last == read_png((dir / "out/frames/frame_0002.png").string()));
}

// Frames each of one colour of their own, 12 of them, each about an eighth
// of a refresh to render (the ROP made slow), so that without vsync the
// swaps land mid-scan.
std::string colour_frames_trace(int frames) {
  std::string t = trace_header(64, 48) + "glDisable GL_BLEND\nglClearColor 0 0 0 1\n";
  for (int f = 0; f < frames; ++f) {
    t += "glClear GL_COLOR_BUFFER_BIT\n" + fmt::format("glColor3ub {} 100 200\n", 10 + 20 * f);
    for (int q = 0; q < 6; ++q) t += "glRectf 0 0 64 48\n";
    t += "present\n";
  }
  return t;
}

const std::string kSlowRop = sets({"rop.cycles_per_block=200", "display.refresh_hz=250"});

// The frame colours a refresh image shows (the never-written initial
// buffer, all zero, aside).
std::set<uint32_t> colours(const Image& img) {
  std::set<uint32_t> c;
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      const uint32_t v = (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
      if (v != 0) c.insert(v);
    }
  return c;
}

std::vector<Image> refreshes(const fs::path& dir) {
  std::vector<Image> out;
  for (int r = 0; fs::exists(dir / fmt::format("refresh_{:05}.png", r)); ++r)
    out.push_back(read_png((dir / fmt::format("refresh_{:05}.png", r)).string()));
  return out;
}

TEST(Scanout, VsyncOffShowsTearing) {
  TempDir dir("tear");
  write_file(dir / "t.gtr", colour_frames_trace(12));
  const auto j = run_report(dir / "t.gtr", dir / "out", kSlowRop + " --set display.vsync=false --scanout " + (dir / "scan").string());
  ASSERT_TRUE(j.contains("frames"));
  // The scene is what the test needs: frames faster than a refresh.
  const double refresh_us = 1e6 / num(j["video"]["refresh_hz"]);
  ASSERT_LT(num(j["frames"][1]["render_cycles"]) / num(j["gpu_clock_mhz"]), refresh_us / 2);
  int torn = 0;
  for (const Image& img : refreshes(dir / "scan")) torn += colours(img).size() > 1;
  EXPECT_GT(torn, 0) << "no refresh shows rows of two frames with vsync off";
  for (const auto& f : j["frames"]) EXPECT_LT(num(f["swapped_at_us"]) - num(f["rendered_at_us"]), 1e-3) << "swap at once";
}

TEST(Scanout, VsyncOnNeverTears) {
  TempDir dir("tear");
  write_file(dir / "t.gtr", colour_frames_trace(12));
  const auto j = run_report(dir / "t.gtr", dir / "out", kSlowRop + " --set display.vsync=true --scanout " + (dir / "scan").string());
  ASSERT_TRUE(j.contains("frames"));
  const std::vector<Image> imgs = refreshes(dir / "scan");
  ASSERT_GE(imgs.size(), 12u);
  std::set<uint32_t> seen;
  for (size_t r = 0; r < imgs.size(); ++r) {
    const auto c = colours(imgs[r]);
    EXPECT_LE(c.size(), 1u) << "refresh " << r << " shows " << c.size() << " frames";
    seen.insert(c.begin(), c.end());
  }
  EXPECT_EQ(seen.size(), 12u) << "every frame is shown";
  // Each kept frame is whole: one colour, its own.
  ASSERT_EQ(j["frames"].size(), 12u);
  for (size_t f = 0; f < 12; ++f) {
    const Image img = read_png((dir / "out" / j["frames"][f]["file"].get<std::string>()).string());
    const auto c = colours(img);
    ASSERT_EQ(c.size(), 1u) << "frame " << f;
    EXPECT_EQ(*c.begin() >> 24, 10 + 20 * f) << "frame " << f;
  }
}

// A window that changes size during a trace (glretrace grows its drawable at
// a larger glViewport; gfxsim's apitrace reader emits a new `window`): the
// frame buffer is re-mapped while the video controller may be mid-refresh.
// Every frame must reach the screen at its own size, equal to the functional
// path's, at both fidelities and with vsync on and off.
TEST(Scanout, WindowThatGrowsAndShrinksShowsEveryFrameAtItsSize) {
  TempDir dir("resize");
  std::string t = "gfxtrace 1\n";
  const int sizes[][2] = {{64, 48}, {64, 96}, {64, 96}, {200, 150}, {32, 20}, {300, 40}};
  for (size_t f = 0; f < std::size(sizes); ++f) {
    const int w = sizes[f][0], h = sizes[f][1];
    t += fmt::format("window {} {}\nglViewport 0 0 {} {}\nglScissor 0 0 {} {}\n", w, h, w, h, w, h);
    t += fmt::format("glClearColor {} 0.5 0 1\nglClear GL_COLOR_BUFFER_BIT\n", 0.1 * static_cast<double>(f));
    t += "glBegin GL_TRIANGLES\nglColor3f 1 1 1\nglVertex2f -1 -1\nglVertex2f 1 -1\nglVertex2f 0 1\nglEnd\npresent\n";
  }
  write_file(dir / "t.gtr", t);
  const auto func = run_report(dir / "t.gtr", dir / "func", sets({"sim.mode=functional"}));
  for (const std::string extra : {"", " --set display.vsync=false", " --set sim.fidelity=detailed"}) {
    const auto j = run_report(dir / "t.gtr", dir / "timed", extra);
    ASSERT_EQ(j["frames"].size(), std::size(sizes)) << extra;
    for (size_t f = 0; f < std::size(sizes); ++f) {
      const auto& fr = j["frames"][f];
      ASSERT_TRUE(fr["file"].is_string()) << "frame " << f << " never shown" << extra;
      const Image img = read_png((dir / "timed" / fr["file"].get<std::string>()).string());
      EXPECT_EQ(img.width, static_cast<uint32_t>(sizes[f][0])) << "frame " << f << extra;
      EXPECT_EQ(img.height, static_cast<uint32_t>(sizes[f][1])) << "frame " << f << extra;
      // Without vsync a frame's first showing may be torn (tested above).
      if (extra.find("vsync") != std::string::npos) continue;
      const Image ref = read_png((dir / "func" / func["frames"][f]["file"].get<std::string>()).string());
      EXPECT_TRUE(img == ref) << "frame " << f << " differs from the functional path" << extra;
    }
  }
}

TEST(Config, DumpListsTheKeysIssue4Requires) {
  const Result r = gfxsim("config dump");
  ASSERT_EQ(r.status, 0) << r.output;
  std::set<std::string> keys;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) keys.insert(line.substr(0, line.find(' ')));
  for (const char* k : {"bus.width_bytes", "bus.arbitration", "memory.frame_buffer", "display.refresh_hz",
                        "display.vsync", "sim.fidelity"})
    EXPECT_TRUE(keys.count(k)) << k << " missing from gfxsim config dump";
  // The choices of the enumerated keys, as the issue names them.
  EXPECT_NE(r.output.find("system|dedicated"), std::string::npos);
  EXPECT_NE(r.output.find("approx|detailed"), std::string::npos);
  EXPECT_NE(r.output.find("round_robin|fixed_priority|weighted"), std::string::npos);
}

}  // namespace
}  // namespace gfx::timed_test
