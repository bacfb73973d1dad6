// Speed of gfxsim's functional path next to Mesa llvmpipe on one thread
// (issue 3): the same in-memory traces (the glmark2 bunny, lit, and the
// fill scene, both 1280x720) replayed R times each way in one process run,
// gfxsim and llvmpipe replays interleaved so that machine load touches both
// alike. A frame's time is everything between two presents (the trace's
// calls, rasterization, and for llvmpipe the glFinish). The first frame of
// each replay is left out on both sides: it holds llvmpipe's shader
// compilation (each llvmpipe replay is on a fresh context, as
// gfx_osmesa_replay --bench does) and gfxsim's buffer allocation. Nothing is
// written to disk.
//
// Prints, per scene: median ms/frame of each, in process CPU time (all
// threads; what counts on a shared, loaded machine) and in wall-clock time,
// their ratios, and gfxsim's triangles/s and shaded fragments/s
// (setup.triangles_out and fragment.fragments_shaded per frame, over the
// median CPU time per frame).
//
// Usage: functional_bench [--replays R] [--frames F] [--mesh FILE]
// Google Benchmark flags (--benchmark_*, passed by scripts/bench.sh) are
// accepted and ignored: this is a paired comparison, not a microbenchmark.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <utility>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.h"
#include "functional_pipeline.h"
#include "gl_frontend.h"
#include "golden_compare.h"
#include "reference_renderer.h"
#include "replay_timing.h"  // gfx::ref::median

namespace {

using gfx::trace::Call;

struct Options {
  int replays = 7;
  int frames = 8;
  std::string mesh = gfx::golden::kBunnyPath;
};

// Wall-clock and process CPU time (all threads: llvmpipe rasterizes on its
// own thread) since the last lap.
class FrameTimer {
 public:
  FrameTimer() { restart(); }
  void restart() { last_wall_ = wall_ms(), last_cpu_ = cpu_ms(); }
  std::pair<double, double> lap() {
    const double w = wall_ms(), c = cpu_ms();
    const std::pair<double, double> d{w - last_wall_, c - last_cpu_};
    last_wall_ = w;
    last_cpu_ = c;
    return d;
  }

 private:
  static double wall_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  static double cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
  }
  double last_wall_ = 0, last_cpu_ = 0;
};

struct Samples {
  std::vector<double> wall_ms, cpu_ms;  // measured frames
  std::vector<double> triangles, fragments;  // gfxsim only: per measured frame
  void add(std::pair<double, double> t) {
    wall_ms.push_back(t.first);
    cpu_ms.push_back(t.second);
  }
};

// 1.33e6 -> "1.33 M": rates of very different sizes in one column.
std::string si(double v) {
  static constexpr const char* kPrefix[] = {"", " k", " M", " G"};
  int p = 0;
  while (v >= 1000 && p < 3) {
    v /= 1000;
    ++p;
  }
  return fmt::format("{:.3g}{}", v, kPrefix[p]);
}

void replay_gfxsim(const std::vector<Call>& calls, Samples& s) {
  gfx::FunctionalPipeline pipeline;
  gfx::Diagnostics diag;
  uint64_t frame = 0, tris_before = 0, frags_before = 0;
  FrameTimer timer;
  pipeline.set_frame_callback([&](const gfx::ColorSurface&, uint64_t) {
    const auto t = timer.lap();
    const gfx::PipelineStats st = pipeline.stats();
    if (frame++ > 0) {
      s.add(t);
      s.triangles.push_back(double(st.setup.triangles_out - tris_before));
      s.fragments.push_back(double(st.fragment.fragments_shaded - frags_before));
    }
    tris_before = st.setup.triangles_out;
    frags_before = st.fragment.fragments_shaded;
    timer.restart();  // the stats query is not the frame's work
  });
  gfx::GlFrontEnd fe(pipeline, diag, "<bench>", gfx::trace::TraceFormat::Text);
  for (const Call& c : calls) fe.execute(c);
}

// As gfx::ref::time_replay (a fresh context per replay, its creation not
// timed), with CPU time besides wall-clock time.
void replay_llvmpipe(const std::vector<Call>& calls, Samples& s) {
  gfx::ref::ReferenceRenderer renderer;
  uint64_t frame = 0;
  FrameTimer timer;
  for (const Call& c : calls) {
    if (!renderer.execute(c, /*borrow_data=*/true)) continue;
    const auto t = timer.lap();
    if (frame++ > 0) s.add(t);
  }
}

struct Scene {
  std::string name;
  gfx::gen::GenOptions gen;
};

void run_scene(const Scene& scene, const Options& opt) {
  const std::vector<Call> calls = gfx::golden::record_scene(scene.gen);
  Samples g, m;
  for (int r = 0; r < opt.replays; ++r) {
    replay_gfxsim(calls, g);
    replay_llvmpipe(calls, m);
  }
  using gfx::ref::median;
  const double g_cpu = median(g.cpu_ms), m_cpu = median(m.cpu_ms);
  const double g_wall = median(g.wall_ms), m_wall = median(m.wall_ms);
  const double tris = median(g.triangles), frags = median(g.fragments);
  std::printf("| %s | %dx%d | %zu + %zu | %.2f | %.2f | **%.2f** | %.2f | %.2f | %.2f | %.0f | %s | %.0f | %s |\n",
              scene.name.c_str(), scene.gen.width, scene.gen.height, g.cpu_ms.size(), m.cpu_ms.size(), g_cpu, m_cpu,
              g_cpu / m_cpu, g_wall, m_wall, g_wall / m_wall, tris, si(tris / (g_cpu / 1e3)).c_str(), frags,
              si(frags / (g_cpu / 1e3)).c_str());
  std::fflush(stdout);
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a.starts_with("--benchmark_")) continue;
    const bool has_value = i + 1 < argc;
    if (a == "--replays" && has_value) {
      o.replays = std::atoi(argv[++i]);
    } else if (a == "--frames" && has_value) {
      o.frames = std::atoi(argv[++i]);
    } else if (a == "--mesh" && has_value) {
      o.mesh = argv[++i];
    } else {
      std::fprintf(stderr, "functional_bench: error: unexpected argument '%s' "
                           "(usage: functional_bench [--replays R] [--frames F] [--mesh FILE])\n", argv[i]);
      return false;
    }
  }
  if (o.replays < 1 || o.replays > 1000 || o.frames < 2 || o.frames > 1000) {
    std::fprintf(stderr, "functional_bench: error: --replays must be 1..1000 and --frames 2..1000\n");
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) return 2;
  // Before the first context: llvmpipe reads it when the screen is created.
  setenv("LP_NUM_THREADS", "1", 1);
  if (!std::filesystem::exists(opt.mesh)) {
    std::fprintf(stderr, "functional_bench: error: %s: no such mesh (Debian package glmark2-data)\n", opt.mesh.c_str());
    return 2;
  }
  const auto options = [&](const char* scene) {
    gfx::gen::GenOptions o;
    o.scene = scene;
    o.width = 1280;
    o.height = 720;
    o.frames = opt.frames;
    return o;
  };
  gfx::gen::GenOptions bunny = options("mesh"), fill = options("fill");
  bunny.mesh_path = opt.mesh;
  fill.count = 8;
  try {
    gfx::ref::ReferenceRenderer probe;
    probe.execute(gfx::trace::make_call(gfx::trace::CallId::window, {1, 1}));
    std::printf("gfxsim functional path vs %s, LP_NUM_THREADS=1; %d replays x %d frames, first frame of each "
                "replay left out; medians\n\n",
                probe.gl_renderer().c_str(), opt.replays, opt.frames);
    std::printf("| scene | size | frames timed (gfxsim + llvmpipe) | gfxsim CPU ms/frame | llvmpipe CPU ms/frame "
                "| ratio (CPU) | gfxsim wall ms/frame | llvmpipe wall ms/frame | ratio (wall) "
                "| gfxsim triangles/frame | gfxsim triangles/s (CPU) | gfxsim fragments/frame "
                "| gfxsim fragments/s (CPU) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    run_scene({"mesh bunny", bunny}, opt);
    run_scene({"fill 8 quads", fill}, opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "functional_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
