#include "aa/aa_options.h"

#include <fmt/format.h>

namespace gfx {

AaOptions aa_options(const RasterParams& p) {
  AaOptions o;
  if (p.aa == "ssaa") o.mode = AaMode::Ssaa;
  else if (p.aa == "msaa") o.mode = AaMode::Msaa;
  else if (p.aa == "line") o.mode = AaMode::Line;
  else if (p.aa == "analytic") o.mode = AaMode::Analytic;
  o.samples = static_cast<int>(p.samples);
  o.pattern = p.aa_keys.aa_pattern == "rotated" ? SsaaPattern::Rotated : SsaaPattern::Ordered;
  o.filter = p.aa_keys.aa_filter == "tent" ? AaFilter::Tent : p.aa_keys.aa_filter == "mitchell" ? AaFilter::Mitchell : AaFilter::Box;
  o.filter_scale = p.aa_keys.aa_filter_scale;
  o.line_blend = p.aa_keys.line_blend == "step" ? LineBlend::Step : p.aa_keys.line_blend == "linear" ? LineBlend::Linear : LineBlend::Hermite;
  o.line_blend_width = p.aa_keys.line_blend_width;
  o.line_color_weight = p.aa_keys.line_color_weight;
  o.fill = p.fill_convention == "top_left" ? FillConvention::TopLeft : FillConvention::BottomLeft;
  return o;
}

const char* aa_mode_name(AaMode m) {
  switch (m) {
    case AaMode::Ssaa: return "ssaa";
    case AaMode::Msaa: return "msaa";
    case AaMode::Line: return "line";
    case AaMode::Analytic: return "analytic";
    default: return "none";
  }
}

const char* aa_filter_name(AaFilter f) {
  switch (f) {
    case AaFilter::Tent: return "tent";
    case AaFilter::Mitchell: return "mitchell";
    default: return "box";
  }
}

std::string aa_config_error(const RasterParams& p, bool timed) {
  const int64_t n = p.samples;
  if (p.aa == "ssaa" && n != 4 && n != 16 && n != 64 && n != 256)
    return fmt::format("raster.samples: expected 4, 16, 64 or 256 (N x N) with raster.aa = ssaa, got {}", n);
  if (p.aa == "msaa" && n != 2 && n != 4 && n != 8 && n != 16)
    return fmt::format("raster.samples: expected 2, 4, 8 or 16 (the D3D/Vulkan standard patterns) with raster.aa = msaa, got {}", n);
  if ((p.aa == "none" || p.aa == "line" || p.aa == "analytic") && n != 1)
    return fmt::format("raster.samples: expected 1 with raster.aa = {} (samples apply to ssaa and msaa), got {}", p.aa, n);
  if (p.aa == "analytic" && timed)
    return "raster.aa: analytic is the software reference and has no hardware cost model; expected sim.mode = functional";
  if (p.aa == "msaa" && p.aa_keys.aa_pattern != "ordered")
    return "raster.aa_pattern: expected ordered with raster.aa = msaa (its positions are the standard ones), got " + p.aa_keys.aa_pattern;
  return {};
}

}  // namespace gfx
