// `gfxsim gen SCENE [FILE] -o OUT`: writes a synthetic scene (traces/gen) as a
// text or binary trace. Numbers are parsed here rather than by CLI11 so that
// every bad value gets one message in the same form, naming the option, and
// status 2. The trace is written to a temporary file beside OUT and renamed at
// the end, so a failure never leaves a half-written trace under OUT's name.
#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli.h"
#include "scenes.h"
#include "trace_io.h"

namespace gfx::cli {
namespace {

namespace fs = std::filesystem;

struct GenArgs {
  std::string scene, file, out, size = "640x480", seed = "1", count, frames = "1";
  bool quiet = false;
  CLI::Option* count_opt = nullptr;
};

// Bad command-line input: the message, without the "gfxsim gen: error: " prefix.
struct UsageError {
  std::string message;
};

uint64_t parse_uint(std::string_view option, const std::string& text, uint64_t hi) {
  uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec == std::errc::result_out_of_range || (ec == std::errc{} && v > hi))
    throw UsageError{fmt::format("{} {}: expected a whole number 0..{}", option, text, hi)};
  if (ec != std::errc{} || p != end)
    throw UsageError{fmt::format("{} {}: expected a whole number", option, text)};
  return v;
}

void parse_size(const std::string& text, gen::GenOptions& o) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    throw UsageError{fmt::format("--size {}: expected WIDTHxHEIGHT, e.g. 640x480", text)};
  // Anything above the limit is reported by gen::validate with the range.
  const auto side = [&](const std::string& s) {
    return static_cast<int>(parse_uint("--size", s, 1u << 30));
  };
  try {
    o.width = side(text.substr(0, x));
    o.height = side(text.substr(x + 1));
  } catch (const UsageError&) {
    throw UsageError{fmt::format("--size {}: expected WIDTHxHEIGHT, e.g. 640x480", text)};
  }
}

gen::GenOptions to_options(const GenArgs& a) {
  gen::GenOptions o;
  o.scene = a.scene;
  o.mesh_path = a.file;
  o.seed = parse_uint("--seed", a.seed, UINT64_MAX);
  parse_size(a.size, o);
  o.frames = static_cast<int>(parse_uint("--frames", a.frames, 1u << 30));
  const gen::SceneInfo* scene = gen::find_scene(a.scene);
  if (a.count_opt->count() > 0 && scene && !scene->count_means.empty())
    o.count = parse_uint("--count", a.count, UINT64_MAX);
  return o;
}

bool has_trace_extension(const fs::path& p) {
  return p.extension() == ".gtr" || p.extension() == ".gtrb";
}

// Counts calls and, on a terminal, shows a progress line once a run has
// taken more than a second.
class ProgressWriter : public trace::TraceWriter {
 public:
  ProgressWriter(trace::TraceWriter& inner, bool show) : inner_(inner), show_(show) {}
  void write(const trace::Call& call) override {
    inner_.write(call);
    if ((++calls_ & 0xFFFF) == 0 && show_) tick();
  }
  void finish() override {
    inner_.finish();
    if (shown_) std::fputs("\n", stderr);
  }
  uint64_t calls() const { return calls_; }

 private:
  void tick() {
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1)) return;
    std::fprintf(stderr, "\rgfxsim gen: %llu calls written", static_cast<unsigned long long>(calls_));
    shown_ = true;
  }
  trace::TraceWriter& inner_;
  bool show_, shown_ = false;
  uint64_t calls_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

fs::path temp_beside(const fs::path& out) {
  const std::string name = fmt::format(".{}.{}.tmp{}", out.filename().string(), ::getpid(),
                                       out.extension().string());
  return out.parent_path() / name;
}

int write_trace(const gen::GenOptions& opts, const fs::path& out, bool quiet) {
  const fs::path tmp = temp_beside(out);
  uint64_t calls = 0;
  try {
    auto writer = trace::create_trace_writer(tmp.string());
    ProgressWriter progress(*writer, !quiet && ::isatty(STDERR_FILENO));
    gen::generate(opts, progress);
    progress.finish();
    calls = progress.calls();
    writer.reset();
    fs::rename(tmp, out);
  } catch (const gen::GenError& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    std::fprintf(stderr, "gfxsim gen: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    std::fprintf(stderr, "gfxsim gen: error: cannot write %s: %s\n", out.c_str(), e.what());
    return kExitFailure;
  }
  if (!quiet) std::printf("gfxsim gen: wrote %s (%s, %llu calls)\n", out.c_str(),
                          opts.scene.c_str(), static_cast<unsigned long long>(calls));
  return kExitOk;
}

int run_gen(const GenArgs& a) {
  gen::GenOptions opts;
  try {
    opts = to_options(a);
    gen::validate(opts);
    if (!has_trace_extension(a.out))
      throw UsageError{fmt::format("-o {}: expected a .gtr (text) or .gtrb (binary) file name", a.out)};
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gfxsim gen: error: %s\n", e.message.c_str());
    return kExitBadInput;
  } catch (const gen::GenError& e) {
    std::fprintf(stderr, "gfxsim gen: error: %s\n", e.what());
    return kExitBadInput;
  }
  return write_trace(opts, a.out, a.quiet);
}

std::string scene_list() {
  std::string s = "Scenes (COUNT default and meaning):\n";
  for (const auto& sc : gen::scenes()) {
    const std::string count = sc.count_means.empty()
                                  ? "--count ignored"
                                  : fmt::format("{} {}", sc.default_count, sc.count_means);
    s += fmt::format("  {:<7} {}{}\n          [{}{}]\n", sc.name, sc.summary,
                     sc.takes_file ? " (needs FILE)" : "", count,
                     sc.uses_seed ? "; --seed changes it" : "");
  }
  s += "Same options, same bytes. 2D scenes put every vertex on the 1/256-pixel grid.";
  return s;
}

}  // namespace

void add_gen_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("gen", "write a synthetic test scene as a trace");
  auto args = std::make_shared<GenArgs>();
  cmd->add_option("scene", args->scene, "scene name (below)")->required();
  cmd->add_option("file", args->file, "mesh file (OBJ, PLY, OFF, 3DS...; mesh only)");
  cmd->add_option("-o,--output", args->out, "output trace: .gtr text or .gtrb binary")->required();
  cmd->add_option("--seed", args->seed, "random seed (random, tiny)")->capture_default_str();
  cmd->add_option("--size", args->size, "window WIDTHxHEIGHT, up to 16384x16384")
      ->capture_default_str();
  args->count_opt = cmd->add_option("--count", args->count, "the scene's size (below)");
  cmd->add_option("--frames", args->frames, "frames, each ending in `present`")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line, no summary");
  cmd->footer(scene_list());
  cmd->callback([args, &status] { status = run_gen(*args); });
}

}  // namespace gfx::cli
