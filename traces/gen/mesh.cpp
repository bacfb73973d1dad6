// The mesh scene: any format assimp reads (OBJ, PLY, OFF, 3DS, ...), baked to
// one triangle list. Node transforms are applied (aiProcess_PreTransformVertices),
// points and lines dropped, missing normals generated smooth; the result is
// centred on the origin and scaled so its longest side is 1.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include "lit.h"

namespace gfx::gen {
namespace {

constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure;

const aiScene* read_scene(Assimp::Importer& importer, const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw GenError(fmt::format("{}: cannot read the mesh: no such file", path));
  if (!std::filesystem::is_regular_file(status))
    throw GenError(fmt::format("{}: cannot read the mesh: not a regular file", path));
  const aiScene* scene = importer.ReadFile(path, kImportFlags);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw GenError(fmt::format("{}: cannot read the mesh: {}", path, importer.GetErrorString()));
  return scene;
}

// Appends one assimp mesh's triangles (and the vertices they use).
void append(IndexedMesh& out, const aiMesh& m, const std::string& path) {
  if (!m.HasNormals() || !(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
  const size_t base = out.vertex_count();
  if (base + m.mNumVertices > std::numeric_limits<uint32_t>::max())
    throw GenError(fmt::format("{}: more than 2^32 vertices", path));
  for (unsigned v = 0; v < m.mNumVertices; ++v) {
    const aiVector3D& p = m.mVertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw GenError(fmt::format("{}: vertex {} of mesh '{}' is not finite", path, v,
                                 m.mName.C_Str()));
    out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
    // Unit length in double; a zero or broken normal (degenerate faces) gets
    // +z rather than a NaN that would poison lighting.
    const aiVector3D& n = m.mNormals[v];
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (std::isfinite(len) && len > 1e-20)
      out.normals.insert(out.normals.end(), {float(n.x / len), float(n.y / len), float(n.z / len)});
    else
      out.normals.insert(out.normals.end(), {0.0f, 0.0f, 1.0f});
  }
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // a point or line in a mixed mesh
    for (unsigned k = 0; k < 3; ++k) out.indices.push_back(static_cast<uint32_t>(base + face.mIndices[k]));
  }
}

// Centre on the bounding box's middle, longest side 1.
void fit_unit_cube(IndexedMesh& m, const std::string& path) {
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], double(m.positions[i]));
    hi[i % 3] = std::max(hi[i % 3], double(m.positions[i]));
  }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(side > 0) || !std::isfinite(side))
    throw GenError(fmt::format("{}: the mesh has no extent", path));
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const double mid = (lo[i % 3] + hi[i % 3]) / 2;
    m.positions[i] = static_cast<float>((m.positions[i] - mid) / side);
  }
}

}  // namespace

IndexedMesh load_mesh(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = read_scene(importer, path);
  IndexedMesh out;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) append(out, *scene->mMeshes[i], path);
  if (out.indices.empty()) throw GenError(fmt::format("{}: the file holds no triangles", path));
  fit_unit_cube(out, path);
  return out;
}

void gen_mesh(const GenOptions& opts, trace::TraceWriter& out) {
  emit_lit(opts, load_mesh(opts.mesh_path),
           {.distance = 2, .tilt_degrees = 15, .cull_back = false, .normalize = true}, out);
}

}  // namespace gfx::gen
