// gfx_osmesa_replay: replays a gfxsim trace on Mesa (OSMesa, llvmpipe) and
// writes every presented frame as DIR/frame_NNNN.png, top scanline first -
// the reference that gfxsim's frames are compared with. `--bench N` instead
// replays the in-memory trace N times, each on a fresh context, and prints
// the time per frame (everything between two presents, ended by glFinish).
// Exit status: 0 ok, 2 bad input (trace or command line), 1 other failure.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include "reference_renderer.h"
#include "replay_timing.h"
#include "trace_io.h"

namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitBadInput = 2;

struct FrameRange {
  uint64_t first = 0, last = UINT64_MAX;  // inclusive
  bool contains(uint64_t f) const { return f >= first && f <= last; }
};

// "A-B" or "A": zero-based frame indices, inclusive.
std::optional<FrameRange> parse_frames(const std::string& s) {
  const auto number = [](const std::string& t, uint64_t& out) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoull(t);
    return true;
  };
  FrameRange r;
  const auto dash = s.find('-');
  if (dash == std::string::npos) {
    if (!number(s, r.first)) return std::nullopt;
    r.last = r.first;
  } else if (!number(s.substr(0, dash), r.first) || !number(s.substr(dash + 1), r.last) || r.last < r.first) {
    return std::nullopt;
  }
  return r;
}

std::string frame_path(const std::filesystem::path& dir, uint64_t index) {
  return (dir / fmt::format("frame_{:04d}.png", index)).string();
}

int replay_to_files(const std::string& trace_path, const std::filesystem::path& out, FrameRange frames,
                    bool quiet) {
  auto reader = gfx::trace::open_trace(trace_path);
  std::filesystem::create_directories(out);
  gfx::ref::ReferenceRenderer renderer({trace_path, reader->format()});
  gfx::trace::Call call;
  uint64_t presented = 0, written = 0;
  while (presented <= frames.last && reader->next(call)) {
    if (!renderer.execute(call)) continue;
    if (frames.contains(presented)) {
      gfx::write_png(frame_path(out, presented), renderer.frame());
      ++written;
    }
    ++presented;
  }
  if (!quiet)
    std::printf("gfx_osmesa_replay: %llu frame(s) written to %s (%s)\n", (unsigned long long)written,
                out.string().c_str(), renderer.gl_renderer().c_str());
  return kExitOk;
}

std::vector<gfx::trace::Call> read_all(const std::string& trace_path, gfx::trace::TraceFormat& format) {
  auto reader = gfx::trace::open_trace(trace_path);
  format = reader->format();
  std::vector<gfx::trace::Call> calls;
  gfx::trace::Call call;
  while (reader->next(call)) calls.push_back(std::move(call));
  return calls;
}

void print_row(const char* label, const std::vector<double>& ms) {
  if (ms.empty()) return;
  const double med = gfx::ref::median(ms);
  std::printf("%-20s %8zu %12.3f %10.3f %10.3f %12.1f\n", label, ms.size(), med,
              *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()),
              med > 0 ? 1000.0 / med : 0.0);
}

int bench(const std::string& trace_path, int replays) {
  gfx::trace::TraceFormat format{};
  const auto calls = read_all(trace_path, format);
  // The first frame of each replay runs on a fresh context and so includes
  // llvmpipe's shader compilation: it is reported apart.
  std::vector<double> all_ms, first_ms, later_ms;
  std::string renderer_name;
  size_t frames_per_replay = 0;
  for (int rep = 0; rep < replays; ++rep) {
    const gfx::ref::ReplayTiming t = gfx::ref::time_replay(calls, {trace_path, format});
    if (t.frame_ms.empty()) {
      std::fprintf(stderr, "%s: error: the trace presents no frame, nothing to time\n", trace_path.c_str());
      return kExitBadInput;
    }
    all_ms.insert(all_ms.end(), t.frame_ms.begin(), t.frame_ms.end());
    first_ms.push_back(t.frame_ms.front());
    later_ms.insert(later_ms.end(), t.frame_ms.begin() + 1, t.frame_ms.end());
    frames_per_replay = t.frame_ms.size();
    renderer_name = t.gl_renderer;
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("trace %s: %d replays of %zu frames\nrenderer %s, LP_NUM_THREADS=%s\n", trace_path.c_str(), replays,
              frames_per_replay, renderer_name.c_str(), threads ? threads : "(unset)");
  std::printf("%-20s %8s %12s %10s %10s %12s\n", "frames", "count", "median ms", "min ms", "max ms",
              "median fps");
  print_row("all", all_ms);
  print_row("first of a replay", first_ms);
  print_row("after the first", later_ms);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replay a gfxsim trace on Mesa llvmpipe (OSMesa) and write the reference frames."};
  std::string trace_path, out_dir, frames_text;
  bool quiet = false;
  int bench_replays = 0;
  app.add_option("TRACE", trace_path, "trace file (.gtr, .gtrb)")->required();
  auto* out_opt = app.add_option("--out", out_dir, "write DIR/frame_NNNN.png for every presented frame");
  auto* frames_opt = app.add_option("--frames", frames_text, "only frames A-B (zero-based, inclusive), or one frame A");
  app.add_flag("--quiet", quiet, "print nothing on success");
  auto* bench_opt = app.add_option("--bench", bench_replays, "replay N times in memory and print the time per frame")
                        ->check(CLI::Range(1, 1000000));
  bench_opt->excludes(out_opt)->excludes(frames_opt);
  try {
    app.parse(argc, argv);
    if (!*bench_opt && !*out_opt) throw CLI::RequiredError("--out (or --bench N)");
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  FrameRange frames;
  if (*frames_opt) {
    const auto r = parse_frames(frames_text);
    if (!r) {
      std::fprintf(stderr, "gfx_osmesa_replay: error: --frames %s: expected A-B or A (zero-based frame numbers, A <= B)\n",
                   frames_text.c_str());
      return kExitBadInput;
    }
    frames = *r;
  }
  try {
    if (bench_replays > 0) return bench(trace_path, bench_replays);
    return replay_to_files(trace_path, out_dir, frames, quiet);
  } catch (const gfx::trace::TraceError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gfx_osmesa_replay: error: %s\n", e.what());
    return kExitFailure;
  }
}
