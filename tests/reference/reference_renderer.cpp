#include "reference_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <climits>
#include <cstdlib>
#include <fmt/format.h>

#include "gl_dispatch.h"

namespace gfx::ref {

using trace::Call;
using trace::CallId;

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

// glGet writes nothing between glBegin and glEnd (GL_INVALID_OPERATION), so
// a value left at this sentinel tells that the query was refused.
constexpr GLint kUnset = INT_MIN;

GLint get_integer(GLenum pname) {
  GLint v = kUnset;
  glGetIntegerv(pname, &v);
  return v;
}

// GL refuses most calls between an executed glBegin and glEnd; a query
// (refused there too) tells whether a call is about to be refused.
bool inside_begin_end() { return get_integer(GL_LIST_INDEX) == kUnset; }

GLenum as_enum(const Call& c, size_t k) { return c.args[k].as_enum(); }
GLint as_int(const Call& c, size_t k) { return static_cast<GLint>(c.args[k].as_int()); }

}  // namespace

ReferenceRenderer::ReferenceRenderer(TraceSource source) : source_(std::move(source)) {
  // Pin the reference to llvmpipe unless the user chose a driver.
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL) failed");
}

ReferenceRenderer::~ReferenceRenderer() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

void ReferenceRenderer::fail(const Call& c, const std::string& what) const {
  const std::string& path = source_.path.empty() ? std::string("<calls>") : source_.path;
  if (c.source_pos == 0) throw trace::TraceError(fmt::format("{}: error: {}", path, what));
  if (source_.format == trace::TraceFormat::Text)
    throw trace::TraceError(fmt::format("{}:{}: error: {}", path, c.source_pos, what));
  throw trace::TraceError(fmt::format("{}: offset {}: error: {}", path, c.source_pos, what));
}

bool ReferenceRenderer::execute(const Call& c, bool borrow_data) {
  try {
    switch (c.id) {
      case CallId::window: on_window(c); return false;
      case CallId::present:
        if (!has_window()) throw ReplayError("present before the first window");
        make_current();
        glFinish();
        ++frames_;
        return true;
      case CallId::data: blocks_.define(c, borrow_data); return false;
      case CallId::unmodelled: return false;
      default: break;
    }
    if (!has_window())
      throw ReplayError(fmt::format("{} before the first window (GL needs a frame buffer)",
                                    trace::call_info(c.id).name));
    make_current();
    if (compiling_list_) track_list_compile(c);
    if (GlHandler h = generic_gl_handler(c.id))
      h(c);
    else
      run_renderer_call(c);
    return false;
  } catch (const ReplayError& e) {
    fail(c, e.what());
  }
}

void ReferenceRenderer::make_current() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed to rebind the reference context");
}

void ReferenceRenderer::on_window(const Call& c) {
  const int64_t w = c.args[0].as_int(), h = c.args[1].as_int();
  if (w < 1 || h < 1 || w > kMaxWindowSide || h > kMaxWindowSide)
    throw ReplayError(fmt::format("window {} {}: each side must be 1..{} (OSMesa's limit)", w, h,
                                  kMaxWindowSide));
  if (w == width_ && h == height_) return;
  std::vector<uint8_t> buffer(size_t(w) * size_t(h) * 4, 0);
  // OSMesaMakeCurrent frees the old-sized framebuffer while the context may
  // still be bound to it, then reads it (a use-after-free valgrind shows in
  // Mesa 22.3). Unbinding first drops the context's references; GL state
  // stays with the context.
  if (has_window()) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  if (!OSMesaMakeCurrent(context_, buffer.data(), GL_UNSIGNED_BYTE, GLsizei(w), GLsizei(h)))
    throw ReplayError(fmt::format("window {} {}: OSMesaMakeCurrent refused the buffer", w, h));
  buffer_ = std::move(buffer);  // the heap block moves with it: the pointer GL holds stays valid
  width_ = int(w);
  height_ = int(h);
  if (gl_renderer_.empty()) {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    gl_renderer_ = name ? name : "";
  }
}

Image ReferenceRenderer::frame() const {
  if (!has_window()) return {};
  return image_from_bottom_up(uint32_t(width_), uint32_t(height_), buffer_.data());
}

std::string ReferenceRenderer::gl_renderer() const { return gl_renderer_; }

// Mesa 22.3's display-list compiler crashes on lists that both hold a
// glBegin and call a list that does not exist at that point (a forward
// reference, or a list deleted during the compile), in either order: e.g.
// glNewList 1 GL_COMPILE, glBegin GL_LINE_LOOP, glVertex2f 1 2, glNormal3f
// 4 3 -2, glEnd, glCallList 4, glEndList (found by fuzzing, reproduced in C
// on OSMesa). The reference refuses that mix; lists that call existing
// lists, or hold glBegin without calls, are kept.
void ReferenceRenderer::track_list_compile(const Call& c) {
  constexpr const char* kRefusal =
      "{}: a display list that holds a glBegin and calls a list not defined (or deleted) can crash "
      "Mesa 22.3, so the reference refuses the trace";
  const auto refuse = [&] { throw ReplayError(fmt::format(kRefusal, trace::call_info(c.id).name)); };
  switch (c.id) {
    case CallId::glListBase: compiling_body_.sets_base = true; break;
    case CallId::glCallList:
    case CallId::glCallLists: {
      // glIsList is refused (false) between an executed glBegin and glEnd,
      // and the names of glCallLists need the base: both unknown count as
      // missing.
      bool missing = false;
      if (c.id == CallId::glCallList) {
        compiling_body_.calls.push_back(GLuint(c.args[0].u));
        missing = !glIsList(GLuint(c.args[0].u));
      } else if (c.args[0].as_int() > 0 && call_lists_bytes(as_enum(c, 1)) > 0) {
        const auto names = decode_list_names(blocks_.resolve(c.args[2].ref), c.args[0].as_int(), as_enum(c, 1));
        compiling_body_.relative_calls.insert(compiling_body_.relative_calls.end(), names.begin(), names.end());
        missing = !list_base_;
        for (size_t k = 0; k < names.size() && !missing; ++k) missing = !glIsList(GLuint(names[k] + *list_base_));
      }
      list_calls_any_ = true;
      if (!missing) break;
      if (list_had_begin_) refuse();
      list_calls_missing_ = true;
      break;
    }
    case CallId::glDeleteLists:
      // Deleting may remove a list this one has called.
      if (!list_calls_any_) break;
      if (list_had_begin_) refuse();
      list_calls_missing_ = true;
      break;
    case CallId::glBegin:
      if (c.args[0].as_enum() > 0xE) break;  // not a primitive mode: GL refuses it
      if (list_calls_missing_) refuse();
      list_had_begin_ = true;
      break;
    default: break;
  }
}

void ReferenceRenderer::run_renderer_call(const Call& c) {
  switch (c.id) {
    case CallId::glEnableClientState: glEnableClientState(as_enum(c, 0)); sync_arrays(nullptr); return;
    case CallId::glDisableClientState: glDisableClientState(as_enum(c, 0)); sync_arrays(nullptr); return;
    case CallId::glEnable:
    case CallId::glDisable:
      // Mesa's compatibility profile also takes array caps here, in display
      // lists too; glCallList then has to resync.
      (c.id == CallId::glEnable ? glEnable : glDisable)(as_enum(c, 0));
      if (is_array_cap(as_enum(c, 0))) {
        lists_may_change_arrays_ = true;
        sync_arrays(nullptr);
      }
      return;
    case CallId::glCallList:
      call_list(c);
      if (lists_may_change_arrays_) sync_arrays(nullptr);
      return;
    case CallId::glCallLists:
      call_lists(c);
      if (lists_may_change_arrays_) sync_arrays(nullptr);
      return;
    case CallId::glListBase:
      if (list_calls_execute() && !inside_begin_end()) list_base_ = GLuint(c.args[0].u);
      glListBase(GLuint(c.args[0].u));
      return;
    case CallId::glGenLists: {
      const int64_t n = c.args[0].as_int();
      if (n > kMaxGenLists)
        throw ReplayError(fmt::format("glGenLists {}: over {} names (Mesa allocates every one)", n, kMaxGenLists));
      const GLuint first = glGenLists(GLsizei(n));
      if (first != 0 && n > 0) list_graph_.reserve(first, uint32_t(n));
      return;
    }
    case CallId::glDeleteLists: {
      const int64_t range = c.args[1].as_int();
      if (range > kMaxDeleteRange)
        throw ReplayError(fmt::format("glDeleteLists: a range of {} names is over {} (Mesa visits every name)",
                                      range, kMaxDeleteRange));
      if (range > 0 && !inside_begin_end()) list_graph_.erase(GLuint(c.args[0].u), uint64_t(range));
      glDeleteLists(GLuint(c.args[0].u), GLsizei(range));
      return;
    }
    case CallId::glVertexPointer: set_pointer(c, ArrayKind::Vertex); return;
    case CallId::glNormalPointer: set_pointer(c, ArrayKind::Normal); return;
    case CallId::glColorPointer: set_pointer(c, ArrayKind::Color); return;
    case CallId::glTexCoordPointer: set_pointer(c, ArrayKind::TexCoord); return;
    case CallId::glInterleavedArrays: {
      const Resolved at = blocks_.resolve(c.args[2].ref);
      glInterleavedArrays(as_enum(c, 0), as_int(c, 1), at.ptr);
      sync_arrays(&at);
      return;
    }
    case CallId::glDrawArrays: {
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
      return;
    }
    case CallId::glDrawElements: draw_elements(c, false); return;
    case CallId::glDrawRangeElements: draw_elements(c, true); return;
    case CallId::glArrayElement: {
      const int64_t i = c.args[0].as_int();
      sync_arrays(nullptr);
      // Mesa reads element i whatever its sign (a negative one crashes it).
      if (i < 0) throw ReplayError(fmt::format("glArrayElement: index {} is negative", i));
      check_enabled_arrays(i, i);
      glArrayElement(GLint(i));
      return;
    }
    case CallId::glTexImage2D: tex_image_2d(c); return;
    case CallId::glNewList: new_list(c); return;
    case CallId::glEndList: end_list(); return;
    default:
      throw ReplayError(fmt::format("{}: the reference has no handler for this call",
                                    trace::call_info(c.id).name));
  }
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

void ReferenceRenderer::new_list(const Call& c) {
  glNewList(GLuint(c.args[0].u), as_enum(c, 1));
  // GL tells whether the list was opened (not between glBegin and glEnd,
  // not nested, a valid name and mode).
  const GLint index = get_integer(GL_LIST_INDEX);
  if (index == kUnset || index == 0 || compiling_list_) return;
  compiling_list_ = true;
  compiling_name_ = GLuint(index);
  compiling_mode_ = GLuint(get_integer(GL_LIST_MODE));
  compiling_body_ = {};
  list_calls_any_ = list_calls_missing_ = list_had_begin_ = false;
}

void ReferenceRenderer::end_list() {
  glEndList();
  if (!compiling_list_ || get_integer(GL_LIST_INDEX) != 0) return;
  list_graph_.define(compiling_name_, std::move(compiling_body_));
  compiling_body_ = {};
  compiling_list_ = list_calls_any_ = list_calls_missing_ = list_had_begin_ = false;
}

// Whether a glCallList now runs (and glListBase takes effect) rather than
// only being compiled.
bool ReferenceRenderer::list_calls_execute() const {
  return !compiling_list_ || compiling_mode_ == GL_COMPILE_AND_EXECUTE;
}

void ReferenceRenderer::check_list_budget(const char* call, const std::vector<uint32_t>& names,
                                          std::optional<uint32_t> add) {
  if (!list_calls_execute()) return;
  const uint64_t runs = list_graph_.executions(names, add, list_base_);
  if (runs > kMaxListExecutions)
    throw ReplayError(fmt::format(
        "{}: the display lists it runs call each other so that over {} list executions would follow "
        "(GL limits their nesting depth to 64, not their number); the reference refuses it",
        call, kMaxListExecutions));
  // A list that sets the base leaves it unknown to the reference.
  if (runs > 0 && list_graph_.any_sets_base()) list_base_.reset();
}

void ReferenceRenderer::call_list(const Call& c) {
  check_list_budget("glCallList", {GLuint(c.args[0].u)}, 0u);
  glCallList(GLuint(c.args[0].u));
}

void ReferenceRenderer::call_lists(const Call& c) {
  const int64_t n = c.args[0].as_int();
  const GLenum type = as_enum(c, 1);
  const Resolved at = blocks_.resolve(c.args[2].ref);
  if (n > 0 && call_lists_bytes(type) > 0) check_list_budget("glCallLists", decode_list_names(at, n, type), list_base_);
  glCallLists(GLsizei(n), type, at.ptr);
}

void ReferenceRenderer::tex_image_2d(const Call& c) {
  // (target, level, internalformat, width, height, border, format, type, pixels)
  const int w = as_int(c, 3), h = as_int(c, 4);
  const GLenum format = as_enum(c, 6), type = as_enum(c, 7);
  const Resolved at = blocks_.resolve(c.args[8].ref);
  if (at.ptr && w > 0 && h > 0) {
    const size_t need = tex_image_bytes(w, h, format, type);
    if (need == 0)
      throw ReplayError(fmt::format("glTexImage2D: format 0x{:X} with type 0x{:X} is not a combination the "
                                    "reference can size", format, type));
    if (need > at.available())
      throw ReplayError(fmt::format("glTexImage2D: a {}x{} image needs {} bytes, data block {} has {} from there",
                                    w, h, need, at.block->id, at.available()));
  }
  glTexImage2D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), w, h, as_int(c, 5), format, type, at.ptr);
}

}  // namespace gfx::ref
