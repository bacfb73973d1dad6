// The antialiasing modes and their options (raster.aa, raster.samples and
// the raster.aa_* / raster.line_* keys), parsed once from RasterParams and
// checked together: which sample counts each mode accepts is a property of
// the mode, so the check lives here and Config::load reports it.
#pragma once

#include <cstdint>
#include <string>

#include "common/params.h"
#include "setup/setup_core.h"

namespace gfx {

enum class AaMode : uint8_t { None, Ssaa, Msaa, Line, Analytic };
enum class SsaaPattern : uint8_t { Ordered, Rotated };
enum class AaFilter : uint8_t { Box, Tent, Mitchell };
enum class LineBlend : uint8_t { Hermite, Step, Linear };

struct AaOptions {
  AaMode mode = AaMode::None;
  int samples = 1;
  SsaaPattern pattern = SsaaPattern::Ordered;
  AaFilter filter = AaFilter::Box;
  double filter_scale = 1.0;       // support = the filter's natural support times this
  LineBlend line_blend = LineBlend::Hermite;
  double line_blend_width = 1.0;   // Hermite ramp width around t = 1/2 (1: the whole [0, 1])
  bool line_color_weight = true;   // edge weights times the colour change across the edge
  int analytic_fallback_samples = 1024;  // point samples of `analytic` when exact visibility is out of reach
  FillConvention fill = FillConvention::BottomLeft;  // ownership of samples exactly on an edge
};

AaOptions aa_options(const RasterParams& p);
const char* aa_mode_name(AaMode m);
const char* aa_filter_name(AaFilter f);

// Empty when the combination of keys is valid, else what is wrong, naming
// the key ("raster.samples: expected ..., got ..."). `timed`: sim.mode.
std::string aa_config_error(const RasterParams& p, bool timed);

}  // namespace gfx
