// Speed of gfxsim's functional path next to Mesa llvmpipe on one thread
// (issue 3): the same in-memory traces (the glmark2 bunny, lit, and the
// fill scene, both 1280x720) replayed R times each way in one process run,
// gfxsim and llvmpipe replays interleaved so that machine load touches both
// alike. A frame's time is everything between two presents (the trace's
// calls, rasterization, and for llvmpipe the glFinish). The first frame of
// each replay is left out on both sides: it holds llvmpipe's shader
// compilation (each llvmpipe replay is on a fresh context, through
// gfx::ref::time_replay as gfx_osmesa_replay --bench) and gfxsim's buffer
// allocation. Nothing is written to disk.
//
// Prints, per scene: median ms/frame of each, their ratio, and gfxsim's
// triangles/s and shaded fragments/s (setup.triangles_out and
// fragment.fragments_shaded per frame, over the median frame time).
//
// Usage: functional_bench [--replays R] [--frames F] [--mesh FILE]
// Google Benchmark flags (--benchmark_*, passed by scripts/bench.sh) are
// accepted and ignored: this is a paired comparison, not a microbenchmark.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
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
#include "replay_timing.h"

namespace {

using Clock = std::chrono::steady_clock;
using gfx::trace::Call;

struct Options {
  int replays = 7;
  int frames = 8;
  std::string mesh = gfx::golden::kBunnyPath;
};

struct Samples {
  std::vector<double> ms;            // measured frames' times
  std::vector<double> triangles;     // gfxsim only: per measured frame
  std::vector<double> fragments;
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

double ms_since(Clock::time_point& last) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - last).count();
  last = now;
  return ms;
}

void replay_gfxsim(const std::vector<Call>& calls, Samples& s) {
  gfx::FunctionalPipeline pipeline;
  gfx::Diagnostics diag;
  uint64_t frame = 0, tris_before = 0, frags_before = 0;
  auto last = Clock::now();
  pipeline.set_frame_callback([&](const gfx::ColorSurface&, uint64_t) {
    const double ms = ms_since(last);
    const gfx::PipelineStats st = pipeline.stats();
    if (frame++ > 0) {
      s.ms.push_back(ms);
      s.triangles.push_back(double(st.setup.triangles_out - tris_before));
      s.fragments.push_back(double(st.fragment.fragments_shaded - frags_before));
    }
    tris_before = st.setup.triangles_out;
    frags_before = st.fragment.fragments_shaded;
    last = Clock::now();  // the stats query is not the frame's work
  });
  gfx::GlFrontEnd fe(pipeline, diag, "<bench>", gfx::trace::TraceFormat::Text);
  for (const Call& c : calls) fe.execute(c);
}

void replay_llvmpipe(const std::vector<Call>& calls, Samples& s) {
  const gfx::ref::ReplayTiming t = gfx::ref::time_replay(calls, {});
  s.ms.insert(s.ms.end(), t.frame_ms.begin() + std::min<size_t>(1, t.frame_ms.size()), t.frame_ms.end());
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
  const double g_ms = median(g.ms), m_ms = median(m.ms);
  const double tris = median(g.triangles), frags = median(g.fragments);
  std::printf("| %s | %dx%d | %zu + %zu | %.2f | %.2f | %.2f | %.0f | %s | %.0f | %s |\n", scene.name.c_str(),
              scene.gen.width, scene.gen.height, g.ms.size(), m.ms.size(), g_ms, m_ms, g_ms / m_ms, tris,
              si(tris / (g_ms / 1e3)).c_str(), frags, si(frags / (g_ms / 1e3)).c_str());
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
    std::printf("| scene | size | frames timed (gfxsim + llvmpipe) | gfxsim ms/frame | llvmpipe ms/frame "
                "| ratio gfxsim/llvmpipe | gfxsim triangles/frame | gfxsim triangles/s | gfxsim fragments/frame "
                "| gfxsim fragments/s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    run_scene({"mesh bunny", bunny}, opt);
    run_scene({"fill 8 quads", fill}, opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "functional_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
