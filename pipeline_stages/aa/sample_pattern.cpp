#include "aa/sample_pattern.h"

#include <cmath>
#include <stdexcept>

namespace gfx {
namespace {

// D3D11 standard sample positions (identical to Vulkan's standard sample
// locations) in 1/16 pixel from the centre, y down.
constexpr int kMsaa2[][2] = {{4, 4}, {-4, -4}};
constexpr int kMsaa4[][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
constexpr int kMsaa8[][2] = {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
constexpr int kMsaa16[][2] = {{1, 1},   {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5},  {5, 3},   {3, -5},
                              {-2, 6},  {0, -7},  {-4, -6}, {-6, 4}, {-8, 0},  {7, -4}, {6, 7}, {-7, -8}};

template <size_t N>
SamplePattern from_sixteenths(const int (&p)[N][2]) {
  SamplePattern s;
  for (const auto& o : p) s.at.push_back({o[0] * (kSampleUnit / 16), o[1] * (kSampleUnit / 16)});
  return s;
}

}  // namespace

SamplePattern ordered_pattern(int n) {
  if (n < 1 || n > 32 || (kSampleUnit % (2 * n)) != 0) throw std::invalid_argument("ordered_pattern: n must divide 256");
  SamplePattern s;
  const int step = kSampleUnit / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.at.push_back({step * i + step / 2 - kSampleUnit / 2, step * j + step / 2 - kSampleUnit / 2});
  return s;
}

SamplePattern rotated_pattern(int n) {
  const int n2 = n * n;
  if (n < 1 || n > 16 || (kSampleUnit % (2 * n2)) != 0) throw std::invalid_argument("rotated_pattern: n must be 1, 2, 4, 8 or 16");
  SamplePattern s;
  const int step = kSampleUnit / n2;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int col = ((n * i - j) % n2 + n2) % n2, row = i + n * j;
      s.at.push_back({step * col + step / 2 - kSampleUnit / 2, step * row + step / 2 - kSampleUnit / 2});
    }
  return s;
}

SamplePattern standard_msaa_pattern(int samples) {
  switch (samples) {
    case 1: return SamplePattern{{{0, 0}}};
    case 2: return from_sixteenths(kMsaa2);
    case 4: return from_sixteenths(kMsaa4);
    case 8: return from_sixteenths(kMsaa8);
    case 16: return from_sixteenths(kMsaa16);
    default: throw std::invalid_argument("standard_msaa_pattern: 1, 2, 4, 8 or 16 samples");
  }
}

SamplePattern pattern_for(const AaOptions& o) {
  switch (o.mode) {
    case AaMode::Msaa: return standard_msaa_pattern(o.samples);
    case AaMode::Analytic: return ordered_pattern(static_cast<int>(std::lround(std::sqrt(o.analytic_fallback_samples))));
    default: {
      const int n = static_cast<int>(std::lround(std::sqrt(o.samples)));
      return o.pattern == SsaaPattern::Rotated ? rotated_pattern(n) : ordered_pattern(n);
    }
  }
}

}  // namespace gfx
