// `gfxsim trace info TRACE [--json]` and `gfxsim trace convert IN OUT`.
// Both stream the trace once; a progress line appears on a terminal for runs
// over a second. Bad input exits 2 with the reader's FILE:LINE:COL message,
// an output that cannot be written exits 1.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <nlohmann/json.hpp>

#include "config.h"
#include "triangle_sizes.h"
#include <string>

#include "cli.h"
#include "trace_io.h"
#include "trace_stats.h"

namespace gfx::cli {
namespace {

namespace fs = std::filesystem;
using trace::Call;
using trace::TraceError;
using trace::TraceReader;

std::string_view format_name(trace::TraceFormat f) {
  switch (f) {
    case trace::TraceFormat::Text: return "text";
    case trace::TraceFormat::Binary: return "binary";
    case trace::TraceFormat::Apitrace: return "apitrace";
  }
  return "?";
}

std::string human_bytes(uint64_t n) {
  if (n < 1024) return fmt::format("{} B", n);
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(n);
  int u = -1;
  while (v >= 1024 && u < 3) {
    v /= 1024;
    ++u;
  }
  return fmt::format("{:.1f} {}", v, units[u]);
}

// "\r..." on stderr when it is a terminal and the run has taken over a second.
class Progress {
 public:
  Progress(const TraceReader& reader, std::string_view verb, bool quiet)
      : reader_(reader), verb_(verb), enabled_(!quiet && ::isatty(2) == 1),
        start_(Clock::now()), last_(start_) {}
  ~Progress() {
    if (shown_) std::fputs("\r\033[K", stderr);
  }
  void tick() {
    if (!enabled_ || (++calls_ & 0xFFFF) != 0) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    const uint64_t size = reader_.file_size(), done = reader_.bytes_consumed();
    if (size > 0)
      std::fprintf(stderr, "\r%s: %3.0f%% (%s of %s)\033[K", verb_.c_str(), 100.0 * done / size,
                   human_bytes(done).c_str(), human_bytes(size).c_str());
    else
      std::fprintf(stderr, "\r%s: %s\033[K", verb_.c_str(), human_bytes(done).c_str());
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  const TraceReader& reader_;
  std::string verb_;
  bool enabled_;
  Clock::time_point start_, last_;
  uint64_t calls_ = 0;
  bool shown_ = false;
};

struct InfoOptions {
  std::string path;
  bool json = false;
  bool quiet = false;
};

struct ConvertOptions {
  std::string in, out;
  bool quiet = false;
};

nlohmann::ordered_json info_json(const TraceReader& r, const trace::TraceStats& s) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["trace"] = r.path();
  j["format"] = format_name(r.format());
  j["size_bytes"] = r.file_size();
  if (const auto w = s.first_window()) j["window"] = {{"width", w->first}, {"height", w->second}};
  else j["window"] = nullptr;
  j["frames"] = s.frames();
  j["calls"] = s.calls();
  const auto& t = s.drawn();
  j["vertices"] = t.vertices();
  j["primitives"] = {{"triangles", t.triangles()}, {"lines", t.lines()}, {"points", t.points()}};
  ordered_json modes = ordered_json::array();
  for (size_t row = 0; row < trace::PrimitiveTally::kRows; ++row) {
    const auto& m = t.rows[row];
    if (m.batches == 0) continue;
    modes.push_back({{"mode", trace::tally_row_name(row)}, {"batches", m.batches},
                     {"vertices", m.vertices}, {"primitives", m.primitives},
                     {"unit", trace::tally_row_unit(row)}});
  }
  j["primitives_by_mode"] = modes;
  ordered_json calls = ordered_json::array();
  for (const auto& [name, n] : s.calls_by_count()) calls.push_back({{"name", name}, {"count", n}});
  j["calls_by_name"] = calls;
  j["data_blocks"] = {{"count", s.data_blocks()}, {"bytes", s.data_bytes()}};
  ordered_json unmodelled = ordered_json::array();
  for (const auto& [name, n] : s.unmodelled_by_count()) unmodelled.push_back({{"name", name}, {"count", n}});
  j["unmodelled"] = unmodelled;
  j["display_lists"] = {{"compiled", s.lists_compiled()},
                        {"executions", s.list_executions()},
                        {"unresolved_glCallLists", s.unresolved_call_lists()}};
  j["invalid_calls"] = s.invalid_calls();
  return j;
}

void print_info_table(const TraceReader& r, const trace::TraceStats& s) {
  const auto& t = s.drawn();
  fmt::print("trace       {}\n", r.path());
  fmt::print("format      {}, {} ({} bytes)\n", format_name(r.format()), human_bytes(r.file_size()),
             r.file_size());
  if (const auto w = s.first_window()) fmt::print("window      {}x{}\n", w->first, w->second);
  else fmt::print("window      (none)\n");
  fmt::print("frames      {}\n", s.frames());
  fmt::print("calls       {}\n", s.calls());
  fmt::print("vertices    {}\n", t.vertices());
  fmt::print("primitives  {} triangles, {} lines, {} points\n", t.triangles(), t.lines(), t.points());
  fmt::print("data        {} blocks, {} ({} bytes)\n", s.data_blocks(), human_bytes(s.data_bytes()),
             s.data_bytes());
  if (s.lists_compiled() > 0)
    fmt::print("lists       {} compiled, {} executions{}\n", s.lists_compiled(), s.list_executions(),
               s.unresolved_call_lists() ? fmt::format(", {} glCallLists unresolved", s.unresolved_call_lists())
                                         : std::string());
  if (s.invalid_calls() > 0) fmt::print("invalid     {} calls GL would reject (they draw nothing)\n", s.invalid_calls());

  if (!t.empty()) {
    fmt::print("\n{:<20} {:>12} {:>14} {:>14}\n", "primitives by mode", "batches", "vertices", "primitives");
    for (size_t row = 0; row < trace::PrimitiveTally::kRows; ++row) {
      const auto& m = t.rows[row];
      if (m.batches == 0) continue;
      fmt::print("  {:<18} {:>12} {:>14} {:>14} {}\n", trace::tally_row_name(row), m.batches, m.vertices,
                 m.primitives, trace::tally_row_unit(row));
    }
  }
  const auto calls = s.calls_by_count();
  if (!calls.empty()) {
    size_t width = 14;
    for (const auto& c : calls) width = std::max(width, c.first.size());
    fmt::print("\n{:<{}} {:>14}\n", "calls by name", width + 2, "count");
    for (const auto& [name, n] : calls) fmt::print("  {:<{}} {:>14}\n", name, width, n);
  }
  const auto unmodelled = s.unmodelled_by_count();
  if (!unmodelled.empty()) {
    size_t width = 14;
    for (const auto& u : unmodelled) width = std::max(width, u.first.size());
    fmt::print("\n{:<{}} {:>14}\n", "unmodelled calls", width + 2, "count");
    for (const auto& [name, n] : unmodelled) fmt::print("  {:<{}} {:>14}\n", name, width, n);
  }
}

// After transformation, clipping and culling: pixel bounding boxes of the
// triangles that reach the rasterizer.
nlohmann::ordered_json sizes_json(const TriangleSizes& z) {
  nlohmann::ordered_json j;
  j["triangles"] = z.triangles;
  j["mean_box_pixels"] = z.triangles ? static_cast<double>(z.area_pixels) / z.triangles : 0.0;
  nlohmann::ordered_json hist = nlohmann::ordered_json::array();
  for (int b = 0; b < TriangleSizes::kBuckets; ++b)
    hist.push_back({{"larger_side_px", TriangleSizes::bucket_label(b)}, {"triangles", z.by_larger_side[b]}});
  j["histogram"] = hist;
  nlohmann::ordered_json fits = nlohmann::ordered_json::array();
  for (size_t k = 0; k < TriangleSizes::kBoxes.size(); ++k) {
    const auto [w, h] = TriangleSizes::kBoxes[k];
    fits.push_back({{"box", fmt::format("{}x{}", w, h)}, {"triangles", z.fits[k]},
                    {"share", z.triangles ? static_cast<double>(z.fits[k]) / z.triangles : 0.0}});
  }
  j["fits"] = fits;
  return j;
}

void print_sizes_table(const TriangleSizes& z) {
  const double mean = z.triangles ? static_cast<double>(z.area_pixels) / z.triangles : 0.0;
  fmt::print("\nscreen-space triangle sizes (after transform, clipping and culling): {} triangles, "
             "mean box {:.1f} px\n", z.triangles, mean);
  fmt::print("  {:<18} {:>12} {:>8}\n", "larger side (px)", "triangles", "share");
  for (int b = 0; b < TriangleSizes::kBuckets; ++b)
    fmt::print("  {:<18} {:>12} {:>7.1f}%\n", TriangleSizes::bucket_label(b), z.by_larger_side[b],
               z.triangles ? 100.0 * z.by_larger_side[b] / z.triangles : 0.0);
  fmt::print("  {:<18} {:>12} {:>8}\n", "box fits in", "triangles", "share");
  for (size_t k = 0; k < TriangleSizes::kBoxes.size(); ++k)
    fmt::print("  {:<18} {:>12} {:>7.1f}%\n",
               fmt::format("{}x{}", TriangleSizes::kBoxes[k].first, TriangleSizes::kBoxes[k].second),
               z.fits[k], z.triangles ? 100.0 * z.fits[k] / z.triangles : 0.0);
}

int run_info(const InfoOptions& o) {
  try {
    auto reader = trace::open_trace(o.path);
    trace::TraceStats stats;
    Call call;
    {
      Progress progress(*reader, "trace info", o.quiet);
      while (reader->next(call)) {
        stats.add(call);
        progress.tick();
      }
    }
    Config defaults;
    const TriangleSizes sizes = measure_triangle_sizes(o.path, defaults);
    if (o.json) {
      auto j = info_json(*reader, stats);
      j["triangle_sizes"] = sizes_json(sizes);
      fmt::print("{}\n", j.dump(2));
    } else {
      print_info_table(*reader, stats);
      print_sizes_table(sizes);
    }
    std::fflush(stdout);
    return std::ferror(stdout) ? kExitFailure : kExitOk;
  } catch (const TraceError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
}

bool has_extension(const std::string& path, std::string_view ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

int run_convert(const ConvertOptions& o) {
  if (!has_extension(o.out, ".gtr") && !has_extension(o.out, ".gtrb")) {
    fmt::print(stderr, "{}: error: unknown output form: the name must end in .gtr (text) or .gtrb (binary)\n", o.out);
    return kExitBadInput;
  }
  if (same_file(o.in, o.out)) {
    fmt::print(stderr, "{}: error: the output is the input file\n", o.out);
    return kExitBadInput;
  }
  std::unique_ptr<TraceReader> reader;
  try {
    reader = trace::open_trace(o.in);
  } catch (const TraceError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
  uint64_t calls = 0;
  try {
    auto writer = trace::create_trace_writer(o.out);
    Call call;
    {
      Progress progress(*reader, "trace convert", o.quiet);
      while (reader->next(call)) {
        writer->write(call);
        ++calls;
        progress.tick();
      }
    }
    writer->finish();
  } catch (const TraceError& e) {
    std::error_code ec;
    fs::remove(o.out, ec);  // a half-written trace would look valid up to the cut
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(o.out, ec);
    fmt::print(stderr, "{}\n", e.what());
    return kExitFailure;
  }
  if (!o.quiet) {
    std::error_code ec;
    const auto size = fs::file_size(o.out, ec);
    fmt::print("wrote {} ({}, {} calls, {})\n", o.out, has_extension(o.out, ".gtrb") ? "binary" : "text",
               calls, human_bytes(ec ? 0 : size));
  }
  return kExitOk;
}

}  // namespace

void add_trace_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("trace", "Inspect and convert traces (.gtr text, .gtrb binary)");
  cmd->require_subcommand(1);

  auto info = std::make_shared<InfoOptions>();
  auto* info_cmd = cmd->add_subcommand(
      "info", "Summarise a trace: calls by name, frames, primitives by type, vertices, data blocks");
  info_cmd->add_option("TRACE", info->path, "Trace file (its form is told by its first bytes)")->required();
  info_cmd->add_flag("--json", info->json, "Print JSON for machines instead of a table");
  info_cmd->add_flag("-q,--quiet", info->quiet, "No progress line");
  info_cmd->callback([info, &status] { status = run_info(*info); });

  auto convert = std::make_shared<ConvertOptions>();
  auto* convert_cmd = cmd->add_subcommand("convert", "Convert a trace between the text and binary forms");
  convert_cmd->add_option("IN", convert->in, "Input trace (any form)")->required();
  convert_cmd->add_option("OUT", convert->out, "Output trace: .gtr for text, .gtrb for binary")->required();
  convert_cmd->add_flag("-q,--quiet", convert->quiet, "No progress line and no summary");
  convert_cmd->callback([convert, &status] { status = run_convert(*convert); });
}

}  // namespace gfx::cli
