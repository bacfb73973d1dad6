// Every mode converges toward `analytic` as its sample count grows: on the
// radial and comb scenes (64x64, so the suite stays fast) the RMSE against
// analytic falls with each step of ssaa (ordered and rotated, 4 to 256)
// and msaa (2 to 16), and line samples beat no antialiasing.
#include <gtest/gtest.h>

#include "aa_test_util.h"

namespace gfx::aa_test {
namespace {

struct Scene {
  const char* name;
  const char* gen_args;
};

class Convergence : public ::testing::TestWithParam<Scene> {
 protected:
  void SetUp() override {
    trace_ = timed_test::gen(std::string(GetParam().gen_args) + " --size 64x64", dir_ / "scene.gtrb");
    reference_ = render(trace_, mode_sets("analytic", 1), dir_, "analytic");
    ASSERT_EQ(reference_.width, 64u);
  }
  double error_of(const std::string& args, const std::string& tag) {
    const Image im = render(trace_, args, dir_, tag);
    if (im.width != reference_.width) return 1e9;
    return rmse(im, reference_);
  }
  std::vector<double> errors(const std::string& mode, const std::vector<int>& counts,
                             const std::vector<std::string>& extra = {}) {
    std::vector<double> e;
    for (int n : counts) e.push_back(error_of(mode_sets(mode, n, extra), mode + std::to_string(n)));
    return e;
  }
  TempDir dir_{"aa_conv"};
  fs::path trace_;
  Image reference_;
};

void expect_falling(const std::vector<double>& e, const std::string& what) {
  for (size_t i = 1; i < e.size(); ++i) EXPECT_LT(e[i], e[i - 1]) << what << ": step " << i << " of " << e.size();
}

TEST_P(Convergence, OrderedSupersampling) {
  const auto e = errors("ssaa", {4, 16, 64, 256});
  expect_falling(e, "ssaa ordered");
  // An edge through an N x N grid is off by up to 1/N: from N = 2 to 16
  // the error falls about 8-fold (measured: 11.6 on radial, 9.1 on comb).
  EXPECT_LT(e.back(), e.front() / 4) << e.front() << " -> " << e.back();
}

TEST_P(Convergence, RotatedSupersampling) {
  const auto e = errors("ssaa", {4, 16, 64, 256}, {"raster.aa_pattern=rotated"});
  expect_falling(e, "ssaa rotated");
  EXPECT_LT(e.back(), e.front() / 4) << e.front() << " -> " << e.back();
}

TEST_P(Convergence, Multisampling) { expect_falling(errors("msaa", {2, 4, 8, 16}), "msaa"); }

TEST_P(Convergence, LineSamplesBeatNone) {
  const double none = error_of("", "none");
  const double line = error_of(mode_sets("line", 1), "line");
  EXPECT_LT(line, none / 2) << "none " << none << ", line " << line;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Convergence,
                         ::testing::Values(Scene{"radial", "radial --count 16"}, Scene{"comb", "comb --count 12"}),
                         [](const ::testing::TestParamInfo<Scene>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace gfx::aa_test
