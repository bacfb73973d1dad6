// The GL front end: display lists and the attribute stack.
#include <fmt/format.h>

#include <cstring>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;
using trace::CallId;

namespace {

// Calls that execute immediately even while a list is being compiled
// (GL 1.5 section 5.4), plus the trace's own records.
bool executes_immediately(CallId id) {
  switch (id) {
    case CallId::glNewList: case CallId::glEndList: case CallId::glGenLists:
    case CallId::glDeleteLists: case CallId::glEnableClientState: case CallId::glDisableClientState:
    case CallId::glVertexPointer: case CallId::glNormalPointer: case CallId::glColorPointer:
    case CallId::glTexCoordPointer: case CallId::glInterleavedArrays: case CallId::glFlush:
    case CallId::glFinish: case CallId::window: case CallId::present: case CallId::data:
    case CallId::unmodelled:
      return true;
    default:
      return false;
  }
}

}  // namespace

bool GlFrontEnd::compile(const Call& c) {
  if (executes_immediately(c.id)) return false;
  auto& items = *compiling_;
  const auto capture = [&](GLenum mode, std::vector<InputVertex> v) {
    ListItem item;
    item.call = c;
    item.mode = mode;
    item.vertices = std::make_shared<const std::vector<InputVertex>>(std::move(v));
    items.push_back(std::move(item));
  };
  switch (c.id) {
    // Client arrays are dereferenced when the draw is compiled.
    case CallId::glDrawArrays: {
      const GLenum mode = c[0].as_enum();
      const int64_t first = c[1].as_int(), count = c[2].as_int();
      if (!is_valid_mode(mode) || first < 0 || count <= 0 || first + count - 1 > UINT32_MAX) break;
      capture(mode, fetch_range(c, nullptr, static_cast<uint32_t>(count), static_cast<uint32_t>(first),
                                static_cast<uint32_t>(first + count - 1)));
      return compile_mode_ == GL_COMPILE;
    }
    case CallId::glDrawElements: case CallId::glDrawRangeElements: {
      const bool ranged = c.id == CallId::glDrawRangeElements;
      const GLenum mode = c[0].as_enum();
      const int64_t count = c[ranged ? 3 : 1].as_int();
      const GLenum type = c[ranged ? 4 : 2].as_enum();
      const trace::DataRef ref = c[ranged ? 5 : 3].ref;
      const bool index_type = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
      if (!is_valid_mode(mode) || count <= 0 || !index_type) break;  // GL's error comes when it runs
      std::vector<uint32_t> idx;
      uint32_t lo, hi;
      read_indices(c, count, type, ref, idx, lo, hi);
      capture(mode, fetch_range(c, idx.data(), static_cast<uint32_t>(count), 0, hi));
      return compile_mode_ == GL_COMPILE;
    }
    case CallId::glArrayElement: {
      // Compiled as the glNormal/glColor/glTexCoord/glVertex calls it makes.
      const int64_t index = c[0].as_int();
      if (index < 0 || index > UINT32_MAX) break;
      const ArrayBindings b = bindings(c, static_cast<uint32_t>(index), false);
      const InputVertex v = fetch_vertex(b, static_cast<uint32_t>(index));
      const auto add = [&](CallId id, std::initializer_list<double> vals) {
        ListItem item;
        item.call = trace::make_call(id, vals);
        item.call.source_pos = c.source_pos;
        items.push_back(std::move(item));
      };
      if (b.normal.enabled) add(CallId::glNormal3f, {v.normal.x, v.normal.y, v.normal.z});
      if (b.color.enabled) add(CallId::glColor4f, {v.color.x, v.color.y, v.color.z, v.color.w});
      if (b.texcoord.enabled) add(CallId::glTexCoord4f, {v.texcoord.x, v.texcoord.y, v.texcoord.z, v.texcoord.w});
      if (b.position.enabled) add(CallId::glVertex4f, {v.position.x, v.position.y, v.position.z, v.position.w});
      return compile_mode_ == GL_COMPILE;
    }
    default:
      break;
  }
  ListItem item;
  item.call = c;
  items.push_back(std::move(item));
  return compile_mode_ == GL_COMPILE;
}

void GlFrontEnd::new_list(const Call& c) {
  const uint32_t list = static_cast<uint32_t>(c[0].u);
  const GLenum mode = c[1].as_enum();
  if (list == 0) return gl_error(c, "GL_INVALID_VALUE", "list 0");
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
  if (compiling_ || in_begin_) return gl_error(c, "GL_INVALID_OPERATION", "glNewList while compiling a list");
  compiling_list_ = list;
  compile_mode_ = mode;
  compiling_ = std::make_shared<std::vector<ListItem>>();
}

void GlFrontEnd::end_list(const Call& c) {
  if (!compiling_) return gl_error(c, "GL_INVALID_OPERATION", "glEndList without glNewList");
  if (in_begin_) return gl_error(c, "GL_INVALID_OPERATION", "inside glBegin/glEnd");
  // The list replaces any old one only now, so a list may call its old self.
  lists_[compiling_list_] = std::move(compiling_);
  compiling_.reset();
}

void GlFrontEnd::call_list(const Call& c, uint32_t list) {
  auto it = lists_.find(list);
  if (it == lists_.end()) return;  // GL: calling an undefined list does nothing
  if (list_depth_ >= kMaxListNesting) return gl_error(c, "GL_INVALID_OPERATION", "display lists nested too deep");
  ++stats_.list_calls;
  ++list_depth_;
  const auto items = it->second;  // keeps the list alive if it deletes itself
  for (const ListItem& item : *items) {
    if (item.vertices) {
      if (in_begin_) {
        gl_error(item.call, "GL_INVALID_OPERATION", "inside glBegin/glEnd");
        continue;
      }
      draw_vertices(item.call, item.mode, *item.vertices);
    } else {
      dispatch(item.call);
    }
  }
  --list_depth_;
}

void GlFrontEnd::call_lists(const Call& c) {
  const int64_t n = c[0].as_int();
  const GLenum type = c[1].as_enum();
  const trace::DataRef ref = c[2].ref;
  if (n < 0) return gl_error(c, "GL_INVALID_VALUE", "negative count");
  size_t size;
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: size = 1; break;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: size = 2; break;
    case GL_3_BYTES: size = 3; break;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: size = 4; break;
    default: return gl_error(c, "GL_INVALID_ENUM", enum_text(type));
  }
  if (n == 0) return;
  const auto block = block_at(c, ref, static_cast<uint64_t>(n) * size, "glCallLists list names");
  const uint8_t* p = block->bytes.data() + ref.offset;
  for (int64_t k = 0; k < n; ++k, p += size) {
    int64_t name;
    switch (type) {
      case GL_BYTE: name = static_cast<int8_t>(p[0]); break;
      case GL_UNSIGNED_BYTE: name = p[0]; break;
      case GL_SHORT: { int16_t s; std::memcpy(&s, p, 2); name = s; break; }
      case GL_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, p, 2); name = s; break; }
      case GL_INT: { int32_t s; std::memcpy(&s, p, 4); name = s; break; }
      case GL_UNSIGNED_INT: { uint32_t s; std::memcpy(&s, p, 4); name = s; break; }
      case GL_FLOAT: { float f; std::memcpy(&f, p, 4); name = static_cast<int64_t>(f); break; }
      case GL_2_BYTES: name = p[0] * 256 + p[1]; break;
      case GL_3_BYTES: name = (p[0] * 256 + p[1]) * 256 + p[2]; break;
      default: name = ((p[0] * 256 + p[1]) * 256 + p[2]) * 256 + p[3]; break;
    }
    call_list(c, static_cast<uint32_t>(name + list_base_));
  }
}

void GlFrontEnd::push_attrib(const Call& c) {
  if (attrib_stack_.size() >= kMaxAttribDepth) return gl_error(c, "GL_STACK_OVERFLOW");
  attrib_stack_.push_back({static_cast<GLbitfield>(c[0].u), state_, current_, matrix_mode_, clear_color_,
                           clear_depth_, list_base_});
}

void GlFrontEnd::pop_attrib(const Call& c) {
  if (attrib_stack_.empty()) return gl_error(c, "GL_STACK_UNDERFLOW");
  const AttribFrame f = std::move(attrib_stack_.back());
  attrib_stack_.pop_back();
  const GLbitfield m = f.mask;
  const RenderState& o = f.state;
  RenderState& s = state_;
  if (m & GL_CURRENT_BIT) current_ = f.current;
  if (m & GL_POINT_BIT) s.raster.point_size = o.raster.point_size;
  if (m & GL_LINE_BIT) s.raster.line_width = o.raster.line_width;
  if (m & GL_POLYGON_BIT) {
    s.raster.cull_enabled = o.raster.cull_enabled;
    s.raster.cull_face = o.raster.cull_face;
    s.raster.front_face = o.raster.front_face;
    s.raster.polygon_mode_front = o.raster.polygon_mode_front;
    s.raster.polygon_mode_back = o.raster.polygon_mode_back;
  }
  if (m & GL_LIGHTING_BIT) {
    s.lighting = o.lighting;
    s.raster.shade_model = o.raster.shade_model;
  }
  if (m & GL_DEPTH_BUFFER_BIT) {
    s.depth = o.depth;
    clear_depth_ = f.clear_depth;
  }
  if (m & GL_COLOR_BUFFER_BIT) {
    s.blend = o.blend;
    clear_color_ = f.clear_color;
  }
  if (m & GL_VIEWPORT_BIT) s.viewport = o.viewport;
  if (m & GL_TRANSFORM_BIT) {
    matrix_mode_ = f.matrix_mode;
    s.transform.normalize = o.transform.normalize;
    s.transform.rescale_normal = o.transform.rescale_normal;
  }
  if (m & GL_ENABLE_BIT) {
    s.lighting.enabled = o.lighting.enabled;
    for (int i = 0; i < kMaxLights; ++i) s.lighting.lights[i].enabled = o.lighting.lights[i].enabled;
    s.lighting.color_material = o.lighting.color_material;
    s.depth.test_enabled = o.depth.test_enabled;
    s.raster.cull_enabled = o.raster.cull_enabled;
    s.raster.scissor_enabled = o.raster.scissor_enabled;
    s.blend.enabled = o.blend.enabled;
    s.blend.alpha_test_enabled = o.blend.alpha_test_enabled;
    s.transform.normalize = o.transform.normalize;
    s.transform.rescale_normal = o.transform.rescale_normal;
  }
  if (m & GL_SCISSOR_BIT) {
    s.raster.scissor_enabled = o.raster.scissor_enabled;
    s.raster.scissor_x = o.raster.scissor_x;
    s.raster.scissor_y = o.raster.scissor_y;
    s.raster.scissor_w = o.raster.scissor_w;
    s.raster.scissor_h = o.raster.scissor_h;
  }
  if (m & GL_LIST_BIT) list_base_ = f.list_base;
  dirty_ = true;
}

}  // namespace gfx
