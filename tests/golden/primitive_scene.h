// A scene of every GL 1.x primitive mode for the golden tests, which the
// scene generators do not cover: random glBegin/glEnd batches of points,
// lines, line strips and loops (widths/sizes 1, 1.4, 2, 2.5, 3 and 5) or of
// triangles, strips, fans, quads, quad strips and polygons, flat or smooth,
// a colour per vertex, in the 2D window-coordinate set-up of the flat scenes
// (glOrtho over the window, no depth, blending or lighting). Vertices lie on
// the 1/256 grid, many on pixel centres and edges, some off the window so
// that primitives are clipped and points dropped. Deterministic for a seed.
//
// Each batch is its own draw by default: Mesa merges consecutive glBegin/
// glEnd pairs of one mode with no state change between them into one draw,
// and some of its choices are per draw (MESA_RULES.md sections 5 and 7), so
// a no-op state change (glDepthFunc, depth test off) separates them unless
// merging is what a test wants. GL_TRIANGLES batches never have exactly 9
// vertices: llvmpipe 22.3 (lp_setup_analyse_triangles, a special case for
// Windows Aero) draws nothing for a non-indexed, non-flat 9-vertex triangle
// draw whose last triangle has three equal window y, a Mesa defect not worth
// copying.
//
// Colours come as glColor3ub (what real programs send, so the byte-to-float
// conversion is part of the comparison) or as glColor3f of k/4096 (exact
// floats: the comparison then sees only rasterization and interpolation).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trace_io.h"

namespace gfx::golden {

inline const std::vector<std::string> kLineAndPointModes = {"GL_POINTS", "GL_LINES", "GL_LINE_STRIP",
                                                            "GL_LINE_LOOP"};
inline const std::vector<std::string> kPolygonModes = {"GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN",
                                                       "GL_QUADS",     "GL_QUAD_STRIP",     "GL_POLYGON"};

struct PrimitiveSceneOptions {
  uint64_t seed = 1;
  int width = 320, height = 240;
  int frames = 1;
  int batches = 300;  // glBegin/glEnd blocks per frame
  // What the batches draw from (each batch picks one of each at random).
  std::vector<std::string> modes = kLineAndPointModes;
  std::vector<double> sizes = {1, 1.4, 2, 2.5, 3, 5};  // glLineWidth / glPointSize
  std::vector<std::string> shade_models = {"GL_FLAT", "GL_SMOOTH"};
  bool ubyte_colours = true;  // glColor3ub, else glColor3f(k/4096)
  int reach = 48;             // largest step between a batch's vertices, pixels
  bool stay_inside = false;   // clamp vertices to the window: nothing is clipped
  bool separate_draws = true; // a no-op state change between batches
};

void gen_primitives(const PrimitiveSceneOptions& opts, trace::TraceWriter& out);

}  // namespace gfx::golden
