// The point-sampled antialiasing modes: supersampling (a colour per
// sample) and multisampling (one colour per pixel, coverage and depth per
// sample), with their sample buffers and the resolve into the colour
// buffer. Also the fallback of `analytic` (1024 samples, replayed in bands).
//
// Sample buffers hold, per pixel, `slots` = 4 ceil(S / 4) RGBA8 colours and
// as many Z24X8 depths, pixel after pixel (row-major), so that the samples
// of a pixel are contiguous in memory (a tile of pixels is a rectangle of
// bytes) and each 16 of them form one 4 x 4 block for the depth and ROP
// cores: depth test, blending and colour masks are exactly the non-AA
// pipeline's, per sample.
//
// Simplified: colour and depth are evaluated from the setup's planes at the
// sample position (ssaa) or at the pixel centre (msaa colour); no centroid
// sampling. A resolve with a filter wider than the pixel reads neighbours
// only within the buffer's rows (a band replay resolves with box only).
#pragma once

#include <cstdint>
#include <vector>

#include "aa/aa_filter.h"
#include "aa/aa_prim.h"
#include "aa/aa_stats.h"
#include "aa/sample_pattern.h"
#include "common/surface.h"
#include "depth/depth_core.h"
#include "rop/rop_core.h"

namespace gfx {

// A 4 x 4 pixel block that a draw touched, for the timing model's caches.
struct TouchedBlock {
  int x, y;  // multiples of 4
  bool color_written, depth_accessed;
};

class PointSampler {
 public:
  void configure(const SamplePattern& p, AaFilter f, double scale, FillConvention fill, bool shade_per_sample);
  int samples() const { return pattern_.count(); }
  int slots() const { return slots_; }
  static uint64_t buffer_bytes(int width, int rows, int samples);  // each of colour and depth

  // Storage for width x rows pixels starting at row `row0` of the surface;
  // color/depth: memory of buffer_bytes() each, or null to own it. The
  // buffers then hold GL's initial values (colour 0, depth 1).
  void resize(int width, int rows, int row0, uint8_t* color = nullptr, uint32_t* depth = nullptr);
  void draw(const AaPrim& p);
  void clear(const AaClear& c);
  // Writes rows [row0, row0 + rows) of `out`.
  void resolve(const ColorSurface& out);

  void set_record_touches(bool on) { record_touches_ = on; }
  const std::vector<TouchedBlock>& touches() const { return touches_; }
  AaStats& stats() { return stats_; }
  const AaStats& stats() const { return stats_; }

 private:
  void draw_pixel(const AaPrim& p, const class SampleCoverage& cov, int px, int py, bool inside, TouchedBlock& tb);
  uint32_t pixel_index(int px, int py) const { return static_cast<uint32_t>((py - row0_) * width_ + px); }

  SamplePattern pattern_;
  std::vector<float> ox_, oy_;  // offsets in pixels
  std::vector<ResolveTap> taps_;
  bool box_ = true;
  FillConvention fill_ = FillConvention::BottomLeft;
  bool per_sample_ = true;
  int slots_ = 4;
  int width_ = 0, rows_ = 0, row0_ = 0;
  std::vector<uint8_t> own_color_;
  std::vector<uint32_t> own_depth_;
  ColorSurface color_;
  DepthSurface depth_;
  DepthCore depth_core_;
  RopCore rop_;
  bool record_touches_ = false;
  std::vector<TouchedBlock> touches_;
  AaStats stats_;
};

}  // namespace gfx
