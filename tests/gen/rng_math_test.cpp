// The generators' own random numbers and angle helper.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "emit.h"
#include "rng.h"

namespace gfx::gen {
namespace {

TEST(Rng, SameSeedSameStreamOtherSeedOtherStream) {
  Rng a(42), b(42), c(43);
  std::vector<uint64_t> va, vb, vc;
  for (int i = 0; i < 100; ++i) va.push_back(a.next()), vb.push_back(b.next()), vc.push_back(c.next());
  EXPECT_EQ(va, vb);
  EXPECT_NE(va, vc);
}

TEST(Rng, BelowIsInRangeAndRoughlyUniform) {
  Rng r(1);
  constexpr uint64_t kBins = 7;
  constexpr int kDraws = 70000;
  std::vector<int> hist(kBins);
  for (int i = 0; i < kDraws; ++i) {
    const uint64_t v = r.below(kBins);
    ASSERT_LT(v, kBins);
    ++hist[v];
  }
  double chi2 = 0;
  for (int h : hist) chi2 += (h - kDraws / 7.0) * (h - kDraws / 7.0) / (kDraws / 7.0);
  EXPECT_LT(chi2, 22.5);  // p = 0.001 for 6 degrees of freedom
}

TEST(Rng, BetweenReachesBothEnds) {
  Rng r(9);
  bool lo = false, hi = false;
  for (int i = 0; i < 1000; ++i) {
    const int64_t v = r.between(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    lo |= v == -2, hi |= v == 2;
  }
  EXPECT_TRUE(lo && hi);
  EXPECT_EQ(r.between(5, 5), 5);
}

TEST(TurnFraction, ExactAtQuartersAndMirrorSymmetric) {
  for (int64_t n : {4, 8, 12, 64, 142, 1000}) {
    const CosSin q1 = turn_fraction(n / 4, n), q2 = turn_fraction(n / 2, n);
    if (n % 4 == 0) {
      EXPECT_EQ(q1.c, 0.0);
      EXPECT_FALSE(std::signbit(q1.c));
      EXPECT_EQ(q1.s, 1.0);
    }
    EXPECT_EQ(q2.c, -1.0);
    EXPECT_EQ(q2.s, 0.0);
    EXPECT_FALSE(std::signbit(q2.s));
    for (int64_t k = 0; k < n; ++k) {
      const CosSin a = turn_fraction(k, n), m = turn_fraction(n - k, n);
      EXPECT_EQ(a.c, m.c);
      EXPECT_EQ(a.s, -m.s + 0.0);
      EXPECT_NEAR(a.c, std::cos(2 * M_PI * k / n), 4e-15);
      EXPECT_NEAR(a.s, std::sin(2 * M_PI * k / n), 4e-15);
    }
  }
}

}  // namespace
}  // namespace gfx::gen
