// Antialiasing in the raster stage (raster.aa, raster.samples): the hook the
// functional pipeline and the timed units call for every primitive, clear
// and present when a mode other than `none` is chosen. With `none` the
// stage is inactive and the ordinary per-pixel path draws; see issue 6.
#pragma once

#include <string>

#include "common/commands.h"
#include "common/surface.h"
#include "setup/setup_core.h"

namespace gfx {

struct AaOptions {
  std::string mode = "none";  // none | (issue 6: ssaa, msaa, line, analytic)
  int samples = 1;
};

class AaStage {
 public:
  void configure(const AaOptions& o) { options_ = o; }
  bool active() const { return options_.mode != "none"; }
  const AaOptions& options() const { return options_; }

  // Only called when active(): a set-up primitive to draw into the AA
  // buffers, a clear of them, and the resolve into the colour buffer at
  // present.
  void resize(int width, int height) { width_ = width; height_ = height; }
  void draw(const SetupTriangle& t, const RenderState& s) { (void)t; (void)s; }
  void clear(const ClearCommand& c) { (void)c; }
  void resolve(const ColorSurface& out) { (void)out; }

 private:
  AaOptions options_;
  int width_ = 0, height_ = 0;
};

}  // namespace gfx
