#include "golden_cases.h"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "call_recorder.h"
#include "golden_compare.h"
#include "primitive_scene.h"

namespace gfx::golden {
namespace {

GoldenTrace scene(std::string name, int w, int h, uint64_t seed, std::optional<uint64_t> count, int frames = 1) {
  gen::GenOptions o;
  o.scene = name;
  o.seed = seed;
  o.width = w;
  o.height = h;
  o.count = count;
  o.frames = frames;
  if (name == "mesh") o.mesh_path = kBunnyPath;
  std::string label = fmt::format("{} {}x{}", name, w, h);
  if (gen::find_scene(name)->uses_seed) label += fmt::format(" seed {}", seed);
  if (count) label += fmt::format(" count {}", *count);
  if (frames > 1) label += fmt::format(" frames {}", frames);
  return {label, [o] { return record_scene(o); }};
}

GoldenTrace primitives(PrimitiveSceneOptions o, const char* what) {
  return {fmt::format("{} {}x{} seed {} batches {}{}", what, o.width, o.height, o.seed, o.batches,
                      o.ubyte_colours ? "" : " float colours"),
          [o] {
            gen::CallRecorder rec;
            gen_primitives(o, rec);
            return std::move(rec.calls);
          }};
}

// Lines and points (or polygons) at 320x240 over eight seeds, one small odd
// window and one larger one.
std::vector<GoldenTrace> primitive_traces(const PrimitiveSceneOptions& base, const char* what) {
  std::vector<GoldenTrace> out;
  const auto add = [&](int w, int h, uint64_t seed, int batches) {
    PrimitiveSceneOptions o = base;
    o.seed = seed;
    o.width = w;
    o.height = h;
    o.batches = batches;
    out.push_back(primitives(o, what));
  };
  for (uint64_t seed = 1; seed <= 8; ++seed) add(320, 240, seed, 300);
  add(97, 83, 9, 100);
  add(640, 480, 10, 1000);
  return out;
}

PrimitiveSceneOptions scene_of(const std::vector<std::string>& modes, bool ubyte,
                               std::vector<std::string> shade_models = {"GL_FLAT", "GL_SMOOTH"}) {
  PrimitiveSceneOptions o;
  o.modes = modes;
  o.ubyte_colours = ubyte;
  o.shade_models = std::move(shade_models);
  return o;
}

// Triangle counts spread over 200..5000, a different one per seed.
uint64_t random_count(uint64_t seed) { return 200 + (seed * 2741) % 4801; }

GoldenGroup random_320() {
  GoldenGroup g{"random_320x240", "random flat triangles, 40 seeds, 200..5000 per frame", Tolerance::Exact, {}};
  for (uint64_t seed = 1; seed <= 40; ++seed) g.traces.push_back(scene("random", 320, 240, seed, random_count(seed)));
  return g;
}

GoldenGroup random_sizes() {
  GoldenGroup g{"random_sizes", "random flat triangles, 640x480 and odd window sizes", Tolerance::Exact, {}};
  for (uint64_t seed = 101; seed <= 104; ++seed) g.traces.push_back(scene("random", 640, 480, seed, random_count(seed)));
  struct Size { int w, h; };
  for (const Size s : {Size{97, 83}, Size{1000, 7}, Size{7, 1000}, Size{333, 211}, Size{1, 1}, Size{1024, 1024}})
    for (uint64_t seed = 201; seed <= 203; ++seed) g.traces.push_back(scene("random", s.w, s.h, seed, random_count(seed)));
  return g;
}

GoldenGroup tiny() {
  GoldenGroup g{"tiny", "piglit-style tiny triangles around pixel centres, 100 seeds", Tolerance::Exact, {}};
  for (uint64_t seed = 1; seed <= 80; ++seed) g.traces.push_back(scene("tiny", 64, 64, seed, 2000));
  for (uint64_t seed = 81; seed <= 100; ++seed) g.traces.push_back(scene("tiny", 97, 83, seed, 3000));
  return g;
}

GoldenGroup radial() {
  GoldenGroup g{"radial", "Siemens star, several spoke counts and sizes", Tolerance::Exact, {}};
  g.traces = {scene("radial", 640, 480, 1, 64), scene("radial", 320, 240, 1, 200), scene("radial", 97, 83, 1, 16),
              scene("radial", 1000, 7, 1, 2)};
  return g;
}

GoldenGroup comb() {
  GoldenGroup g{"comb", "comb of 2 px to sub-pixel teeth, several sizes", Tolerance::Exact, {}};
  g.traces = {scene("comb", 640, 480, 1, 32), scene("comb", 320, 240, 1, 72), scene("comb", 97, 83, 1, 21)};
  return g;
}

GoldenGroup fill() {
  GoldenGroup g{"fill", "overlapping full-window quads", Tolerance::Exact, {}};
  g.traces = {scene("fill", 320, 240, 1, 8), scene("fill", 97, 83, 1, 3), scene("fill", 1280, 720, 1, 8, 2)};
  return g;
}

GoldenGroup lines_points_group() {
  return {"lines_points", "lines (strips, loops) and points, widths 1..5, flat and smooth, glColor3ub",
          Tolerance::Exact, primitive_traces(scene_of(kLineAndPointModes, true), "lines_points")};
}

GoldenGroup lines_points_float() {
  return {"lines_points_float", "the same lines and points with glColor3f colours (k/4096)", Tolerance::Exact,
          primitive_traces(scene_of(kLineAndPointModes, false), "lines_points")};
}

GoldenGroup polygons_flat() {
  PrimitiveSceneOptions o = scene_of(kPolygonModes, true, {"GL_FLAT"});
  o.separate_draws = false;  // flat shading: no per-draw choice can change the image
  return {"polygons_flat", "every polygon mode, flat, glColor3ub, consecutive batches merged", Tolerance::Exact,
          primitive_traces(o, "polygons_flat")};
}

GoldenGroup polygons_smooth() {
  return {"polygons_smooth", "every polygon mode, smooth and flat, glColor3ub, one draw per batch",
          Tolerance::Exact, primitive_traces(scene_of(kPolygonModes, true), "polygons")};
}

GoldenGroup polygons_smooth_float() {
  return {"polygons_smooth_float", "the same polygons with glColor3f colours (k/4096)", Tolerance::Exact,
          primitive_traces(scene_of(kPolygonModes, false), "polygons")};
}

GoldenGroup quads_merged() {
  PrimitiveSceneOptions o = scene_of({"GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"}, false, {"GL_SMOOTH"});
  o.separate_draws = false;  // Mesa's per-draw quad split: any clipped vertex in the merged draw
  return {"quads_merged", "smooth quads, quad strips, polygons, consecutive batches merged by Mesa",
          Tolerance::Exact, primitive_traces(o, "quads_merged"), "quad split per merged glBegin/glEnd draw"};
}

GoldenGroup sphere() {
  GoldenGroup g{"sphere", "lit smooth UV sphere, depth-tested, 640x480 and 333x211", Tolerance::Lit, {}};
  g.traces = {scene("sphere", 640, 480, 1, std::nullopt, 4), scene("sphere", 333, 211, 1, 5000, 3)};
  return g;
}

GoldenGroup mesh() {
  GoldenGroup g{"mesh_bunny", "lit smooth glmark2 bunny, depth-tested, 640x480 and 1280x720", Tolerance::Lit, {}};
  g.traces = {scene("mesh", 640, 480, 1, std::nullopt, 4), scene("mesh", 1280, 720, 1, std::nullopt, 2)};
  return g;
}

}  // namespace

std::vector<GoldenGroup> golden_groups() {
  return {random_320(),    random_sizes(),        tiny(),         radial(),        comb(),
          fill(),          polygons_flat(),       lines_points_group(), lines_points_float(),
          polygons_smooth(), polygons_smooth_float(), quads_merged(), sphere(),        mesh()};
}

GoldenGroup golden_group(std::string_view name) {
  for (auto& g : golden_groups())
    if (g.name == name) return g;
  throw std::out_of_range(fmt::format("no golden group '{}'", name));
}

}  // namespace gfx::golden
