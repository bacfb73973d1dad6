// The shipped configurations (configs/*.toml): each one runs (no unknown
// key, no bad value) and its values reach the report; baseline.toml holds
// every key at its default; each what-if changes something and says what
// question it answers; the README names them all.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <map>
#include <vector>

#include "test_util.h"

namespace gfx {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_file;
using test::run_gfxsim;
using test::temp_dir;
using test::write_file;

const fs::path kConfigs = fs::path(GFXSIM_SOURCE_DIR) / "configs";

std::vector<fs::path> config_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kConfigs))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

json value_json(const toml::node& n) {
  if (const auto* v = n.as_integer()) return v->get();
  if (const auto* v = n.as_floating_point()) return v->get();
  if (const auto* v = n.as_boolean()) return v->get();
  if (const auto* v = n.as_string()) return v->get();
  ADD_FAILURE() << "unexpected TOML value type at line " << n.source().begin.line;
  return nullptr;
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, json>& out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) flatten(*sub, key, out);
    else out[key] = value_json(node);
  }
}

std::map<std::string, json> toml_keys(const fs::path& p) {
  std::map<std::string, json> out;
  flatten(toml::parse_file(p.string()), "", out);
  return out;
}

// report.json "config" as "unit.key" -> value.
std::map<std::string, json> report_keys(const json& report) {
  std::map<std::string, json> out;
  for (const auto& [unit, keys] : report["config"].items())
    for (const auto& [k, v] : keys.items()) out[unit + "." + k] = v;
  return out;
}

// 1 and 1.0 are the same value for a double key.
bool same_value(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
  return a == b;
}

class ConfigsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("configs");
    write_file(dir_ / "t.gtr", test::small_trace(1));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Runs the small trace with `args`; the report, or null on failure.
  json run(const std::string& args, const std::string& out) {
    const auto r = run_gfxsim("run " + (dir_ / "t.gtr").string() + " --out " + (dir_ / out).string() +
                              " -q --no-frames " + args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.out;
    if (r.status != 0) return nullptr;
    return json::parse(read_file(dir_ / out / "report.json"));
  }
  fs::path dir_;
};

TEST_F(ConfigsTest, EveryConfigRunsAndItsValuesReachTheReport) {
  const auto files = config_files();
  ASSERT_GE(files.size(), 8u);
  for (const fs::path& f : files) {
    const json report = run("--config " + f.string(), f.stem().string());
    if (report.is_null()) continue;
    const auto used = report_keys(report);
    for (const auto& [key, value] : toml_keys(f)) {
      ASSERT_TRUE(used.count(key)) << f << ": " << key;
      EXPECT_TRUE(same_value(used.at(key), value)) << f << ": " << key << " = " << value << ", report has "
                                                   << used.at(key);
    }
  }
}

TEST_F(ConfigsTest, BaselineHoldsEveryKeyAtItsDefault) {
  const json defaults = run("", "defaults");
  ASSERT_FALSE(defaults.is_null());
  const auto want = report_keys(defaults);
  const auto have = toml_keys(kConfigs / "baseline.toml");
  for (const auto& [key, value] : want) {
    const auto it = have.find(key);
    if (it == have.end()) {
      ADD_FAILURE() << "baseline.toml lacks " << key << " (default " << value << ")";
      continue;
    }
    EXPECT_TRUE(same_value(it->second, value)) << key << ": baseline " << it->second << ", default " << value;
  }
  EXPECT_EQ(have.size(), want.size());
}

TEST_F(ConfigsTest, EachWhatIfChangesADefaultAndSaysWhatItAsks) {
  const json defaults = run("", "defaults");
  ASSERT_FALSE(defaults.is_null());
  const auto base = report_keys(defaults);
  for (const fs::path& f : config_files()) {
    if (f.filename() == "baseline.toml") continue;
    bool changes = false;
    for (const auto& [key, value] : toml_keys(f)) changes = changes || !same_value(base.at(key), value);
    EXPECT_TRUE(changes) << f << " sets only defaults";
    const std::string text = read_file(f);
    EXPECT_EQ(text.rfind("# ", 0), 0u) << f << " does not open with a comment";
    EXPECT_NE(text.substr(0, text.find("\n[")).find('?'), std::string::npos) << f << ": no question in its comment";
  }
}

TEST_F(ConfigsTest, ReadmeNamesEveryConfig) {
  const std::string readme = read_file(kConfigs / "README.md");
  for (const fs::path& f : config_files())
    EXPECT_NE(readme.find(f.filename().string()), std::string::npos) << f.filename();
}

// With display.vsync = false a frame can be swapped out before any refresh
// scans it; the run once never ended (the video controller waited until
// every presented frame had been shown), now it ends once the last has.
TEST_F(ConfigsTest, NoVsyncEndsOnFramesFasterThanARefresh) {
  const auto g = run_gfxsim("gen fill --size 64x48 --frames 2 -q -o " + (dir_ / "fill.gtr").string());
  ASSERT_EQ(g.status, 0) << g.out;
  const std::string cmd = "timeout 60 " + std::string(GFXSIM_BINARY_DIR) + "/gfxsim run " +
                          (dir_ / "fill.gtr").string() + " -q --no-frames --out " + (dir_ / "nv").string() +
                          " --config " + (kConfigs / "no_vsync.toml").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "status 124 is the 60 s timeout: the run did not end";
}

}  // namespace
}  // namespace gfx
