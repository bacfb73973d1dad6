#include <fmt/format.h>

#include <chrono>
#include <charconv>
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "config.h"
#include "report.h"
#include "run.h"

namespace gfx::cli {
namespace {

// "A-B", "A-" or "A" (frames are numbered from 0).
bool parse_frames(const std::string& s, uint64_t& first, uint64_t& last) {
  const auto num = [](std::string_view t, uint64_t& v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && p == t.data() + t.size() && !t.empty();
  };
  const auto dash = s.find('-');
  if (dash == std::string::npos) {
    if (!num(s, first)) return false;
    last = first;
    return true;
  }
  if (!num(std::string_view(s).substr(0, dash), first)) return false;
  const std::string_view rest = std::string_view(s).substr(dash + 1);
  if (rest.empty()) {
    last = std::numeric_limits<uint64_t>::max();
    return true;
  }
  return num(rest, last) && last >= first;
}

struct RunArgs {
  std::string trace, out, config_file, frames, timeline, scanout;
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_frames = false;
};

int run(const RunArgs& a) {
  RunOptions o;
  o.trace_path = a.trace;
  o.out_dir = a.out;
  o.quiet = a.quiet;
  o.write_frames = !a.no_frames;
  o.timeline_path = a.timeline;
  o.scanout_dir = a.scanout;
  if (!a.frames.empty() && !parse_frames(a.frames, o.first_frame, o.last_frame)) {
    std::cerr << fmt::format("gfxsim run: error: --frames {}: expected A-B, A- or A (frame numbers from 0, A <= B)\n",
                             a.frames);
    return kExitBadInput;
  }
  Config config;
  try {
    config = Config::load(a.config_file, a.sets);
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec || !std::filesystem::is_directory(a.out)) {
    std::cerr << fmt::format("gfxsim run: error: cannot create the output folder {}: {}\n", a.out, ec.message());
    return kExitFailure;
  }
  Diagnostics diag(a.quiet ? nullptr : &std::cerr);
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  try {
    if (config.sim.mode == "functional") {
      if (!a.timeline.empty() || !a.scanout.empty()) {
        std::cerr << "gfxsim run: error: --timeline and --scanout need sim.mode = timed\n";
        return kExitBadInput;
      }
      r = run_functional(o, config, diag);
    } else {
      r = run_timed(o, config, diag);
    }
  } catch (const trace::TraceError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gfxsim run: error: " << e.what() << "\n";
    return kExitFailure;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    write_report(a.out, build_report(r, config, diag));
  } catch (const std::exception& e) {
    std::cerr << "gfxsim run: error: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!r.error.empty()) std::cerr << r.error << "\n";
  if (!a.quiet) {
    const auto v = [&](const char* k) { auto it = r.total.find(k); return it == r.total.end() ? 0 : it->second.value; };
    std::cout << fmt::format("gfxsim: {} frames of {} ({}x{}) in {:.2f} s\n", r.frames.size(), a.trace, r.width,
                             r.height, secs);
    std::cout << fmt::format("  {} triangles rasterized, {} fragments, {} pixels written\n",
                             v("setup.triangles_out"), v("raster.fragments"), v("rop.pixels_written"));
    if (r.timing) {
      const TimingResult& t = *r.timing;
      std::string bottleneck;
      double best = -1;
      for (const UnitTiming& u : t.units)
        if (u.name != "video" && u.name != "cpu" && u.utilization > best) {
          best = u.utilization;
          bottleneck = u.name;
        }
      std::cout << fmt::format("  {:.0f} GPU cycles ({:.3f} ms simulated at {} MHz), busiest unit {} ({:.0f}%), "
                               "bus {:.0f}% busy, {} video underruns\n",
                               t.total_cycles, t.simulated_us / 1000, t.gpu_clock_mhz, bottleneck, 100 * best,
                               100 * t.buses[0].utilization, t.video.underruns);
    }
    std::cout << fmt::format("  report: {}/report.txt and report.json\n", a.out);
    if (!r.frames.empty()) std::cout << fmt::format("  frames: {}/frames/\n", a.out);
  }
  return r.error.empty() ? kExitOk : kExitBadInput;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "replay a trace: frames, report.json and report.txt in --out");
  cmd->add_option("trace", args->trace, "trace file (.gtr, .gtrb or apitrace .trace)")->required();
  cmd->add_option("--out,-o", args->out, "output folder")->required();
  cmd->add_option("--config", args->config_file, "TOML configuration file");
  cmd->add_option("--set", args->sets, "override one key: unit.key=value (repeatable)");
  cmd->add_option("--frames", args->frames, "frames to write: A-B, A- or A (from 0)");
  cmd->add_flag("--no-frames", args->no_frames, "write the report only, no PNG frames");
  cmd->add_option("--timeline", args->timeline, "write a Chrome trace-event JSON timeline (opens in Perfetto)");
  cmd->add_option("--scanout", args->scanout, "folder for every refresh's PNG and the scanline log");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress, warnings or summary");
  cmd->callback([args, &status] { status = run(*args); });
}

}  // namespace gfx::cli
