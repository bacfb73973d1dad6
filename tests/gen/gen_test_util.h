// Shared by the generator tests: record a scene's calls, and take the 2D
// triangles and the lit scenes' arrays back out of them.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "call_recorder.h"
#include "scenes.h"

namespace gfx::gen::testing {

using trace::Call;
using trace::CallId;

inline std::vector<Call> record(const GenOptions& opts) {
  CallRecorder rec;
  generate(opts, rec);
  return std::move(rec.calls);
}

inline GenOptions options(std::string scene, uint64_t seed = 1) {
  GenOptions o;
  o.scene = std::move(scene);
  o.seed = seed;
  if (o.scene == "mesh") o.mesh_path = "/usr/share/glmark2/models/bunny.obj";
  return o;
}

struct Vertex {
  float x, y;
};

// Triangles of GL_TRIANGLES glBegin/glEnd blocks, with the glColor3ub in
// force at their last (provoking) vertex.
struct Triangle2D {
  Vertex v[3];
  uint8_t rgb[3];
};

inline std::vector<Triangle2D> triangles_2d(const std::vector<Call>& calls) {
  std::vector<Triangle2D> out;
  Triangle2D cur{};
  int k = 0;
  for (const Call& c : calls) {
    if (c.id == CallId::glColor3ub) {
      for (int i = 0; i < 3; ++i) cur.rgb[i] = static_cast<uint8_t>(c[i].u);
    } else if (c.id == CallId::glVertex2f) {
      cur.v[k++] = {c[0].f, c[1].f};
      if (k == 3) {
        out.push_back(cur);
        k = 0;
      }
    }
  }
  return out;
}

inline double twice_area(const Triangle2D& t) {
  return (double(t.v[1].x) - t.v[0].x) * (double(t.v[2].y) - t.v[0].y) -
         (double(t.v[2].x) - t.v[0].x) * (double(t.v[1].y) - t.v[0].y);
}

inline size_t count_of(const std::vector<Call>& calls, CallId id) {
  size_t n = 0;
  for (const Call& c : calls) n += c.id == id;
  return n;
}

template <class T>
std::vector<T> block(const std::vector<Call>& calls, uint32_t id) {
  for (const Call& c : calls)
    if (c.id == CallId::data && c.data_id == id) {
      std::vector<T> v(c.data.size() / sizeof(T));
      std::memcpy(v.data(), c.data.data(), v.size() * sizeof(T));
      return v;
    }
  return {};
}

// The data block a call's argument refers to.
inline uint32_t ref_of(const std::vector<Call>& calls, CallId id, size_t arg) {
  for (const Call& c : calls)
    if (c.id == id) return c[arg].ref.id;
  return 0;
}

}  // namespace gfx::gen::testing
