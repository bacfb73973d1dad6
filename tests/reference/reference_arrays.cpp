// The reference renderer's client arrays: pointer calls, the state read
// back from GL, and the range checks before every draw that reads them.
#include "reference_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <fmt/format.h>

#include "gl_query.h"

namespace gfx::ref {

using trace::Call;
using trace::CallId;
using namespace gl;

namespace {

struct ArrayQuery {
  GLenum cap, pointer, size, type, stride;
};
// Indexed by ArrayKind. A normal array has no size query: it is always 3.
constexpr ArrayQuery kArrayQueries[kArrayKinds] = {
    {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_POINTER, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
     GL_VERTEX_ARRAY_STRIDE},
    {GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_POINTER, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE},
    {GL_COLOR_ARRAY, GL_COLOR_ARRAY_POINTER, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE},
    {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_SIZE,
     GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE},
};
// Client arrays GL has but the trace format cannot point: a draw with one
// of them enabled would make GL read through a null pointer.
constexpr GLenum kOtherArrays[] = {GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                                   GL_FOG_COORD_ARRAY};

bool is_array_cap(GLenum cap) {
  for (const auto& q : kArrayQueries)
    if (q.cap == cap) return true;
  for (GLenum other : kOtherArrays)
    if (other == cap) return true;
  return false;
}

}  // namespace

void ReferenceRenderer::enable(const Call& c) {
  (c.id == CallId::glEnable ? glEnable : glDisable)(as_enum(c, 0));
  // Mesa's compatibility profile also takes array caps here, in display
  // lists too; glCallList then has to resync.
  if (is_array_cap(as_enum(c, 0))) {
    lists_may_change_arrays_ = true;
    sync_arrays(nullptr);
  }
}

void ReferenceRenderer::interleaved_arrays(const Call& c) {
  const Resolved at = blocks_.resolve(c.args[2].ref);
  glInterleavedArrays(as_enum(c, 0), as_int(c, 1), at.ptr);
  sync_arrays(&at);
}

void ReferenceRenderer::draw_arrays(const Call& c) {
  const int64_t first = c.args[1].as_int(), count = c.args[2].as_int();
  sync_arrays(nullptr);
  if (count > 0) {
    // Mesa does not refuse a negative first: it would read before the arrays.
    if (first < 0) throw ReplayError(fmt::format("glDrawArrays: first {} is negative", first));
    check_enabled_arrays(first, first + count - 1);
    // Mesa draws them all at the current position, bounded by no data.
    if (!arrays_[size_t(ArrayKind::Vertex)].enabled && count > kMaxArraylessVertices)
      throw ReplayError(fmt::format("glDrawArrays: {} vertices with GL_VERTEX_ARRAY disabled, over {}", count,
                                    kMaxArraylessVertices));
  }
  glDrawArrays(as_enum(c, 0), GLint(first), GLsizei(count));
}

void ReferenceRenderer::array_element(const Call& c) {
  const int64_t i = c.args[0].as_int();
  sync_arrays(nullptr);
  // Mesa reads element i whatever its sign (a negative one crashes it).
  if (i < 0) throw ReplayError(fmt::format("glArrayElement: index {} is negative", i));
  check_enabled_arrays(i, i);
  glArrayElement(GLint(i));
}

void ReferenceRenderer::set_pointer(const Call& c, ArrayKind kind) {
  // glNormalPointer has no size argument: (type, stride, ptr).
  const bool sized = kind != ArrayKind::Normal;
  const size_t base = sized ? 1 : 0;
  const Resolved at = blocks_.resolve(c.args[base + 2].ref);
  const GLenum type = as_enum(c, base);
  const GLsizei stride = as_int(c, base + 1);
  switch (kind) {
    case ArrayKind::Vertex: glVertexPointer(as_int(c, 0), type, stride, at.ptr); break;
    case ArrayKind::Normal: glNormalPointer(type, stride, at.ptr); break;
    case ArrayKind::Color: glColorPointer(as_int(c, 0), type, stride, at.ptr); break;
    case ArrayKind::TexCoord: glTexCoordPointer(as_int(c, 0), type, stride, at.ptr); break;
  }
  sync_arrays(&at);
}

// Reads the client-array state back from GL rather than re-implementing
// GL's validation of every pointer call: GL tells which pointer it kept,
// and the block it lies in is then the one the array reads at draw time.
void ReferenceRenderer::sync_arrays(const Resolved* candidate) {
  std::array<ClientArray, kArrayKinds> next = arrays_;
  for (size_t k = 0; k < kArrayKinds; ++k) {
    const ArrayQuery& q = kArrayQueries[k];
    static const uint8_t sentinel = 0;
    void* gl_ptr = const_cast<uint8_t*>(&sentinel);
    const GLint enabled = get_integer(q.cap);
    const GLint size = q.size ? get_integer(q.size) : 3;
    const GLint type = get_integer(q.type);
    const GLint stride = get_integer(q.stride);
    glGetPointerv(q.pointer, &gl_ptr);
    if (enabled == kUnset || size == kUnset || type == kUnset || stride == kUnset || gl_ptr == &sentinel)
      return;  // between glBegin and glEnd: the call that preceded was refused too
    ClientArray& a = next[k];
    a.enabled = enabled != 0;
    a.size = size == GL_BGRA ? 4 : size;
    a.type = uint32_t(type);
    a.stride = stride;
    const auto* p = static_cast<const uint8_t*>(gl_ptr);
    if (p == a.ptr) continue;
    a.lost = false;
    if (!p) {
      a.block.reset();
    } else if (candidate && candidate->block && candidate->block->contains(p)) {
      a.block = candidate->block;
    } else if (!(a.block && a.block->contains(p))) {
      a.block.reset();
      a.lost = true;
    }
    a.ptr = p;
  }
  bool other = false;
  for (GLenum cap : kOtherArrays) {
    const GLint on = get_integer(cap);
    if (on == kUnset) return;
    other = other || on != 0;
  }
  arrays_ = std::move(next);
  other_array_enabled_ = other;
}

void ReferenceRenderer::check_enabled_arrays(int64_t first, int64_t last) const {
  if (other_array_enabled_)
    throw ReplayError(
        "an edge-flag, index, fog-coordinate or secondary-colour array is enabled, which the trace "
        "format cannot point at data");
  for (size_t k = 0; k < kArrayKinds; ++k)
    if (arrays_[k].enabled) check_array_range(ArrayKind(k), arrays_[k], first, last);
}

void ReferenceRenderer::draw_elements(const Call& c, bool ranged) {
  // glDrawElements(mode, count, type, indices)
  // glDrawRangeElements(mode, start, end, count, type, indices)
  const size_t base = ranged ? 3 : 1;
  const GLenum mode = as_enum(c, 0);
  const int64_t count = c.args[base].as_int();
  const GLenum type = as_enum(c, base + 1);
  const Resolved at = blocks_.resolve(c.args[base + 2].ref);
  sync_arrays(nullptr);
  const bool reads = count > 0 && index_bytes(type) > 0;
  if (!ranged) {
    if (reads) {
      const IndexRange r = scan_indices(at, count, type);
      check_enabled_arrays(r.min, r.max);
    }
    glDrawElements(mode, GLsizei(count), type, at.ptr);
    return;
  }
  const GLuint start = GLuint(c.args[1].u), end = GLuint(c.args[2].u);
  if (reads && start <= end) {
    const IndexRange r = scan_indices(at, count, type);
    // GL may fetch the whole [start, end] range of client arrays.
    if (r.min < start || r.max > end)
      throw ReplayError(fmt::format(
          "glDrawRangeElements: indices span {}..{}, outside the declared range {}..{} (undefined in GL)",
          r.min, r.max, start, end));
    check_enabled_arrays(start, end);
  }
  glDrawRangeElements(mode, start, end, GLsizei(count), type, at.ptr);
}

}  // namespace gfx::ref
