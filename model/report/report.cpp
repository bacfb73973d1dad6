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

nlohmann::json bus_json(const BusTiming& b) {
  nlohmann::json masters = nlohmann::json::object();
  for (const MasterTiming& m : b.masters)
    masters[m.name] = {{"bytes", m.bytes}, {"requests", m.requests}, {"wait_cycles", m.wait_cycles},
                       {"busy_cycles", m.busy_cycles}};
  return {{"memory", b.memory},         {"clock_mhz", b.clock_mhz},     {"busy_cycles", b.busy_cycles},
          {"utilization", b.utilization}, {"bytes", b.bytes},           {"bytes_per_cycle", b.bytes_per_cycle},
          {"peak_bytes_per_cycle", b.peak_bytes_per_cycle},           {"masters", masters}};
}

void add_timing(nlohmann::json& j, const TimingResult& t) {
  j["total"]["cycles"] = t.total_cycles;
  j["total"]["simulated_us"] = t.simulated_us;
  j["gpu_clock_mhz"] = t.gpu_clock_mhz;
  for (nlohmann::json& f : j["frames"]) {
    for (const FrameTiming& ft : t.frames) {
      if (ft.index != f["index"].get<uint64_t>()) continue;
      f["cycles"] = ft.cycles;
      f["render_cycles"] = ft.render_cycles;
      f["stall_cycles"] = ft.stall;
      f["bottleneck"] = ft.bottleneck;
      f["rendered_at_us"] = ft.rendered_at_us;
      f["swapped_at_us"] = ft.swapped_at_us;
      f["shown_at_us"] = ft.shown_at_us < 0 ? nlohmann::json() : nlohmann::json(ft.shown_at_us);
      f["busy_cycles"] = ft.busy;
    }
  }
  nlohmann::json units = nlohmann::json::object();
  std::string bottleneck;
  double best = -1;
  for (const UnitTiming& u : t.units) {
    units[u.name] = {{"clock_mhz", u.clock_mhz},       {"busy_cycles", u.busy_cycles},
                     {"stall_cycles", u.stall_cycles}, {"blocked_cycles", u.blocked_cycles},
                     {"idle_cycles", u.idle_cycles},   {"utilization", u.utilization},
                     {"items", u.items}};
    if (u.name != "video" && u.name != "cpu" && u.utilization > best) {
      best = u.utilization;
      bottleneck = u.name;
    }
  }
  j["units"] = units;
  j["bottleneck"] = bottleneck;
  j["bus"] = bus_json(t.buses[0]);
  if (t.buses.size() > 1) j["fb_bus"] = bus_json(t.buses[1]);
  nlohmann::json mem = {{"row_hits", 0}, {"row_misses", 0}};
  for (const BusTiming& b : t.buses) {
    mem[b.memory] = {{"row_hits", b.row_hits}, {"row_misses", b.row_misses}};
    mem["row_hits"] = mem["row_hits"].get<uint64_t>() + b.row_hits;
    mem["row_misses"] = mem["row_misses"].get<uint64_t>() + b.row_misses;
  }
  j["memory"] = mem;
  nlohmann::json positions = nlohmann::json::array();
  for (const Underrun& u : t.video.underrun_positions)
    positions.push_back({{"refresh", u.refresh}, {"x", u.x}, {"y", u.y},
                         {"late_ns", static_cast<double>(to_ps(u.late)) / 1e3}});
  j["video"] = {{"width", t.video.width},         {"height", t.video.height},
                {"htotal", t.video.htotal},       {"vtotal", t.video.vtotal},
                {"pixel_clock_mhz", t.video.pixel_clock_mhz}, {"refresh_hz", t.video.refresh_hz},
                {"refreshes", t.video.refreshes}, {"lines", t.video.lines},
                {"bytes", t.video.bytes},         {"underruns", t.video.underruns},
                {"underrun_positions", positions}, {"swaps", t.swaps}};
  nlohmann::json fifos = nlohmann::json::object();
  for (const auto& f : t.fifos)
    fifos[f.name] = {{"depth", f.depth}, {"items", f.items}, {"full_stalls", f.full_stalls},
                     {"mean_occupancy", f.mean_occupancy}};
  j["fifos"] = fifos;
  nlohmann::json caches = nlohmann::json::object();
  for (const auto& c : t.caches) caches[c.name] = {{"hits", c.hits}, {"misses", c.misses}, {"writebacks", c.writebacks}};
  caches["vertex"] = {{"hits", t.vertex_cache.hits}, {"misses", t.vertex_cache.misses}};
  j["caches"] = caches;
}

void timing_text(const nlohmann::json& j, std::string& out) {
  out += fmt::format("\ntiming: {:.0f} GPU cycles at {} MHz ({:.3f} ms simulated); bottleneck {}\n",
                     j["total"]["cycles"].get<double>(), j["gpu_clock_mhz"].get<double>(),
                     j["total"]["simulated_us"].get<double>() / 1000, j["bottleneck"].get<std::string>());
  out += fmt::format("\n  {:<18} {:>6} {:>14} {:>14} {:>14} {:>14} {:>7} {:>9}\n", "unit", "MHz", "busy",
                     "stall (mem)", "blocked (out)", "idle", "util", "items");
  for (const auto& [name, u] : j["units"].items())
    out += fmt::format("  {:<18} {:>6.0f} {:>14.0f} {:>14.0f} {:>14.0f} {:>14.0f} {:>6.1f}% {:>9}\n", name,
                       u["clock_mhz"].get<double>(), u["busy_cycles"].get<double>(), u["stall_cycles"].get<double>(),
                       u["blocked_cycles"].get<double>(), u["idle_cycles"].get<double>(),
                       100 * u["utilization"].get<double>(), u["items"].get<uint64_t>());
  for (const char* bus : {"bus", "fb_bus"}) {
    if (!j.contains(bus)) continue;
    const auto& b = j[bus];
    out += fmt::format("\n  {} ({}): {:.1f}% busy, {} bytes, {:.2f} of {:.0f} bytes/cycle at {} MHz\n", bus,
                       b["memory"].get<std::string>(), 100 * b["utilization"].get<double>(), b["bytes"].get<uint64_t>(),
                       b["bytes_per_cycle"].get<double>(), b["peak_bytes_per_cycle"].get<double>(),
                       b["clock_mhz"].get<double>());
    out += fmt::format("  {:<16} {:>14} {:>10} {:>16} {:>16}\n", "master", "bytes", "requests", "wait cycles",
                       "busy cycles");
    for (const auto& [name, m] : b["masters"].items())
      out += fmt::format("  {:<16} {:>14} {:>10} {:>16.0f} {:>16.0f}\n", name, m["bytes"].get<uint64_t>(),
                         m["requests"].get<uint64_t>(), m["wait_cycles"].get<double>(), m["busy_cycles"].get<double>());
  }
  const auto& m = j["memory"];
  out += fmt::format("\n  memory: {} row hits, {} row misses\n", m["row_hits"].get<uint64_t>(),
                     m["row_misses"].get<uint64_t>());
  const auto& v = j["video"];
  out += fmt::format("  video: {}x{} (total {}x{}) at {:.3f} MHz pixel clock, {:.2f} Hz, {} refreshes, {} underruns\n",
                     v["width"].get<int>(), v["height"].get<int>(), v["htotal"].get<int>(), v["vtotal"].get<int>(),
                     v["pixel_clock_mhz"].get<double>(), v["refresh_hz"].get<double>(), v["refreshes"].get<uint64_t>(),
                     v["underruns"].get<uint64_t>());
  out += "\n  frame        cycles  render cycles  bottleneck       rendered us    swapped us      shown us\n";
  for (const auto& f : j["frames"]) {
    if (!f.contains("cycles")) continue;
    const std::string shown = f["shown_at_us"].is_null() ? "never" : fmt::format("{:.1f}", f["shown_at_us"].get<double>());
    out += fmt::format("  {:>5} {:>13.0f} {:>14.0f}  {:<14} {:>13.1f} {:>13.1f} {:>13}\n", f["index"].get<uint64_t>(),
                       f["cycles"].get<double>(), f["render_cycles"].get<double>(), f["bottleneck"].get<std::string>(),
                       f["rendered_at_us"].get<double>(), f["swapped_at_us"].get<double>(), shown);
  }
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
  j["diagnostics"] = {{"gl_errors", diag_json(diag.gl_errors())},
                      {"unmodelled", diag_json(diag.unmodelled())},
                      {"inferred", diag_json(diag.inferred())}};
  if (r.timing) add_timing(j, *r.timing);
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
  // Only what differs from the defaults: report.json has every key.
  Config defaults;
  const nlohmann::json def = defaults.to_json();
  std::string changed;
  for (const auto& [unit, keys] : j["config"].items())
    for (const auto& [k, v] : keys.items())
      if (!def.contains(unit) || !def[unit].contains(k) || def[unit][k] != v)
        changed += fmt::format("  {:<28} {}\n", unit + "." + k, v.dump());
  out += "\nconfiguration: " + std::string(changed.empty() ? "all keys at their defaults" : "keys not at their defaults") +
         " (every key is in report.json)\n" + changed;

  if (j.contains("units")) timing_text(j, out);
  out += "\ntotals\n";
  out += fmt::format("  {:<32} {:>14}  {:<14} {}\n", "counter", "value", "unit", "description");
  for (const auto& [k, v] : j["total"].items())
    if (v.is_object()) out += fmt::format("  {:<32} {:>14}  {:<14} {}\n", k, v["value"].get<uint64_t>(), v["unit"].get<std::string>(),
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
  const std::pair<const char*, const char*> kinds[] = {
      {"gl_errors", "GL errors (calls ignored)"}, {"unmodelled", "not modelled"}, {"inferred", "inferred"}};
  for (const auto& [kind, title] : kinds) {
    if (!d.contains(kind) || d[kind].empty()) continue;
    out += fmt::format("\n{}\n", title);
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
