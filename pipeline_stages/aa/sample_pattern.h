// Sample positions inside a pixel for the point-sampled modes: offsets
// from the pixel centre in 1/512 pixel (device coordinates, y down), so
// that every pattern here is exact: ordered N x N grids (N <= 32), the
// rotated grid (N <= 16) and the D3D/Vulkan standard multisample patterns
// (1/16 pixel).
//
// Rotated: the N x N grid turned by atan(1/N): sample (i, j) at
// ((N i - j) mod N^2 + 1/2) / N^2 across and (i + N j + 1/2) / N^2 down,
// so every one of the N^2 sub-columns and sub-rows holds exactly one
// sample (N-rooks), as rotated-grid supersampling (RGSS) does for N = 2.
#pragma once

#include <cstdint>
#include <vector>

#include "aa/aa_options.h"

namespace gfx {

inline constexpr int kSampleUnit = 512;  // offsets are in 1/512 pixel

struct SampleOffset {
  int x, y;  // 1/512 pixel from the pixel centre, in [-256, 256)
};

struct SamplePattern {
  std::vector<SampleOffset> at;
  int count() const { return static_cast<int>(at.size()); }
};

SamplePattern ordered_pattern(int n);  // n x n
SamplePattern rotated_pattern(int n);  // n x n, rotated
SamplePattern standard_msaa_pattern(int samples);  // 1, 2, 4, 8 or 16
// The pattern a mode uses (ssaa, msaa, and analytic's fallback).
SamplePattern pattern_for(const AaOptions& o);

}  // namespace gfx
