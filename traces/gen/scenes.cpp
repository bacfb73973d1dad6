// The scene table and option checking.
#include "scenes.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace gfx::gen {
namespace {

// Streaming scenes (random, tiny) may run long; this caps count x frames so a
// typo cannot ask for a trace of terabytes.
constexpr uint64_t kMaxStreamedTriangles = uint64_t{1} << 26;

constexpr std::array<SceneInfo, 7> kScenes = {{
    {"radial", "Siemens star of thin white triangles around the centre (antialiasing)",
     "spokes", 64, 2, false, false, gen_radial},
    {"comb", "row of long thin white triangles, 2 px wide down to sub-pixel (antialiasing)",
     "teeth", 32, 1, false, false, gen_comb},
    {"random", "random flat-coloured triangles, 1..256 px, vertices on the 1/256 grid",
     "triangles per frame", 1000, 1, true, false, gen_random},
    {"tiny", "tiny flat triangles on and around pixel centres and edges (fill convention)",
     "triangles per frame", 2000, 1, true, false, gen_tiny},
    {"sphere", "lit, smooth-shaded, depth-tested UV sphere turning once over the frames",
     "triangles (about)", 20000, 8, false, false, gen_sphere},
    {"fill", "overlapping full-screen flat quads (fill rate, bandwidth)", "quads", 8, 1, false,
     false, gen_fill},
    {"mesh", "OBJ/PLY/OFF/3DS mesh through assimp, lit, turning once over the frames", "", 0, 0,
     false, true, gen_mesh},
}};

const SceneInfo& scene_or_throw(const GenOptions& opts) {
  if (const SceneInfo* s = find_scene(opts.scene)) return *s;
  std::string names;
  for (const auto& s : kScenes) names += fmt::format("{}{}", names.empty() ? "" : ", ", s.name);
  throw GenError(fmt::format("unknown scene '{}' (expected one of: {})", opts.scene, names));
}

}  // namespace

std::span<const SceneInfo> scenes() { return kScenes; }

const SceneInfo* find_scene(std::string_view name) {
  for (const auto& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

uint64_t effective_count(const GenOptions& opts) {
  const SceneInfo& s = scene_or_throw(opts);
  return opts.count.value_or(s.default_count);
}

uint64_t max_count(const GenOptions& opts) {
  const std::string_view n = scene_or_throw(opts).name;
  if (n == "radial") return radial_max_spokes(opts.width, opts.height);
  // Teeth sit in slots of at least 4 px across 90% of the width: a 2 px tooth,
  // its phase shift of up to a pixel, and a gap.
  if (n == "comb") return static_cast<uint64_t>(opts.width) * 9 / 40;
  if (n == "random" || n == "tiny") return uint64_t{1} << 24;
  if (n == "sphere") return uint64_t{1} << 22;  // the arrays stay under ~150 MB
  if (n == "fill") return 4096;
  return 0;
}

void validate(const GenOptions& opts) {
  const SceneInfo& s = scene_or_throw(opts);
  const auto side_ok = [](int v) { return v >= 1 && v <= kMaxWindowSide; };
  if (!side_ok(opts.width) || !side_ok(opts.height))
    throw GenError(fmt::format("--size {}x{}: each side must be 1..{}", opts.width, opts.height,
                               kMaxWindowSide));
  if (opts.frames < 1 || opts.frames > kMaxFrames)
    throw GenError(fmt::format("--frames {}: expected 1..{}", opts.frames, kMaxFrames));
  if (s.takes_file && opts.mesh_path.empty())
    throw GenError(fmt::format("{} needs a file: gfxsim gen {} FILE -o OUT", s.name, s.name));
  if (!s.takes_file && !opts.mesh_path.empty())
    throw GenError(fmt::format("{} takes no input file (got '{}')", s.name, opts.mesh_path));
  if (s.count_means.empty()) return;
  const uint64_t count = effective_count(opts), hi = max_count(opts);
  const std::string what =
      opts.count ? fmt::format("--count {}", count) : fmt::format("the default count {}", count);
  if (hi < s.min_count)
    throw GenError(fmt::format("{} needs a wider window than {} px", s.name, opts.width));
  if (count < s.min_count || count > hi)
    throw GenError(fmt::format("{}: {} takes {}..{} {} at {}x{}", what, s.name, s.min_count, hi,
                               s.count_means, opts.width, opts.height));
  if (s.uses_seed && count * static_cast<uint64_t>(opts.frames) > kMaxStreamedTriangles)
    throw GenError(fmt::format("{} x --frames {}: {} writes at most {} triangles in all", what,
                               opts.frames, s.name, kMaxStreamedTriangles));
}

void generate(const GenOptions& opts, trace::TraceWriter& out) {
  validate(opts);
  scene_or_throw(opts).generate(opts, out);
}

}  // namespace gfx::gen
