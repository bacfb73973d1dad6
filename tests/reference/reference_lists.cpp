// The reference renderer's display lists: what a list being compiled calls
// (for the execution bound and the Mesa crash guards), the top-level calls
// that run lists, and the limits on name allocation.
#include "reference_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <fmt/format.h>

#include "gl_query.h"

namespace gfx::ref {

using trace::Call;
using trace::CallId;
using namespace gl;

// Mesa 22.3's display-list compiler crashes on lists that both hold a
// glBegin and call a list that does not exist at that point (a forward
// reference, or a list deleted during the compile), in either order: e.g.
// glNewList 1 GL_COMPILE, glBegin GL_LINE_LOOP, glVertex2f 1 2, glNormal3f
// 4 3 -2, glEnd, glCallList 4, glEndList (found by fuzzing, reproduced in C
// on OSMesa). With a list that exists, the same mix (glCallList 1, glBegin
// GL_QUADS, glVertex2f, glEndList) makes glEndList memcpy 32 bytes past a
// realloc'd buffer (AddressSanitizer, inside libOSMesa). The reference
// refuses any list that holds a glBegin and calls a list; lists with only
// one of the two are kept.
void ReferenceRenderer::track_list_compile(const Call& c) {
  constexpr const char* kRefusal =
      "{}: a display list that holds a glBegin and calls another list can crash Mesa 22.3 (a missing "
      "list) or make it read past a buffer (an existing one, seen by AddressSanitizer), so the reference "
      "refuses the trace";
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
      if (list_had_begin_) refuse();
      list_calls_missing_ = list_calls_missing_ || missing;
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
      if (list_calls_any_) refuse();
      list_had_begin_ = true;
      break;
    default: break;
  }
}

void ReferenceRenderer::list_base(const Call& c) {
  if (list_calls_execute() && !inside_begin_end()) list_base_ = GLuint(c.args[0].u);
  glListBase(GLuint(c.args[0].u));
}

void ReferenceRenderer::gen_lists(const Call& c) {
  const int64_t n = c.args[0].as_int();
  if (n > kMaxGenLists)
    throw ReplayError(fmt::format("glGenLists {}: over {} names (Mesa allocates every one)", n, kMaxGenLists));
  const GLuint first = glGenLists(GLsizei(n));
  if (first != 0 && n > 0) list_graph_.reserve(first, uint32_t(n));
}

void ReferenceRenderer::delete_lists(const Call& c) {
  const int64_t range = c.args[1].as_int();
  if (range > kMaxDeleteRange)
    throw ReplayError(fmt::format("glDeleteLists: a range of {} names is over {} (Mesa visits every name)", range,
                                  kMaxDeleteRange));
  if (range > 0 && !inside_begin_end()) list_graph_.erase(GLuint(c.args[0].u), uint64_t(range));
  glDeleteLists(GLuint(c.args[0].u), GLsizei(range));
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
  // Mesa ends the list even between an executed glBegin and glEnd (where
  // the query is refused), unlike the other list calls.
  const GLint index = get_integer(GL_LIST_INDEX);
  if (!compiling_list_ || (index != 0 && index != kUnset)) return;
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
  if (lists_may_change_arrays_) sync_arrays(nullptr);
}

void ReferenceRenderer::call_lists(const Call& c) {
  const int64_t n = c.args[0].as_int();
  const GLenum type = as_enum(c, 1);
  const Resolved at = blocks_.resolve(c.args[2].ref);
  if (n > 0 && call_lists_bytes(type) > 0) check_list_budget("glCallLists", decode_list_names(at, n, type), list_base_);
  glCallLists(GLsizei(n), type, at.ptr);
  if (lists_may_change_arrays_) sync_arrays(nullptr);
}

}  // namespace gfx::ref
