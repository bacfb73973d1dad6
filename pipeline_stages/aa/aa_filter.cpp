#include "aa/aa_filter.h"

#include <algorithm>
#include <cmath>

namespace gfx {
namespace {

double mitchell(double x) {
  constexpr double B = 1.0 / 3.0, C = 1.0 / 3.0;
  x = std::fabs(x);
  if (x < 1) return ((12 - 9 * B - 6 * C) * x * x * x + (-18 + 12 * B + 6 * C) * x * x + (6 - 2 * B)) / 6;
  if (x < 2) return ((-B - 6 * C) * x * x * x + (6 * B + 30 * C) * x * x + (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6;
  return 0;
}

}  // namespace

double filter_radius(AaFilter f, double scale) {
  switch (f) {
    case AaFilter::Tent: return scale;
    case AaFilter::Mitchell: return 2 * scale;
    default: return 0.5 * scale;
  }
}

double filter_value(AaFilter f, double scale, double x) {
  const double u = x / scale;
  switch (f) {
    case AaFilter::Tent: return std::max(0.0, 1 - std::fabs(u));
    case AaFilter::Mitchell: return mitchell(u);
    default: return (u >= -0.5 && u < 0.5) ? 1.0 : 0.0;  // half-open: a sample on the border belongs to one pixel
  }
}

std::vector<ResolveTap> resolve_taps(const SamplePattern& p, AaFilter f, double scale) {
  std::vector<ResolveTap> taps;
  const int reach = static_cast<int>(std::ceil(filter_radius(f, scale) + 0.5));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      for (int s = 0; s < p.count(); ++s) {
        // The sample of pixel (dx, dy) as seen from this pixel's centre.
        const double x = dx + static_cast<double>(p.at[s].x) / kSampleUnit;
        const double y = dy + static_cast<double>(p.at[s].y) / kSampleUnit;
        const double w = filter_value(f, scale, x) * filter_value(f, scale, y);
        if (w != 0) taps.push_back({dx, dy, s, static_cast<float>(w)});
      }
  return taps;
}

bool is_own_pixel_box(const std::vector<ResolveTap>& taps, int samples) {
  if (static_cast<int>(taps.size()) != samples) return false;
  for (const ResolveTap& t : taps)
    if (t.dx != 0 || t.dy != 0 || t.weight != 1.0f) return false;
  return true;
}

LineFilterTable::LineFilterTable(AaFilter f, double scale)
    : filter_(f), scale_(scale), radius_(filter_radius(f, scale)), s0_(kFilterTableSize + 1), s1_(kFilterTableSize + 1) {
  // Integrate f and t f(t) finely (midpoint rule, 64 steps per table
  // interval), then normalise f to unit area.
  constexpr int kSub = 64;
  const double h = 2 * radius_ / kFilterTableSize, dh = h / kSub;
  double a0 = 0, a1 = 0;
  s0_[0] = s1_[0] = 0;
  for (int i = 0; i < kFilterTableSize; ++i) {
    for (int k = 0; k < kSub; ++k) {
      const double t = -radius_ + i * h + (k + 0.5) * dh;
      const double v = filter_value(f, scale, t);
      a0 += v * dh;
      a1 += t * v * dh;
    }
    s0_[i + 1] = a0;
    s1_[i + 1] = a1;
  }
  for (int i = 0; i <= kFilterTableSize; ++i) {
    s0_[i] /= a0;
    s1_[i] /= a0;
  }
}

double LineFilterTable::lookup(const std::vector<double>& t, double u) const {
  const double pos = (u + radius_) / (2 * radius_) * kFilterTableSize;
  if (pos <= 0) return t.front();
  if (pos >= kFilterTableSize) return t.back();
  const int i = static_cast<int>(pos);
  const double frac = pos - i;
  return t[i] + (t[i + 1] - t[i]) * frac;
}

double LineFilterTable::relative(double u) const {
  return filter_value(filter_, scale_, u) / filter_value(filter_, scale_, 0.0);
}

}  // namespace gfx
