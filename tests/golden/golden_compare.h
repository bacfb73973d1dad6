// Golden comparison: one trace, in memory, rendered by gfxsim's functional
// path (GlFrontEnd into a FunctionalPipeline) and by Mesa llvmpipe (the
// in-process OSMesa ReferenceRenderer), every presented frame compared pixel
// by pixel. Shared by the golden tests, the accuracy table and the
// functional benchmark, so that all three measure the same thing.
//
// A ReferenceRenderer can be reused across traces (llvmpipe's start-up and
// shader compiles are the cost), but GL state carries over from one trace to
// the next: reuse one only for traces that set every piece of state they
// depend on (each generator's set-up does, for its own family of scenes).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "call.h"
#include "functional_pipeline.h"
#include "image.h"
#include "reference_renderer.h"
#include "scenes.h"

namespace gfx::golden {

// The calls of a generated scene (throws gen::GenError for bad options).
std::vector<trace::Call> record_scene(const gen::GenOptions& opts);

// Where the glmark2 bunny lives on Debian (package glmark2-data).
inline constexpr const char* kBunnyPath = "/usr/share/glmark2/models/bunny.obj";

struct GfxsimRun {
  std::vector<Image> frames;
  PipelineStats stats;
  // GL errors and unmodelled calls noticed by the front end, one line each;
  // a golden scene must produce none (else the comparison is meaningless).
  std::vector<std::string> diagnostics;
};

// Renders through gfxsim's functional path, keeping every frame.
GfxsimRun render_gfxsim(const std::vector<trace::Call>& calls, const std::string& name = "<memory>");
// Renders through llvmpipe, keeping every frame.
std::vector<Image> render_reference(ref::ReferenceRenderer& renderer, const std::vector<trace::Call>& calls);

// Worst case over a trace's frames, plus where the first differing pixel is.
struct SceneDiff {
  uint64_t frames = 0;
  uint64_t pixels = 0;            // over all frames
  uint64_t differing_pixels = 0;  // over all frames (any of R, G, B, A)
  int max_abs_diff = 0;
  double max_rmse = 0;
  double min_psnr_db = 0;  // +infinity when every frame is identical
  // The first differing pixel (frame, x, y top-down), for reports.
  bool has_first = false;
  uint64_t first_frame = 0;
  uint32_t first_x = 0, first_y = 0;
  uint8_t expected[4]{}, got[4]{};  // llvmpipe, gfxsim
  double differing_fraction() const { return pixels ? double(differing_pixels) / double(pixels) : 0; }
  void add(const SceneDiff& o);  // accumulates another trace's figures
  std::string describe() const;  // one line: counts, max, PSNR, first differing pixel
};

// Compares frame lists (reference first); a different frame count or frame
// size is reported by throwing std::runtime_error.
SceneDiff compare_frames(const std::vector<Image>& reference, const std::vector<Image>& gfxsim);

struct SceneResult {
  SceneDiff diff;
  PipelineStats stats;
  std::vector<std::string> diagnostics;
};

// Renders `calls` both ways and compares them.
SceneResult compare_scene(ref::ReferenceRenderer& renderer, const std::vector<trace::Call>& calls,
                          const std::string& name = "<memory>");

}  // namespace gfx::golden
