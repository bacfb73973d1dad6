// Lit, smooth-shaded, depth-tested scenes against Mesa llvmpipe: no channel
// off by more than 2/255 and PSNR >= 45 dB in every frame (issue 3). Vertex
// lighting is float in both, but not the same float operations in the same
// order, so a vertex colour may differ in its last bits and flip a rounding
// after interpolation (MESA_RULES.md section 12): exact equality is not the
// claim here.
#include <filesystem>

#include "golden_test_util.h"

namespace gfx::golden::testing {
namespace {

constexpr int kLitMaxDiff = 2;
constexpr double kLitMinPsnrDb = 45;

class GoldenLit : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = skip_reason(renderer_); !why.empty()) GTEST_SKIP() << why;
  }

  void expect_close(const std::string& name) {
    const GoldenGroup group = golden_group(name);
    ASSERT_EQ(group.tolerance, Tolerance::Lit);
    const auto outcomes = run_group(renderer_, group);
    for (const auto& o : outcomes) {
      expect_meaningful(o);
      EXPECT_GT(o.result.stats.depth.tested, 0u) << o.label << ": the depth test never ran";
      EXPECT_LE(o.result.diff.max_abs_diff, kLitMaxDiff) << o.label << ": " << o.result.diff.describe();
      EXPECT_GE(o.result.diff.min_psnr_db, kLitMinPsnrDb) << o.label << ": " << o.result.diff.describe();
    }
    record_figures(name, total_of(outcomes));
  }

  ref::ReferenceRenderer renderer_;
};

TEST_F(GoldenLit, Sphere) { expect_close("sphere"); }
TEST_F(GoldenLit, BunnyMesh) {
  if (!std::filesystem::exists(kBunnyPath)) GTEST_SKIP() << kBunnyPath << " is missing (Debian package glmark2-data)";
  expect_close("mesh_bunny");
}

}  // namespace
}  // namespace gfx::golden::testing
