// gfxsim compare on real runs (a what-if pair: ratios match the two reports,
// the configuration difference is named), on a report edited by hand (a
// known ratio and difference), and on bad input (status 2, a message naming
// the file).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <regex>

#include "test_util.h"

namespace gfx {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_file;
using test::run_gfxsim;
using test::temp_dir;
using test::write_file;

// Two runs of the same small trace: A at the defaults, B with a narrow bus.
class CompareTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(temp_dir("compare"));
    write_file(*dir_ / "t.gtr", test::small_trace(2));
    const std::string trace = (*dir_ / "t.gtr").string();
    const auto a = run_gfxsim("run " + trace + " --out " + (*dir_ / "a").string() + " -q --no-frames");
    ASSERT_EQ(a.status, 0) << a.out;
    const auto b = run_gfxsim("run " + trace + " --out " + (*dir_ / "b").string() +
                              " -q --no-frames --set bus.width_bytes=4 --set display.refresh_hz=75");
    ASSERT_EQ(b.status, 0) << b.out;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
  }
  static std::string path(const char* name) { return (*dir_ / name).string(); }
  static json report(const char* name) { return json::parse(read_file(*dir_ / name / "report.json")); }
  // A copy of run A's folder with its report edited by `edit`.
  static std::string edited(const char* name, const std::function<void(json&)>& edit) {
    json j = report("a");
    edit(j);
    fs::create_directories(*dir_ / name);
    write_file(*dir_ / name / "report.json", j.dump(2));
    return path(name);
  }
  static fs::path* dir_;
};

fs::path* CompareTest::dir_ = nullptr;

json compare_json(const std::string& a, const std::string& b) {
  const auto r = run_gfxsim("compare " + a + " " + b + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  return json::parse(r.out);
}

TEST_F(CompareTest, RatiosOfARealPairMatchTheReports) {
  const json c = compare_json(path("a"), path("b"));
  const json a = report("a"), b = report("b");
  const double ca = a["total"]["cycles"].get<double>(), cb = b["total"]["cycles"].get<double>();
  const json& m = c["metrics"]["total.cycles"];
  EXPECT_DOUBLE_EQ(m["a"].get<double>(), ca);
  EXPECT_DOUBLE_EQ(m["b"].get<double>(), cb);
  EXPECT_DOUBLE_EQ(m["ratio"].get<double>(), cb / ca);
  EXPECT_DOUBLE_EQ(m["diff"].get<double>(), cb - ca);
  // A 75 Hz display shows the frames sooner: the ratio is below 1.
  EXPECT_LT(m["ratio"].get<double>(), 1.0);
  const double wa = a["bus"]["masters"]["color"]["wait_cycles"].get<double>();
  const double wb = b["bus"]["masters"]["color"]["wait_cycles"].get<double>();
  ASSERT_GT(wa, 0);
  EXPECT_DOUBLE_EQ(c["metrics"]["bus.masters.color.wait_cycles"]["ratio"].get<double>(), wb / wa);
  // Same trace, same work.
  EXPECT_DOUBLE_EQ(c["metrics"]["work.raster.fragments"]["ratio"].get<double>(), 1.0);
  const json& d = c["config_differences"];
  ASSERT_EQ(d.size(), 2u) << d.dump();
  EXPECT_EQ(d["bus.width_bytes"]["a"], 16);
  EXPECT_EQ(d["bus.width_bytes"]["b"], 4);
  EXPECT_EQ(d["display.refresh_hz"]["b"], 75.0);
}

TEST_F(CompareTest, TableNamesTheDifferencesAndEverySection) {
  const auto r = run_gfxsim("compare " + path("a") + " " + path("b"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\n  bus\\.width_bytes +16 -> 4\n"))) << r.out;
  for (const char* s : {"\ntotal\n", "\nframes\n", "\nunits\n", "\nbus\n", "\nmemory\n", "\nvideo\n", "\ncaches\n",
                        "render_cycles.mean", "fps_gpu", "masters.color.wait_cycles", "row_misses", "frames[1].bottleneck"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST_F(CompareTest, KnownEditGivesKnownRatioAndDifference) {
  double busy = 0, underruns = 0;
  const std::string c = edited("c", [&](json& j) {
    busy = j["units"]["rop"]["busy_cycles"].get<double>();
    underruns = j["video"]["underruns"].get<double>();
    j["units"]["rop"]["busy_cycles"] = 3 * busy;
    j["video"]["underruns"] = underruns + 5;
    j["caches"]["color"]["hits"] = 3;
    j["caches"]["color"]["misses"] = 1;
    j["frames"][1]["bottleneck"] = "setup";
  });
  ASSERT_GT(busy, 0);
  const json r = compare_json(path("a"), c);
  EXPECT_DOUBLE_EQ(r["metrics"]["units.rop.busy_cycles"]["ratio"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(r["metrics"]["units.rop.busy_cycles"]["diff"].get<double>(), 2 * busy);
  EXPECT_DOUBLE_EQ(r["metrics"]["video.underruns"]["diff"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(r["metrics"]["caches.color.hit_rate"]["b"].get<double>(), 0.75);
  EXPECT_EQ(r["text"]["frames[1].bottleneck"]["b"], "setup");
  EXPECT_FALSE(r["text"]["frames[1].bottleneck"]["same"].get<bool>());
  EXPECT_TRUE(r["text"]["frames[0].bottleneck"]["same"].get<bool>());
  EXPECT_TRUE(r["config_differences"].empty());
}

TEST_F(CompareTest, ARunAgainstItselfHasRatiosOfOne) {
  const json r = compare_json(path("a"), path("a"));
  for (const auto& [key, m] : r["metrics"].items()) {
    EXPECT_EQ(m["a"], m["b"]) << key;
    if (!m["ratio"].is_null()) {
      EXPECT_DOUBLE_EQ(m["ratio"].get<double>(), 1.0) << key;
    }
  }
  EXPECT_TRUE(r["config_differences"].empty());
}

void expect_bad(const std::string& args, const std::string& message) {
  const auto r = run_gfxsim("compare " + args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << "expected '" << message << "' in:\n" << r.out;
}

TEST_F(CompareTest, BadInputExitsTwoNamingTheFile) {
  const std::string a = path("a");
  expect_bad(a + " " + path("missing"), path("missing") + ": no such folder");
  fs::create_directories(*dir_ / "empty");
  expect_bad(path("empty") + " " + a, path("empty") + ": no report.json in this folder");
  fs::create_directories(*dir_ / "broken");
  write_file(*dir_ / "broken/report.json", "{\"gfxsim_report\": 1, \"total\": ");
  expect_bad(a + " " + path("broken"), path("broken") + "/report.json: byte ");
  fs::create_directories(*dir_ / "other");
  write_file(*dir_ / "other/report.json", "{\"cycles\": 3}");
  expect_bad(a + " " + path("other"), path("other") + "/report.json: not a gfxsim report");
  expect_bad(a + " " + edited("v2", [](json& j) { j["gfxsim_report"] = 2; }), "report versions differ");
  expect_bad(edited("v3", [](json& j) { j["gfxsim_report"] = 3; }) + " " + path("v3"),
             "report version 3, this gfxsim reads version 1");
  expect_bad(a + " " + edited("typed", [](json& j) { j["units"]["rop"]["busy_cycles"] = "many"; }),
             "field 'units.rop.busy_cycles': expected a number, got string");
  expect_bad(a + " " + edited("frames", [](json& j) { j["frames"] = 7; }),
             "field 'frames': expected an array");
  expect_bad(a, "dir_b is required");
}

}  // namespace
}  // namespace gfx
