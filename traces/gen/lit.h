// The lit 3D scenes (sphere, mesh): an indexed triangle mesh in client
// arrays, drawn with perspective, depth test, smooth shading, a positional
// and a directional light and a specular material, turning once about the
// vertical axis over the frames.
//
// Every value in the set-up is a short dyadic fraction (0.25, 0.375, ...),
// the frustum included (its near plane is H/2^k, its sides W/2^(k+1)), and
// the angles are rounded to 1/256 degree, so the text form is exact.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenes.h"

namespace gfx::gen {

struct IndexedMesh {
  std::vector<float> positions;  // x y z per vertex
  std::vector<float> normals;    // unit length, one per vertex
  std::vector<uint32_t> indices; // three per triangle, counter-clockwise outside
  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

struct LitView {
  float distance;      // eye to the object's centre
  float tilt_degrees;  // about x, so the turn is seen from a little above
  bool cull_back;      // closed meshes only
  bool normalize;      // GL_NORMALIZE
};

// A unit UV sphere with about `target` triangles: s slices, t stacks,
// 2*s*(t-1) triangles (the pole rows are fans), s about 2t.
IndexedMesh make_uv_sphere(uint64_t target);
// Reads FILE with assimp, merges its meshes, centres it and scales it to fit
// the unit cube. Throws GenError naming the file.
IndexedMesh load_mesh(const std::string& path);

void emit_lit(const GenOptions& opts, const IndexedMesh& mesh, const LitView& view,
              trace::TraceWriter& out);

// Frame f's turn in degrees: 360*f/frames rounded to 1/256 degree.
float turn_degrees(int frame, int frames);

}  // namespace gfx::gen
