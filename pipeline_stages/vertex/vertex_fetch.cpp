#include "vertex_fetch.h"

#include <cstring>

namespace gfx {
namespace {

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Reads `n` components into out[0..n); `normalized` selects the GL colour
// conversion, otherwise a plain cast.
void read_components(const AttribArray& a, uint32_t index, bool normalized, float* out) {
  const uint8_t* p = a.base + static_cast<size_t>(index) * a.effective_stride();
  const size_t sz = gl_type_size(a.type);
  for (int k = 0; k < a.size; ++k, p += sz)
    out[k] = normalized ? normalized_to_float(a.type, p) : plain_to_float(a.type, p);
}

}  // namespace

size_t gl_type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

int AttribArray::element_bytes() const { return size * static_cast<int>(gl_type_size(type)); }
int AttribArray::effective_stride() const { return stride != 0 ? stride : element_bytes(); }

float normalized_to_float(GLenum type, const uint8_t* p) {
  switch (type) {
    case GL_BYTE: return (2.0f * load<int8_t>(p) + 1.0f) * (1.0f / 255.0f);
    case GL_UNSIGNED_BYTE: return load<uint8_t>(p) / 255.0f;  // Mesa's table holds u / 255.0F
    case GL_SHORT: return (2.0f * load<int16_t>(p) + 1.0f) * (1.0f / 65535.0f);
    case GL_UNSIGNED_SHORT: return load<uint16_t>(p) * (1.0f / 65535.0f);
    case GL_INT: return static_cast<float>((2.0 * load<int32_t>(p) + 1.0) * (1.0 / 4294967295.0));
    case GL_UNSIGNED_INT: return static_cast<float>(load<uint32_t>(p) * (1.0 / 4294967295.0));
    default: return plain_to_float(type, p);
  }
}

float plain_to_float(GLenum type, const uint8_t* p) {
  switch (type) {
    case GL_BYTE: return load<int8_t>(p);
    case GL_UNSIGNED_BYTE: return load<uint8_t>(p);
    case GL_SHORT: return load<int16_t>(p);
    case GL_UNSIGNED_SHORT: return load<uint16_t>(p);
    case GL_INT: return static_cast<float>(load<int32_t>(p));
    case GL_UNSIGNED_INT: return static_cast<float>(load<uint32_t>(p));
    case GL_FLOAT: return load<float>(p);
    case GL_DOUBLE: return static_cast<float>(load<double>(p));
    default: return 0.0f;
  }
}

InputVertex fetch_vertex(const ArrayBindings& b, uint32_t index) {
  InputVertex v = b.current;
  if (b.position.enabled) {
    float c[4] = {0, 0, 0, 1};
    read_components(b.position, index, false, c);
    v.position = {c[0], c[1], c[2], c[3]};
  }
  if (b.normal.enabled) {
    float c[3];
    read_components(b.normal, index, true, c);
    v.normal = {c[0], c[1], c[2]};
  }
  if (b.color.enabled) {
    float c[4] = {0, 0, 0, 1};
    read_components(b.color, index, true, c);
    v.color = {c[0], c[1], c[2], c[3]};
  }
  if (b.texcoord.enabled) {
    float c[4] = {0, 0, 0, 1};
    read_components(b.texcoord, index, false, c);
    v.texcoord = {c[0], c[1], c[2], c[3]};
  }
  return v;
}

}  // namespace gfx
