// Antialiasing in the raster stage (raster.aa, raster.samples): the hook the
// functional pipeline and the timed AA unit call for every set-up
// primitive, clear and present when a mode other than `none` is chosen.
// With `none` the stage is inactive and the ordinary per-pixel path draws.
//
//   ssaa, msaa  immediate: each primitive into the sample buffers
//               (point_sampler.h); present resolves them.
//   line        deferred: the frame is recorded and present runs the two
//               scanline passes of the line samples (line_sampler.h).
//   analytic    deferred: exact box-filtered coverage when the frame's
//               visibility is painter's order (exact_coverage.h), else
//               1024x ordered supersampling replayed in bands of rows.
//
// The recorded frame holds the commands since the last clear that hid
// everything before it (aa_prim.h), so a frame drawn without a clear
// still sees the earlier ones.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "aa/aa_options.h"
#include "aa/aa_prim.h"
#include "aa/aa_stats.h"
#include "aa/line_sampler.h"
#include "aa/point_sampler.h"
#include "common/commands.h"
#include "common/surface.h"
#include "setup/setup_core.h"

namespace gfx {

// Memory for a named sample buffer of `bytes`, zeroed (the timed model maps
// it into the simulated memory); by default the stage owns its buffers.
using AaStorage = std::function<uint8_t*(const std::string& region, uint64_t bytes)>;

class AaStage {
 public:
  void configure(const AaOptions& o);
  bool active() const { return options_.mode != AaMode::None; }
  const AaOptions& options() const { return options_; }
  void set_storage(AaStorage s) { storage_ = std::move(s); }

  // Only called when active(): a set-up primitive to draw into the AA
  // buffers (or to record), a clear of them, and the resolve into the
  // colour buffer at present.
  void resize(int width, int height);
  void draw(const SetupTriangle& t, const RenderState& s);
  void clear(const ClearCommand& c);
  void resolve(const ColorSurface& out);

  const AaStats& stats() const { return stats_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The point sampler of ssaa/msaa (for the timing model's caches).
  PointSampler& points() { return points_; }
  const PointSampler& points() const { return points_; }
  const LineSampler& lines() const { return lines_; }
  const AaFrame& frame() const { return frame_; }

 private:
  void resolve_fallback(const ColorSurface& out);
  bool immediate() const { return options_.mode == AaMode::Ssaa || options_.mode == AaMode::Msaa; }

  AaOptions options_;
  AaStorage storage_;
  int width_ = 0, height_ = 0;
  PointSampler points_;
  LineSampler lines_;
  AaFrame frame_;
  AaStats stats_;
};

}  // namespace gfx
