// Reconstruction filters of the antialiasing modes: box (1 px wide),
// tent (2 px) and Mitchell-Netravali with B = C = 1/3 (4 px), each
// optionally scaled. 2D filters are separable, F(x, y) = f(x) f(y).
//
// Point-sampled modes resolve with the taps of F over the samples of the
// pixel and its neighbours. Line samples use the 1D filter that stretching
// a line sample perpendicular to itself and filtering with F gives: the
// marginal f (the integral of F across the sample), normalised; it is
// applied through summed tables of f and of t f(t) (zeroth and first
// moments, so a colour that varies linearly along a segment is filtered
// exactly), sampled at kFilterTableSize points and interpolated linearly,
// as a hardware table would be.
#pragma once

#include <vector>

#include "aa/aa_options.h"
#include "aa/sample_pattern.h"

namespace gfx {

// The filter's value at x pixels from the centre (unnormalised), and its
// support radius: f(x) = 0 for |x| >= radius.
double filter_value(AaFilter f, double scale, double x);
double filter_radius(AaFilter f, double scale);

// One tap of a resolve: sample `sample` of the pixel (dx, dy) away.
struct ResolveTap {
  int dx, dy, sample;
  float weight;
};
// Taps of the 2D filter for a pattern (weights not normalised: a resolve
// divides by the sum of the taps that fall inside the surface).
std::vector<ResolveTap> resolve_taps(const SamplePattern& p, AaFilter f, double scale);
// True when the resolve is the plain average of the pixel's own samples.
bool is_own_pixel_box(const std::vector<ResolveTap>& taps, int samples);

inline constexpr int kFilterTableSize = 256;

// The summed 1D filter tables of a line sample spanning [-radius, radius].
class LineFilterTable {
 public:
  LineFilterTable() : LineFilterTable(AaFilter::Box, 1.0) {}
  LineFilterTable(AaFilter f, double scale);
  double radius() const { return radius_; }
  // Integrals over [-radius, u] of f and of t f(t), f normalised to unit area.
  double s0(double u) const { return lookup(s0_, u); }
  double s1(double u) const { return lookup(s1_, u); }
  // f(u) / f(0): the filter's relative weight at u.
  double relative(double u) const;

 private:
  double lookup(const std::vector<double>& t, double u) const;
  AaFilter filter_;
  double scale_, radius_;
  std::vector<double> s0_, s1_;
};

}  // namespace gfx
