#include "config.h"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

#include "aa/aa_options.h"

namespace gfx {
namespace {

// One configured value before it meets its field: from the TOML file (a
// node) or from --set (text), with where it came from for messages.
struct Entry {
  std::optional<toml::node_view<const toml::node>> node;
  std::string text;
  std::string origin;  // "FILE:LINE:COL" or "--set KEY=VALUE"
  bool used = false;
};

using Entries = std::map<std::string, Entry>;

void flatten(const toml::table& t, const std::string& prefix, const std::string& file, Entries& out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, key, file, out);
      continue;
    }
    const auto& src = node.source();
    Entry e;
    e.node = toml::node_view<const toml::node>(node);
    e.origin = fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column);
    out[key] = std::move(e);
  }
}

[[noreturn]] void bad(const Entry& e, const std::string& key, const std::string& expected) {
  std::string got = e.text;
  if (e.node) {
    std::ostringstream os;
    os << *e.node;
    got = os.str();
  }
  throw ConfigError(fmt::format("{}: error: {}: expected {}, got {}", e.origin, key, expected, got));
}

class LoadVisitor : public ParamVisitor {
 public:
  LoadVisitor(Entries& entries, std::string unit) : entries_(entries), unit_(std::move(unit)) {}

  void field(const char* name, bool& value, const char*, const char*) override {
    Entry* e = find(name);
    if (!e) return;
    if (e->node) {
      const auto v = e->node->value<bool>();
      if (!v || !e->node->is_boolean()) bad(*e, key(name), "true or false");
      value = *v;
    } else if (e->text == "true" || e->text == "1") {
      value = true;
    } else if (e->text == "false" || e->text == "0") {
      value = false;
    } else {
      bad(*e, key(name), "true or false");
    }
  }

  void field(const char* name, int64_t& value, int64_t min, int64_t max, const char*, const char*) override {
    Entry* e = find(name);
    if (!e) return;
    const std::string expected = fmt::format("an integer in {}..{}", min, max);
    int64_t v = 0;
    if (e->node) {
      if (!e->node->is_integer()) bad(*e, key(name), expected);
      v = *e->node->value<int64_t>();
    } else {
      const char* b = e->text.data();
      const char* end = b + e->text.size();
      auto [p, ec] = std::from_chars(b, end, v);
      if (ec != std::errc() || p != end) bad(*e, key(name), expected);
    }
    if (v < min || v > max) bad(*e, key(name), expected);
    value = v;
  }

  void field(const char* name, double& value, double min, double max, const char*, const char*) override {
    Entry* e = find(name);
    if (!e) return;
    const std::string expected = fmt::format("a number in {}..{}", min, max);
    double v = 0;
    if (e->node) {
      if (!e->node->is_number()) bad(*e, key(name), expected);
      v = *e->node->value<double>();
    } else {
      const char* b = e->text.data();
      const char* end = b + e->text.size();
      auto [p, ec] = std::from_chars(b, end, v);
      if (ec != std::errc() || p != end) bad(*e, key(name), expected);
    }
    if (!(v >= min && v <= max)) bad(*e, key(name), expected);
    value = v;
  }

  void field(const char* name, std::string& value, std::initializer_list<const char*> choices,
             const char*) override {
    Entry* e = find(name);
    if (!e) return;
    std::string expected = "one of";
    for (const char* c : choices) expected += fmt::format(" {}", c);
    std::string v;
    if (e->node) {
      if (!e->node->is_string()) bad(*e, key(name), expected);
      v = *e->node->value<std::string>();
    } else {
      v = e->text;
    }
    for (const char* c : choices)
      if (v == c) {
        value = v;
        return;
      }
    bad(*e, key(name), expected);
  }

 private:
  std::string key(const char* name) const { return unit_ + "." + name; }
  Entry* find(const char* name) {
    auto it = entries_.find(key(name));
    if (it == entries_.end()) return nullptr;
    it->second.used = true;
    return &it->second;
  }
  Entries& entries_;
  std::string unit_;
};

class KeyLister : public ParamVisitor {
 public:
  explicit KeyLister(std::vector<std::string>& keys, std::string unit) : keys_(keys), unit_(std::move(unit)) {}
  void field(const char* n, bool&, const char*, const char*) override { add(n); }
  void field(const char* n, int64_t&, int64_t, int64_t, const char*, const char*) override { add(n); }
  void field(const char* n, double&, double, double, const char*, const char*) override { add(n); }
  void field(const char* n, std::string&, std::initializer_list<const char*>, const char*) override { add(n); }

 private:
  void add(const char* n) { keys_.push_back(unit_ + "." + n); }
  std::vector<std::string>& keys_;
  std::string unit_;
};

class JsonWriter : public ParamVisitor {
 public:
  explicit JsonWriter(nlohmann::json& j) : j_(j) {}
  void field(const char* n, bool& v, const char*, const char*) override { j_[n] = v; }
  void field(const char* n, int64_t& v, int64_t, int64_t, const char*, const char*) override { j_[n] = v; }
  void field(const char* n, double& v, double, double, const char*, const char*) override { j_[n] = v; }
  void field(const char* n, std::string& v, std::initializer_list<const char*>, const char*) override { j_[n] = v; }

 private:
  nlohmann::json& j_;
};

class Describer : public ParamVisitor {
 public:
  Describer(std::ostringstream& out, std::string unit) : out_(out), unit_(std::move(unit)) {}
  void field(const char* n, bool& v, const char* unit, const char* d) override {
    row(n, v ? "true" : "false", "true|false", unit, d);
  }
  void field(const char* n, int64_t& v, int64_t lo, int64_t hi, const char* unit, const char* d) override {
    row(n, std::to_string(v), fmt::format("{}..{}", lo, hi), unit, d);
  }
  void field(const char* n, double& v, double lo, double hi, const char* unit, const char* d) override {
    row(n, fmt::format("{}", v), fmt::format("{}..{}", lo, hi), unit, d);
  }
  void field(const char* n, std::string& v, std::initializer_list<const char*> choices, const char* d) override {
    std::string c;
    for (const char* x : choices) {
      if (!c.empty()) c += '|';
      c += x;
    }
    row(n, v, c, "", d);
  }

 private:
  void row(const char* n, const std::string& def, const std::string& range, const char* unit, const char* d) {
    out_ << fmt::format("{:<28} {:<12} {:<28} {:<10} {}\n", unit_ + "." + n, def, range, unit, d);
  }
  std::ostringstream& out_;
  std::string unit_;
};

}  // namespace

Config Config::load(const std::string& toml_path, const std::vector<std::string>& overrides) {
  Entries entries;
  toml::table file;  // outlives `entries`, whose nodes point into it
  if (!toml_path.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(toml_path, ec))
      throw ConfigError(fmt::format("{}: error: is a folder, expected a TOML configuration file", toml_path));
    if (!std::filesystem::exists(toml_path, ec))
      throw ConfigError(fmt::format("{}: error: no such configuration file", toml_path));
    try {
      file = toml::parse_file(toml_path);
    } catch (const toml::parse_error& e) {
      const auto& b = e.source().begin;
      throw ConfigError(fmt::format("{}:{}:{}: error: {}", toml_path, b.line, b.column, e.description()));
    }
    flatten(file, "", toml_path, entries);
  }
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(fmt::format("--set {}: error: expected unit.key=value", o));
    Entry e;
    e.text = o.substr(eq + 1);
    e.origin = "--set " + o;
    entries[o.substr(0, eq)] = std::move(e);
  }
  Config c;
  c.for_each_unit([&](const char* unit, auto& params) {
    LoadVisitor v(entries, unit);
    params.visit(v);
  });
  for (const auto& [key, e] : entries) {
    if (e.used) continue;
    std::vector<std::string> known;
    c.for_each_unit([&](const char* unit, auto& params) {
      KeyLister l(known, unit);
      params.visit(l);
    });
    std::string list;
    for (const auto& k : known) {
      if (!list.empty()) list += ", ";
      list += k;
    }
    throw ConfigError(fmt::format("{}: error: unknown configuration key '{}' (known keys: {}; see "
                                  "'gfxsim config dump')",
                                  e.origin, key, list));
  }
  // Keys that are valid alone but not together (antialiasing: which sample
  // counts a mode has); the message starts with the key it blames.
  if (const std::string e = aa_config_error(c.raster, c.sim.mode == "timed"); !e.empty()) {
    const auto it = entries.find(e.substr(0, e.find(':')));
    const auto aa = entries.find("raster.aa");
    const std::string origin = it != entries.end() ? it->second.origin : aa != entries.end() ? aa->second.origin : "configuration";
    throw ConfigError(fmt::format("{}: error: {}", origin, e));
  }
  return c;
}

nlohmann::json Config::to_json() {
  nlohmann::json j = nlohmann::json::object();
  for_each_unit([&](const char* unit, auto& params) {
    JsonWriter w(j[unit]);
    params.visit(w);
  });
  return j;
}

std::string Config::describe() {
  std::ostringstream out;
  out << fmt::format("{:<28} {:<12} {:<28} {:<10} {}\n", "key", "default", "range", "unit", "description");
  Config c;
  c.for_each_unit([&](const char* unit, auto& params) {
    Describer d(out, unit);
    params.visit(d);
  });
  return out.str();
}

}  // namespace gfx
