// `none` is the non-antialiased pipeline bit for bit (whatever the other
// AA keys say), bad key combinations are config errors naming the key with
// exit status 2, and in timed mode the AA unit's work and its sample
// buffers' traffic show in the report and on the bus.
#include <gtest/gtest.h>

#include "aa_test_util.h"

namespace gfx::aa_test {
namespace {

const std::string kGears = std::string(GFXSIM_SOURCE_DIR) + "/traces/recorded/gears.trace";
// Every AA key but raster.aa set away from its default: with aa = none
// none of them may change a pixel or a cycle.
const std::string kOtherAaKeys = timed_test::sets({"raster.aa=none", "raster.aa_pattern=rotated",
                                                   "raster.aa_filter=mitchell", "raster.line_blend=step",
                                                   "raster.line_color_weight=false", "raster.aa_cache_kib=1"});

void expect_same_frames(const fs::path& a, const fs::path& b, int frames) {
  for (int f = 0; f < frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    ASSERT_TRUE(fs::exists(a / "frames" / name)) << a / "frames" / name;
    EXPECT_EQ(read_png((a / "frames" / name).string()), read_png((b / "frames" / name).string())) << name;
  }
}

void expect_none_is_default(const fs::path& trace, const std::string& mode, int frames, const TempDir& dir) {
  const std::string sim = " --set sim.mode=" + mode;
  const auto plain = timed_test::run_report(trace, dir / "plain", sim);
  const auto none = timed_test::run_report(trace, dir / "none", sim + kOtherAaKeys);
  expect_same_frames(dir / "plain", dir / "none", frames);
  ASSERT_TRUE(plain.contains("total") && none.contains("total"));
  EXPECT_EQ(plain.at("total").dump(), none.at("total").dump()) << "totals differ under raster.aa = none";
}

TEST(AaNone, RandomSceneIsThePlainPipelineFunctional) {
  TempDir dir("aa_none_f");
  const fs::path trace = timed_test::gen("random --size 96x72 --count 300 --frames 2", dir / "random.gtrb");
  expect_none_is_default(trace, "functional", 2, dir);
}

TEST(AaNone, RandomSceneIsThePlainPipelineTimed) {
  TempDir dir("aa_none_t");
  const fs::path trace = timed_test::gen("random --size 96x72 --count 300 --frames 2", dir / "random.gtrb");
  expect_none_is_default(trace, "timed", 2, dir);
}

TEST(AaNone, RecordedGearsIsThePlainPipeline) {
  TempDir dir("aa_none_g");
  expect_none_is_default(kGears, "functional", 2, dir);
}

struct BadCombination {
  const char* name;
  std::string args;
  const char* key;  // the key the message must start with
};

class AaConfigError : public ::testing::TestWithParam<BadCombination> {};

TEST_P(AaConfigError, NamesTheKeyAndExitsTwo) {
  TempDir dir("aa_bad");
  const fs::path trace = dir / "t.gtr";
  write_file(trace, white_polygons_trace(8, 8, {{1, 1, 6, 1, 3, 6}}));
  const Result r = gfxsim("run " + trace.string() + " --out " + (dir / "out").string() + " -q" + GetParam().args);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(std::string("error: ") + GetParam().key + ":"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "frames" / "frame_0000.png"));
}

INSTANTIATE_TEST_SUITE_P(
    Keys, AaConfigError,
    ::testing::Values(BadCombination{"msaa3", mode_sets("msaa", 3), "raster.samples"},
                      BadCombination{"msaa32", mode_sets("msaa", 32), "raster.samples"},
                      BadCombination{"ssaa8", mode_sets("ssaa", 8), "raster.samples"},
                      BadCombination{"line4", mode_sets("line", 4), "raster.samples"},
                      BadCombination{"none4", mode_sets("none", 4), "raster.samples"},
                      BadCombination{"msaa_rotated", mode_sets("msaa", 4, {"raster.aa_pattern=rotated"}), "raster.aa_pattern"},
                      BadCombination{"analytic_timed", mode_sets("analytic", 1, {"sim.mode=timed"}), "raster.aa"},
                      BadCombination{"unknown_mode", timed_test::sets({"raster.aa=fxaa"}), "raster.aa"}),
    [](const ::testing::TestParamInfo<BadCombination>& i) { return std::string(i.param.name); });

// The AA unit's work is charged and its sample buffers move through the
// bus: ssaa 16 reads its 16 samples per pixel at the resolve (the colour
// master's bytes grow by at least that), the line passes write and read the
// 8-byte intermediate buffer, and depth-tested msaa sends per-sample depth.
double master_bytes(const nlohmann::json& r, const char* m) { return r.at("bus").at("masters").at(m).at("bytes").get<double>(); }
double stat(const nlohmann::json& r, const char* k) { return r.at("total").at(k).at("value").get<double>(); }
double render_cycles(const nlohmann::json& r) {
  double c = 0;
  for (const auto& f : r.at("frames")) c += f.at("render_cycles").get<double>();
  return c;
}

TEST(AaTimed, SampleBuffersGoThroughTheBus) {
  TempDir dir("aa_timed");
  const fs::path trace = timed_test::gen("radial --size 64x48 --count 16", dir / "radial.gtrb");
  const std::string timed = " --no-frames --set sim.mode=timed";
  const auto none = timed_test::run_report(trace, dir / "none", timed);
  const auto ssaa = timed_test::run_report(trace, dir / "ssaa", timed + mode_sets("ssaa", 16));
  const auto line = timed_test::run_report(trace, dir / "line", timed + mode_sets("line", 1));
  ASSERT_TRUE(none.contains("bus") && ssaa.contains("bus") && line.contains("bus"));
  const double pixels = 64 * 48;
  EXPECT_EQ(stat(ssaa, "aa.prims"), 16);
  EXPECT_GT(stat(ssaa, "aa.samples_covered"), 0);
  EXPECT_GT(ssaa.at("units").at("aa").at("busy_cycles").get<double>(), 0);
  EXPECT_GE(master_bytes(ssaa, "color") - master_bytes(none, "color"), pixels * 16 * 4) << "resolve read of the samples";
  EXPECT_GT(render_cycles(ssaa), render_cycles(none));
  EXPECT_GT(stat(line, "aa.span_inserts"), 0);
  EXPECT_GT(line.at("units").at("aa").at("busy_cycles").get<double>(), 0);
  EXPECT_GE(master_bytes(line, "color"), pixels * (8 + 8 + 4)) << "intermediate write and read, colour buffer write";
}

TEST(AaTimed, MultisampledDepthGoesThroughTheBus) {
  TempDir dir("aa_timed_z");
  const fs::path trace = timed_test::gen("sphere --size 64x48 --count 400", dir / "sphere.gtrb");
  const auto msaa = timed_test::run_report(trace, dir / "msaa", " --no-frames --set sim.mode=timed" + mode_sets("msaa", 4));
  ASSERT_TRUE(msaa.contains("bus"));
  EXPECT_GT(stat(msaa, "aa.depth_tested"), 0);
  EXPECT_GT(master_bytes(msaa, "depth"), 0);
  EXPECT_LT(stat(msaa, "aa.shaded"), stat(msaa, "aa.samples_covered")) << "msaa shades once per pixel";
}

// The functional cores make the image, the timed units add only time: the
// same frames in both modes, on a 2D scene and a depth-tested one.
TEST(AaTimed, FramesEqualFunctional) {
  TempDir dir("aa_same");
  const fs::path radial = timed_test::gen("radial --size 64x48 --count 16", dir / "radial.gtrb");
  const fs::path sphere = timed_test::gen("sphere --size 64x48 --count 400", dir / "sphere.gtrb");
  for (const fs::path& trace : {radial, sphere})
    for (const std::string& m : {mode_sets("ssaa", 16), mode_sets("msaa", 4), mode_sets("line", 1)}) {
      const Image f = render(trace, m, dir, "f");
      const Image t = render(trace, m + " --set sim.mode=timed", dir, "t");
      ASSERT_GT(f.width, 0u);
      EXPECT_EQ(f, t) << trace.filename() << m;
    }
}

}  // namespace
}  // namespace gfx::aa_test
