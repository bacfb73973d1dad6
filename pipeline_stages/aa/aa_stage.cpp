#include "aa/aa_stage.h"

#include <algorithm>

#include "aa/exact_coverage.h"
#include "aa/sample_pattern.h"

namespace gfx {
namespace {

// Sample memory of one band of analytic's fallback (colour and depth).
constexpr uint64_t kFallbackBandBytes = uint64_t{64} << 20;

void add_into(AaStats& total, const AaStats& part) {
  const auto sum = [](uint64_t& a, uint64_t b) { a += b; };
  sum(total.prims, part.prims);
  sum(total.pixels_visited, part.pixels_visited);
  sum(total.pixels_partial, part.pixels_partial);
  sum(total.samples_tested, part.samples_tested);
  sum(total.samples_covered, part.samples_covered);
  sum(total.depth_tested, part.depth_tested);
  sum(total.depth_passed, part.depth_passed);
  sum(total.depth_writes, part.depth_writes);
  sum(total.shaded, part.shaded);
  sum(total.color_writes, part.color_writes);
  sum(total.blended, part.blended);
  sum(total.samples_cleared, part.samples_cleared);
  sum(total.resolve_taps, part.resolve_taps);
  sum(total.pixels_resolved, part.pixels_resolved);
}

}  // namespace

void AaStage::configure(const AaOptions& o) {
  options_ = o;
  stats_ = AaStats{};
  stats_.active = active();
  if (immediate()) {
    points_.configure(pattern_for(o), o.filter, o.filter_scale, o.fill, o.mode == AaMode::Ssaa);
  } else if (o.mode == AaMode::Line) {
    lines_.configure(o);
  } else if (o.mode == AaMode::Analytic) {
    points_.configure(pattern_for(o), AaFilter::Box, 1.0, o.fill, true);
  }
}

void AaStage::resize(int width, int height) {
  width_ = width;
  height_ = height;
  frame_.reset();
  if (immediate()) {
    const uint64_t bytes = PointSampler::buffer_bytes(width, height, points_.samples());
    if (storage_) {
      uint8_t* c = storage_("aa_color", bytes);
      auto* z = reinterpret_cast<uint32_t*>(storage_("aa_depth", bytes));
      points_.resize(width, height, 0, c, z);
    } else {
      points_.resize(width, height, 0);
    }
  } else if (options_.mode == AaMode::Line) {
    lines_.resize(width, height);
  }
}

void AaStage::draw(const SetupTriangle& t, const RenderState& s) {
  const AaPrim p = make_aa_prim(t, s, width_, height_);
  if (immediate()) {
    AaStats& st = points_.stats();
    st = AaStats{};
    points_.draw(p);
    add_into(stats_, st);
    return;
  }
  if (options_.mode == AaMode::Line) ++stats_.prims_binned;
  frame_.add(p);
}

void AaStage::clear(const ClearCommand& c) {
  const AaClear a = make_aa_clear(c, width_, height_);
  if (immediate()) {
    AaStats& st = points_.stats();
    st = AaStats{};
    points_.clear(a);
    add_into(stats_, st);
    return;
  }
  frame_.add(a, width_, height_);
}

void AaStage::resolve(const ColorSurface& out) {
  switch (options_.mode) {
    case AaMode::Ssaa:
    case AaMode::Msaa: {
      AaStats& st = points_.stats();
      st = AaStats{};
      points_.resolve(out);
      add_into(stats_, st);
      break;
    }
    case AaMode::Line: lines_.render(frame_, out, stats_); break;
    case AaMode::Analytic:
      if (frame_.painter_order_only()) ExactCoverage::render(frame_, options_.fill, out, stats_);
      else resolve_fallback(out);
      break;
    default: break;
  }
}

void AaStage::resolve_fallback(const ColorSurface& out) {
  const uint64_t row_bytes = 2 * PointSampler::buffer_bytes(width_, 1, points_.samples());
  const int band = static_cast<int>(std::max<uint64_t>(1, kFallbackBandBytes / std::max<uint64_t>(1, row_bytes)));
  for (int y0 = 0; y0 < height_; y0 += band) {
    const int rows = std::min(band, height_ - y0);
    points_.resize(width_, rows, y0);
    for (const AaFrame::Command& c : frame_.commands()) {
      if (const AaPrim* p = std::get_if<AaPrim>(&c)) points_.draw(*p);
      else points_.clear(std::get<AaClear>(c));
    }
    points_.resolve(out);
  }
  AaStats& st = points_.stats();
  add_into(stats_, st);
  st = AaStats{};
  ++stats_.fallback_frames;
}

}  // namespace gfx
