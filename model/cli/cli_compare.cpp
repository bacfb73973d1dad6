// `gfxsim compare DIR_A DIR_B [--json]`: two runs' report.json side by side,
// the what-if answer in one table. Every figure is read from the reports
// (nothing is re-simulated); B/A ratios and B-A differences are computed
// here. Rows where both runs have zero are left out of the table (not out of
// --json) unless --all, so a scene without depth does not print a page of
// zeros. Bad input (a missing folder, a file that is not a report, reports of
// different versions, a field of the wrong type) exits 2 naming the file.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "report.h"

namespace gfx::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ordered_json = nlohmann::ordered_json;

struct CompareError {
  std::string message;
};

// One report as loaded, with the name to use in messages.
struct Report {
  std::string dir;   // as given on the command line
  std::string file;  // the report.json read
  json j;
};

// How a row's numbers are shown to a person; --json always has raw numbers.
enum class Kind { Count, Cycles, Fraction, Rate, Text };

struct Row {
  std::string section, key;  // key is the full dotted name used in --json
  Kind kind;
  std::optional<double> a, b;        // numbers
  std::optional<std::string> ta, tb;  // Kind::Text
};

struct Comparison {
  std::vector<Row> rows;
  struct ConfigDiff {
    std::string key;
    json a, b;
  };
  std::vector<ConfigDiff> config;
};

// ---- loading ----

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  if (!f.good() && !f.eof()) throw CompareError{fmt::format("{}: cannot read", p.string())};
  return s.str();
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at ...".
std::string json_message(const std::string& what) {
  const auto close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

Report load_report(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec))
    throw CompareError{fmt::format("{}: no such folder (expected the --out folder of a gfxsim run)", dir)};
  fs::path file = dir;
  if (fs::is_directory(file, ec)) file /= "report.json";
  if (!fs::is_regular_file(file, ec))
    throw CompareError{fmt::format("{}: no report.json in this folder (expected the --out folder of a gfxsim run)",
                                   dir)};
  Report r{dir, file.string(), {}};
  try {
    r.j = json::parse(read_text(file));
  } catch (const json::parse_error& e) {
    throw CompareError{fmt::format("{}: byte {}: not a gfxsim report: {}", r.file, e.byte, json_message(e.what()))};
  }
  if (!r.j.is_object() || !r.j.contains("gfxsim_report") || !r.j["gfxsim_report"].is_number_integer())
    throw CompareError{fmt::format("{}: not a gfxsim report (expected an object with an integer \"gfxsim_report\" "
                                   "version)",
                                   r.file)};
  return r;
}

int version_of(const Report& r) { return r.j["gfxsim_report"].get<int>(); }

void check_versions(const Report& a, const Report& b) {
  if (version_of(a) != version_of(b))
    throw CompareError{fmt::format("report versions differ: {} is version {}, {} is version {} (re-run both with "
                                   "the same gfxsim)",
                                   a.file, version_of(a), b.file, version_of(b))};
  if (version_of(a) != kReportVersion)
    throw CompareError{fmt::format("{}: report version {}, this gfxsim reads version {}", a.file, version_of(a),
                                   kReportVersion)};
}

// ---- field access ----

// The node at a path of object keys, or nullptr where the path ends early.
const json* at(const json& j, const std::vector<std::string>& path) {
  const json* n = &j;
  for (const std::string& k : path) {
    if (!n->is_object()) return nullptr;
    const auto it = n->find(k);
    if (it == n->end()) return nullptr;
    n = &*it;
  }
  return n;
}

std::string dotted(const std::vector<std::string>& path) {
  std::string s;
  for (const std::string& k : path) s += (s.empty() ? "" : ".") + k;
  return s;
}

// A number at `path`: absent is nullopt (a report without timing), present
// and not a number is bad input.
std::optional<double> number(const Report& r, const json& j, const std::vector<std::string>& path) {
  const json* n = at(j, path);
  if (!n || n->is_null()) return std::nullopt;
  if (!n->is_number())
    throw CompareError{fmt::format("{}: field '{}': expected a number, got {}", r.file, dotted(path), n->type_name())};
  return n->get<double>();
}

std::optional<std::string> text(const Report& r, const json& j, const std::vector<std::string>& path) {
  const json* n = at(j, path);
  if (!n || n->is_null()) return std::nullopt;
  if (!n->is_string())
    throw CompareError{fmt::format("{}: field '{}': expected a string, got {}", r.file, dotted(path), n->type_name())};
  return n->get<std::string>();
}

// Keys of the object at `path` in A, then those only in B, in report order.
std::vector<std::string> keys_of(const Report& a, const Report& b, const std::vector<std::string>& path) {
  std::vector<std::string> out;
  for (const Report* r : {&a, &b}) {
    const json* n = at(r->j, path);
    if (!n) continue;
    if (!n->is_object())
      throw CompareError{fmt::format("{}: field '{}': expected an object, got {}", r->file, dotted(path),
                                     n->type_name())};
    for (const auto& [k, v] : n->items())
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

const json& frames_of(const Report& r) {
  static const json kNone = json::array();
  const json* f = at(r.j, {"frames"});
  if (!f) return kNone;
  if (!f->is_array())
    throw CompareError{fmt::format("{}: field 'frames': expected an array, got {}", r.file, f->type_name())};
  return *f;
}

// ---- building the rows ----

class Builder {
 public:
  Builder(const Report& a, const Report& b, Comparison& c) : a_(a), b_(b), c_(c) {}

  void add(const std::string& section, const std::vector<std::string>& path, Kind kind) {
    add_values(section, dotted(path), kind, number(a_, a_.j, path), number(b_, b_.j, path));
  }
  void add_values(const std::string& section, const std::string& key, Kind kind, std::optional<double> a,
                  std::optional<double> b) {
    c_.rows.push_back({section, key, kind, a, b, {}, {}});
  }
  void add_text(const std::string& section, const std::string& key, std::optional<std::string> a,
                std::optional<std::string> b) {
    c_.rows.push_back({section, key, Kind::Text, {}, {}, std::move(a), std::move(b)});
  }
  const Report& a() const { return a_; }
  const Report& b() const { return b_; }

 private:
  const Report& a_;
  const Report& b_;
  Comparison& c_;
};

std::optional<double> mean_of(const Report& r, const char* field) {
  double sum = 0;
  size_t n = 0;
  for (const json& f : frames_of(r)) {
    const auto v = number(r, f, {field});
    if (!v) continue;
    sum += *v;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

// Frames per second the GPU could render at its clock: clock / mean render
// cycles (no wait for the display).
std::optional<double> fps_gpu(const Report& r) {
  const auto clock = number(r, r.j, {"gpu_clock_mhz"});
  const auto cycles = mean_of(r, "render_cycles");
  if (!clock || !cycles || *cycles <= 0) return std::nullopt;
  return *clock * 1e6 / *cycles;
}

// Frames per second the display showed: frames between the first and the
// last frame's first appearance (refresh and vsync included).
std::optional<double> fps_shown(const Report& r) {
  const json& frames = frames_of(r);
  if (frames.size() < 2) return std::nullopt;
  const auto first = number(r, frames.front(), {"shown_at_us"});
  const auto last = number(r, frames.back(), {"shown_at_us"});
  if (!first || !last || *last <= *first) return std::nullopt;
  return static_cast<double>(frames.size() - 1) / ((*last - *first) * 1e-6);
}

// The unit named most often as a frame's bottleneck (ties: the first seen).
std::optional<std::string> usual_bottleneck(const Report& r) {
  std::vector<std::pair<std::string, int>> counts;
  for (const json& f : frames_of(r)) {
    const auto name = text(r, f, {"bottleneck"});
    if (!name) continue;
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == *name; });
    if (it == counts.end()) counts.emplace_back(*name, 1);
    else ++it->second;
  }
  if (counts.empty()) return std::nullopt;
  const auto best = std::max_element(counts.begin(), counts.end(),
                                     [](const auto& x, const auto& y) { return x.second < y.second; });
  return best->first;
}

const json* frame_with_index(const Report& r, uint64_t index) {
  for (const json& f : frames_of(r)) {
    const json* i = at(f, {"index"});
    if (i && i->is_number_unsigned() && i->get<uint64_t>() == index) return &f;
  }
  return nullptr;
}

std::vector<uint64_t> frame_indices(const Report& a, const Report& b) {
  std::vector<uint64_t> out;
  for (const Report* r : {&a, &b})
    for (const json& f : frames_of(*r)) {
      const json* i = at(f, {"index"});
      if (!i || !i->is_number_unsigned())
        throw CompareError{fmt::format("{}: a frame without an unsigned \"index\"", r->file)};
      if (std::find(out.begin(), out.end(), i->get<uint64_t>()) == out.end()) out.push_back(i->get<uint64_t>());
    }
  std::sort(out.begin(), out.end());
  return out;
}

void add_frames(Builder& bld, size_t per_frame_limit) {
  const Report &a = bld.a(), &b = bld.b();
  bld.add_values("frames", "frames.count", Kind::Count, static_cast<double>(frames_of(a).size()),
                 static_cast<double>(frames_of(b).size()));
  bld.add_values("frames", "frames.render_cycles.mean", Kind::Cycles, mean_of(a, "render_cycles"),
                 mean_of(b, "render_cycles"));
  bld.add_values("frames", "frames.cycles.mean", Kind::Cycles, mean_of(a, "cycles"), mean_of(b, "cycles"));
  bld.add_values("frames", "frames.fps_gpu", Kind::Rate, fps_gpu(a), fps_gpu(b));
  bld.add_values("frames", "frames.fps_shown", Kind::Rate, fps_shown(a), fps_shown(b));
  bld.add_text("frames", "bottleneck", text(a, a.j, {"bottleneck"}), text(b, b.j, {"bottleneck"}));
  bld.add_text("frames", "frames.bottleneck.most_often", usual_bottleneck(a), usual_bottleneck(b));
  const std::vector<uint64_t> indices = frame_indices(a, b);
  if (indices.size() > per_frame_limit) return;
  for (uint64_t i : indices) {
    const json* fa = frame_with_index(a, i);
    const json* fb = frame_with_index(b, i);
    const auto num = [&](const Report& r, const json* f) { return f ? number(r, *f, {"render_cycles"}) : std::nullopt; };
    const auto txt = [&](const Report& r, const json* f) { return f ? text(r, *f, {"bottleneck"}) : std::nullopt; };
    const std::string key = fmt::format("frames[{}]", i);
    bld.add_values("frames", key + ".render_cycles", Kind::Cycles, num(a, fa), num(b, fb));
    bld.add_text("frames", key + ".bottleneck", txt(a, fa), txt(b, fb));
  }
}

void add_units(Builder& bld) {
  for (const std::string& u : keys_of(bld.a(), bld.b(), {"units"})) {
    bld.add("units", {"units", u, "utilization"}, Kind::Fraction);
    bld.add("units", {"units", u, "busy_cycles"}, Kind::Cycles);
    bld.add("units", {"units", u, "stall_cycles"}, Kind::Cycles);
    bld.add("units", {"units", u, "blocked_cycles"}, Kind::Cycles);
  }
}

void add_bus(Builder& bld, const std::string& bus) {
  if (!at(bld.a().j, {bus}) && !at(bld.b().j, {bus})) return;
  bld.add(bus, {bus, "utilization"}, Kind::Fraction);
  bld.add(bus, {bus, "bytes"}, Kind::Count);
  bld.add(bus, {bus, "bytes_per_cycle"}, Kind::Rate);
  for (const std::string& m : keys_of(bld.a(), bld.b(), {bus, "masters"})) {
    bld.add(bus, {bus, "masters", m, "bytes"}, Kind::Count);
    bld.add(bus, {bus, "masters", m, "requests"}, Kind::Count);
    bld.add(bus, {bus, "masters", m, "wait_cycles"}, Kind::Cycles);
  }
}

std::optional<double> hit_rate(const Report& r, const std::vector<std::string>& path, const char* hits,
                               const char* misses) {
  std::vector<std::string> h = path, m = path;
  h.push_back(hits);
  m.push_back(misses);
  const auto nh = number(r, r.j, h), nm = number(r, r.j, m);
  if (!nh || !nm || *nh + *nm <= 0) return std::nullopt;
  return *nh / (*nh + *nm);
}

void add_memory_video_caches(Builder& bld) {
  const Report &a = bld.a(), &b = bld.b();
  bld.add("memory", {"memory", "row_hits"}, Kind::Count);
  bld.add("memory", {"memory", "row_misses"}, Kind::Count);
  bld.add_values("memory", "memory.row_hit_rate", Kind::Fraction, hit_rate(a, {"memory"}, "row_hits", "row_misses"),
                 hit_rate(b, {"memory"}, "row_hits", "row_misses"));
  bld.add("video", {"video", "underruns"}, Kind::Count);
  bld.add("video", {"video", "refreshes"}, Kind::Count);
  bld.add("video", {"video", "bytes"}, Kind::Count);
  for (const std::string& c : keys_of(a, b, {"caches"})) {
    bld.add_values("caches", "caches." + c + ".hit_rate", Kind::Fraction, hit_rate(a, {"caches", c}, "hits", "misses"),
                   hit_rate(b, {"caches", c}, "hits", "misses"));
    bld.add("caches", {"caches", c, "misses"}, Kind::Count);
  }
}

// The work both runs did: the same trace should give the same counts.
void add_work(Builder& bld) {
  for (const char* k : {"setup.triangles_out", "raster.fragments", "depth.tested", "rop.pixels_written"})
    bld.add_values("work", fmt::format("work.{}", k), Kind::Count, number(bld.a(), bld.a().j, {"total", k, "value"}),
                   number(bld.b(), bld.b().j, {"total", k, "value"}));
}

std::map<std::string, json> flat_config(const Report& r) {
  std::map<std::string, json> out;
  const json* c = at(r.j, {"config"});
  if (!c) return out;
  if (!c->is_object())
    throw CompareError{fmt::format("{}: field 'config': expected an object, got {}", r.file, c->type_name())};
  for (const auto& [unit, keys] : c->items()) {
    if (!keys.is_object())
      throw CompareError{fmt::format("{}: field 'config.{}': expected an object, got {}", r.file, unit,
                                     keys.type_name())};
    for (const auto& [k, v] : keys.items()) out[unit + "." + k] = v;
  }
  return out;
}

void add_config(const Report& a, const Report& b, Comparison& c) {
  const auto ca = flat_config(a), cb = flat_config(b);
  std::map<std::string, std::pair<json, json>> all;
  for (const auto& [k, v] : ca) all[k].first = v;
  for (const auto& [k, v] : cb) all[k].second = v;
  for (const auto& [k, v] : all)
    if (v.first != v.second) c.config.push_back({k, v.first, v.second});
}

Comparison compare(const Report& a, const Report& b, size_t per_frame_limit) {
  Comparison c;
  Builder bld(a, b, c);
  bld.add("total", {"total", "cycles"}, Kind::Cycles);
  bld.add("total", {"total", "simulated_us"}, Kind::Rate);
  add_frames(bld, per_frame_limit);
  add_units(bld);
  add_bus(bld, "bus");
  add_bus(bld, "fb_bus");
  add_memory_video_caches(bld);
  add_work(bld);
  add_config(a, b, c);
  return c;
}

// ---- output ----

std::optional<double> ratio(const Row& r) {
  if (!r.a || !r.b || *r.a == 0) return std::nullopt;
  return *r.b / *r.a;
}

std::optional<double> difference(const Row& r) {
  if (!r.a || !r.b) return std::nullopt;
  return *r.b - *r.a;
}

json optional_json(std::optional<double> v) { return v ? json(*v) : json(nullptr); }

ordered_json to_json(const Report& a, const Report& b, const Comparison& c) {
  ordered_json j;
  j["gfxsim_compare"] = 1;
  const auto side = [](const Report& r) {
    const json* t = at(r.j, {"trace", "path"});
    return ordered_json{{"dir", r.dir}, {"report", r.file}, {"trace", t && t->is_string() ? *t : json(nullptr)}};
  };
  j["a"] = side(a);
  j["b"] = side(b);
  ordered_json metrics = ordered_json::object(), texts = ordered_json::object();
  for (const Row& r : c.rows) {
    if (r.kind == Kind::Text)
      texts[r.key] = {{"a", r.ta ? json(*r.ta) : json(nullptr)}, {"b", r.tb ? json(*r.tb) : json(nullptr)},
                      {"same", r.ta == r.tb}};
    else
      metrics[r.key] = {{"a", optional_json(r.a)}, {"b", optional_json(r.b)}, {"ratio", optional_json(ratio(r))},
                        {"diff", optional_json(difference(r))}};
  }
  j["metrics"] = metrics;
  j["text"] = texts;
  ordered_json config = ordered_json::object();
  for (const auto& d : c.config) config[d.key] = {{"a", d.a}, {"b", d.b}};
  j["config_differences"] = config;
  return j;
}

std::string show(Kind k, std::optional<double> v) {
  if (!v) return "-";
  switch (k) {
    case Kind::Count: return fmt::format("{:.0f}", *v);
    case Kind::Cycles: return fmt::format("{:.0f}", *v);
    case Kind::Fraction: return fmt::format("{:.1f}%", 100 * *v);
    case Kind::Rate: return std::abs(*v) >= 1e4 ? fmt::format("{:.0f}", *v) : fmt::format("{:.4g}", *v);
    case Kind::Text: break;
  }
  return "-";
}

std::string show_diff(Kind k, std::optional<double> v) {
  if (!v) return "-";
  if (k == Kind::Fraction) return fmt::format("{:+.1f} pp", 100 * *v);
  if (k == Kind::Rate) return std::abs(*v) >= 1e4 ? fmt::format("{:+.0f}", *v) : fmt::format("{:+.4g}", *v);
  return fmt::format("{:+.0f}", *v);
}

std::string show_ratio(const Row& r) {
  const auto q = ratio(r);
  if (q) return fmt::format("{:.3f}", *q);
  return r.a && r.b && *r.a == 0 && *r.b == 0 ? "=" : "-";
}

// The key without its section's prefix, as it reads under the section title.
std::string short_key(const std::string& section, const std::string& key) {
  if (key.rfind(section + ".", 0) == 0) return key.substr(section.size() + 1);
  return key;
}

std::string show_json(const json& v) { return v.is_null() ? "-" : v.dump(); }

std::string header(const Report& a, const Report& b) {
  std::string out = "gfxsim compare (B/A ratios, B-A differences)\n";
  for (const auto& [tag, r] : {std::pair{"A", &a}, std::pair{"B", &b}}) {
    const json* t = at(r->j, {"trace", "path"});
    out += fmt::format("  {}  {}  trace {}, {} frames{}\n", tag, r->dir, t && t->is_string() ? t->get<std::string>() : "?",
                       frames_of(*r).size(), at(r->j, {"units"}) ? "" : " (no timing: sim.mode = functional)");
  }
  const json* ta = at(a.j, {"trace"});
  const json* tb = at(b.j, {"trace"});
  if (ta && tb && *ta != *tb) out += "  note: the two runs replayed different traces\n";
  return out;
}

std::string to_text(const Report& a, const Report& b, const Comparison& c, bool all) {
  std::string out = header(a, b);
  out += "\nconfiguration differences\n";
  if (c.config.empty()) out += "  none\n";
  size_t w = 0;
  for (const auto& d : c.config) w = std::max(w, d.key.size());
  for (const auto& d : c.config)
    out += fmt::format("  {:<{}}  {} -> {}\n", d.key, w, show_json(d.a), show_json(d.b));

  size_t kw = 24;
  for (const Row& r : c.rows) kw = std::max(kw, short_key(r.section, r.key).size());
  out += fmt::format("\n  {:<{}} {:>15} {:>15} {:>9} {:>15}\n", "", kw, "A", "B", "B/A", "B-A");
  std::string section;
  for (const Row& r : c.rows) {
    const bool zero = r.kind != Kind::Text && (!r.a || *r.a == 0) && (!r.b || *r.b == 0);
    if (zero && !all) continue;
    if (r.section != section) out += r.section + "\n";
    section = r.section;
    const std::string key = short_key(r.section, r.key);
    if (r.kind == Kind::Text)
      out += fmt::format("  {:<{}} {:>15} {:>15} {:>9}\n", key, kw, r.ta.value_or("-"), r.tb.value_or("-"),
                         !r.ta || !r.tb ? "-" : r.ta == r.tb ? "same" : "changed");
    else
      out += fmt::format("  {:<{}} {:>15} {:>15} {:>9} {:>15}\n", key, kw, show(r.kind, r.a), show(r.kind, r.b),
                         show_ratio(r), show_diff(r.kind, difference(r)));
  }
  return out;
}

struct CompareArgs {
  std::string a, b;
  bool json = false, all = false, per_frame = false;
};

int run_compare(const CompareArgs& args) {
  try {
    const Report a = load_report(args.a);
    const Report b = load_report(args.b);
    check_versions(a, b);
    // Per-frame rows only while they fit on a screen, unless asked for.
    const size_t limit = args.per_frame ? SIZE_MAX : 8;
    const Comparison c = compare(a, b, limit);
    std::cout << (args.json ? to_json(a, b, c).dump(2) + "\n" : to_text(a, b, c, args.all));
  } catch (const CompareError& e) {
    std::cerr << "gfxsim compare: error: " << e.message << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_compare_command(CLI::App& app, int& status) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "two runs' reports side by side with ratios (B/A) and differences");
  cmd->add_option("dir_a", args->a, "output folder of run A (or its report.json)")->required();
  cmd->add_option("dir_b", args->b, "output folder of run B (or its report.json)")->required();
  cmd->add_flag("--json", args->json, "machine-readable: metrics {a, b, ratio, diff}, text rows, config differences");
  cmd->add_flag("--all", args->all, "also the rows where both runs are zero");
  cmd->add_flag("--per-frame", args->per_frame, "every frame's render cycles and bottleneck (default: up to 8 frames)");
  cmd->callback([args, &status] { status = run_compare(*args); });
}

}  // namespace gfx::cli
