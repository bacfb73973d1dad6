#include "report.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace gfx {
namespace {

const char* format_name(trace::TraceFormat f) {
  switch (f) {
    case trace::TraceFormat::Text: return "text";
    case trace::TraceFormat::Binary: return "binary";
    default: return "apitrace";
  }
}

nlohmann::json diag_json(const std::map<std::string, Diagnostics::Entry>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [what, e] : m) j[what] = {{"count", e.count}, {"first_at", e.first_at}};
  return j;
}

uint64_t stat(const StatTable& t, const char* key) {
  auto it = t.find(key);
  return it == t.end() ? 0 : it->second.value;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f.good()) throw std::runtime_error(fmt::format("{}: cannot write the report", path));
}

}  // namespace

nlohmann::json build_report(const RunResult& r, Config& config, const Diagnostics& diag) {
  nlohmann::json j;
  j["gfxsim_report"] = kReportVersion;
  j["trace"] = {{"path", r.trace_path}, {"format", format_name(r.format)}, {"bytes", r.trace_bytes},
                {"width", r.width}, {"height", r.height}};
  j["config"] = config.to_json();
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameRecord& f : r.frames) {
    nlohmann::json s = nlohmann::json::object();
    for (const auto& [k, v] : f.stats) s[k] = v.value;
    frames.push_back({{"index", f.index}, {"file", f.file}, {"stats", s}});
  }
  j["frames"] = frames;
  nlohmann::json total = nlohmann::json::object();
  for (const auto& [k, v] : r.total) total[k] = {{"value", v.value}, {"unit", v.unit}, {"description", v.description}};
  j["total"] = total;
  j["dropped_primitives"] = {
      {"nonfinite", stat(r.total, "clip.dropped_nonfinite")},
      {"clipped_away", stat(r.total, "clip.dropped_degenerate")},
      {"zero_area", stat(r.total, "setup.zero_area")},
      {"out_of_range", stat(r.total, "setup.out_of_range")},
      {"culled", stat(r.total, "setup.culled")},
  };
  const FrontEndStats& fe = r.front_end;
  j["front_end"] = {{"calls", fe.calls}, {"draws", fe.draws}, {"immediate_vertices", fe.immediate_vertices},
                    {"array_vertices", fe.array_vertices}, {"list_calls", fe.list_calls},
                    {"data_bytes", fe.data_bytes}, {"state_snapshots", fe.state_snapshots}};
  j["diagnostics"] = {{"gl_errors", diag_json(diag.gl_errors())}, {"unmodelled", diag_json(diag.unmodelled())}};
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

std::string report_text(const nlohmann::json& j) {
  std::string out;
  const auto& t = j["trace"];
  out += fmt::format("gfxsim report (version {})\n\n", j["gfxsim_report"].get<int>());
  out += fmt::format("trace   {} ({}, {} bytes), window {}x{}\n", t["path"].get<std::string>(),
                     t["format"].get<std::string>(), t["bytes"].get<uint64_t>(), t["width"].get<int>(),
                     t["height"].get<int>());
  out += fmt::format("frames  {}\n", j["frames"].size());
  if (j.contains("error")) out += fmt::format("error   {}\n", j["error"].get<std::string>());
  out += "\nconfiguration\n";
  for (const auto& [unit, keys] : j["config"].items())
    for (const auto& [k, v] : keys.items()) out += fmt::format("  {:<28} {}\n", unit + "." + k, v.dump());

  out += "\ntotals\n";
  out += fmt::format("  {:<32} {:>14}  {:<14} {}\n", "counter", "value", "unit", "description");
  for (const auto& [k, v] : j["total"].items())
    out += fmt::format("  {:<32} {:>14}  {:<14} {}\n", k, v["value"].get<uint64_t>(), v["unit"].get<std::string>(),
                       v["description"].get<std::string>());

  out += "\nper frame\n";
  const char* cols[] = {"vertex.vertices_shaded", "setup.triangles_out", "raster.fragments", "depth.passed",
                        "rop.pixels_written"};
  out += fmt::format("  {:>6}", "frame");
  for (const char* c : cols) out += fmt::format(" {:>24}", c);
  out += "\n";
  for (const auto& f : j["frames"]) {
    out += fmt::format("  {:>6}", f["index"].get<uint64_t>());
    for (const char* c : cols) out += fmt::format(" {:>24}", f["stats"].value(c, uint64_t{0}));
    out += "\n";
  }

  out += "\ndropped primitives\n";
  for (const auto& [k, v] : j["dropped_primitives"].items()) out += fmt::format("  {:<16} {}\n", k, v.get<uint64_t>());
  const auto& d = j["diagnostics"];
  for (const char* kind : {"gl_errors", "unmodelled"}) {
    if (d[kind].empty()) continue;
    out += fmt::format("\n{}\n", kind == std::string("gl_errors") ? "GL errors (calls ignored)" : "not modelled");
    for (const auto& [what, e] : d[kind].items())
      out += fmt::format("  {:>8}x  {}  (first at {})\n", e["count"].get<uint64_t>(), what,
                         e["first_at"].get<std::string>());
  }
  return out;
}

void write_report(const std::string& dir, const nlohmann::json& report) {
  write_file(dir + "/report.json", report.dump(2) + "\n");
  write_file(dir + "/report.txt", report_text(report));
}

}  // namespace gfx
