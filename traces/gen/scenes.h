// Synthetic scene generators: each writes a complete trace (window, explicit
// GL state, frames ending in `present`) for one test scene of the project:
// radial and comb for antialiasing, random and tiny for exact rasterization
// against Mesa, sphere and mesh for lit depth-tested scenes, fill for fill
// rate and bandwidth.
//
// Every generator is deterministic: the same options give the same calls,
// bit for bit. The 2D scenes put every vertex on the 1/256 sub-pixel grid in
// window coordinates (exactly the precision of the rasterizer's snap), so the
// image cannot depend on float rounding in the transform. Only random and
// tiny read the seed. The lit scenes compute their geometry with libm's
// sin/cos (sphere) or read it through assimp (mesh): stable for one build of
// those libraries, which is the usual meaning of "same input, same output".
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "trace_io.h"

namespace gfx::gen {

// Bad options or an unreadable input file; what() is a complete sentence
// naming what was wrong (the CLI prefixes "gfxsim gen: error: ").
class GenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kMaxWindowSide = 16384;
inline constexpr int kMaxFrames = 100000;

struct GenOptions {
  std::string scene;
  uint64_t seed = 1;
  int width = 640;
  int height = 480;
  std::optional<uint64_t> count;  // nullopt: the scene's default
  int frames = 1;
  std::string mesh_path;  // mesh only
};

struct SceneInfo {
  std::string_view name;
  std::string_view summary;     // one line for --help
  std::string_view count_means; // "spokes", "triangles", ...; empty: ignored
  uint64_t default_count;
  uint64_t min_count;
  bool uses_seed;
  bool takes_file;
  void (*generate)(const GenOptions&, trace::TraceWriter&);
};

std::span<const SceneInfo> scenes();
const SceneInfo* find_scene(std::string_view name);

// Checks every option against the scene's limits; throws GenError.
void validate(const GenOptions& opts);
// The count the scene will use (the default when none was given).
uint64_t effective_count(const GenOptions& opts);
// The largest count the scene accepts with these options (window size).
uint64_t max_count(const GenOptions& opts);

// Validates, then writes the whole trace. Throws GenError for bad options or
// input, and whatever the writer throws for output errors.
void generate(const GenOptions& opts, trace::TraceWriter& out);

// Layout of the radial scene, shared with its limit: the star's radius is 45%
// of the smaller side; at most as many spokes as keep each spoke at least 1/16
// pixel wide at the rim.
int64_t radial_radius_subpixel(int width, int height);
uint64_t radial_max_spokes(int width, int height);

// The individual scenes (options already validated).
void gen_radial(const GenOptions& opts, trace::TraceWriter& out);
void gen_comb(const GenOptions& opts, trace::TraceWriter& out);
void gen_random(const GenOptions& opts, trace::TraceWriter& out);
void gen_tiny(const GenOptions& opts, trace::TraceWriter& out);
void gen_sphere(const GenOptions& opts, trace::TraceWriter& out);
void gen_fill(const GenOptions& opts, trace::TraceWriter& out);
void gen_mesh(const GenOptions& opts, trace::TraceWriter& out);

}  // namespace gfx::gen
