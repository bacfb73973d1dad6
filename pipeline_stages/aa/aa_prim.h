// What the antialiasing modes keep of a primitive and of a clear: the
// set-up primitive with the rectangle it may draw in and the per-fragment
// state (depth and blending), and a clear as the rectangle and values it
// writes. The deferred modes (line, analytic) record a frame as a list of
// these since the last clear that made earlier commands invisible.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "common/commands.h"
#include "common/render_state.h"
#include "setup/setup_core.h"

namespace gfx {

struct AaPrim {
  SetupTriangle t;
  PixelRect rect;  // viewport, scissor and surface (triangles); scissor and surface (lines, points)
  DepthState depth;
  BlendState blend;
};

struct AaClear {
  PixelRect rect;
  bool color = false, depth = false;
  bool color_mask[4] = {true, true, true, true};
  uint8_t rgba[4] = {0, 0, 0, 0};
  uint32_t depth24 = 0;
};

// The draw rectangle of a primitive (as the functional pipeline binds it)
// and a clear as it applies to a surface of the given size.
AaPrim make_aa_prim(const SetupTriangle& t, const RenderState& s, int width, int height);
AaClear make_aa_clear(const ClearCommand& c, int width, int height);

// Commands since the last clear that hid everything before it. A colour
// clear of the whole surface hides earlier draws unless one of them wrote
// depth (their depth still matters); a clear of colour and depth of the
// whole surface hides everything.
class AaFrame {
 public:
  using Command = std::variant<AaPrim, AaClear>;
  void add(const AaPrim& p);
  void add(const AaClear& c, int width, int height);
  void reset() { commands_.clear(); wrote_depth_ = false; }
  const std::vector<Command>& commands() const { return commands_; }
  // Whether every draw is opaque replacement without depth test: then the
  // visible surface is decided by draw order alone.
  bool painter_order_only() const;

 private:
  std::vector<Command> commands_;
  bool wrote_depth_ = false;
};

}  // namespace gfx
