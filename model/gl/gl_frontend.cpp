#include "gl_frontend.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "clip/clip_core.h"
#include "gl_call_groups.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Arg;
using trace::ArgKind;
using trace::Call;
using trace::CallId;

namespace {

// Calls GL allows between glBegin and glEnd (GL 1.5 section 2.6.3), besides
// the vertex attribute calls, plus the trace's own records.
bool allowed_in_begin(CallId id) {
  switch (id) {
    case CallId::glEnd: case CallId::glMaterialf: case CallId::glMateriali: case CallId::glMaterialfv:
    case CallId::glMaterialiv: case CallId::glArrayElement: case CallId::glCallList: case CallId::glCallLists:
    case CallId::glEdgeFlag: case CallId::glEdgeFlagv: case CallId::glEvalCoord1f: case CallId::glEvalCoord1fv:
    case CallId::glEvalCoord1d: case CallId::glEvalCoord1dv: case CallId::glEvalCoord2f:
    case CallId::glEvalCoord2fv: case CallId::glEvalCoord2d: case CallId::glEvalCoord2dv:
    case CallId::glEvalPoint1: case CallId::glEvalPoint2: case CallId::data: case CallId::unmodelled:
    case CallId::glFlush:
      return true;
    default: {
      const std::string_view n = trace::call_info(id).name;
      return n.starts_with("glSecondaryColor3") || (n.starts_with("glFogCoord") && !n.starts_with("glFogCoordPointer")) ||
             n.starts_with("glMultiTexCoord") || (n.starts_with("glIndex") && n != "glIndexMask");
    }
  }
}

std::array<CallShape, trace::kCallCount> make_shapes() {
  std::array<CallShape, trace::kCallCount> shapes{};
  for (size_t i = 0; i < trace::kCallCount; ++i) {
    const std::string_view n = trace::call_info(static_cast<CallId>(i)).name;
    const auto digit_after = [&](std::string_view prefix) { return n[prefix.size()] - '0'; };
    CallShape& s = shapes[i];
    if (n.starts_with("glVertex") && !n.starts_with("glVertexPointer")) {
      s = {CallClass::Vertex, digit_after("glVertex")};
    } else if (n.starts_with("glNormal3")) {
      s = {CallClass::Normal, 3};
    } else if (n.starts_with("glColor") && (n[7] == '3' || n[7] == '4')) {
      s = {CallClass::Color, digit_after("glColor")};
    } else if (n.starts_with("glTexCoord") && n[10] >= '1' && n[10] <= '4') {
      s = {CallClass::TexCoord, digit_after("glTexCoord")};
    } else if (n.starts_with("glRect")) {
      s = {CallClass::Rect, 4};
    }
  }
  return shapes;
}

}  // namespace

std::string enum_text(uint32_t v) {
  const std::string_view n = trace::enum_name(v);
  return n.empty() ? fmt::format("0x{:X}", v) : std::string(n);
}

const CallShape& call_shape(CallId id) {
  static const auto shapes = make_shapes();
  return shapes[static_cast<size_t>(id)];
}

float arg_to_float(const Arg& a, bool normalized) {
  if (!normalized) return a.as_float();
  switch (a.kind) {
    case ArgKind::Byte: return (2.0f * static_cast<float>(a.i) + 1.0f) * (1.0f / 255.0f);
    case ArgKind::UByte: return static_cast<float>(a.u) / 255.0f;  // Mesa's table holds u / 255.0F
    case ArgKind::Short: return (2.0f * static_cast<float>(a.i) + 1.0f) * (1.0f / 65535.0f);
    case ArgKind::UShort: return static_cast<float>(a.u) * (1.0f / 65535.0f);
    case ArgKind::Int: return static_cast<float>((2.0 * static_cast<double>(a.i) + 1.0) * (1.0 / 4294967295.0));
    case ArgKind::UInt: return static_cast<float>(static_cast<double>(a.u) * (1.0 / 4294967295.0));
    default: return a.as_float();
  }
}

GlFrontEnd::GlFrontEnd(PipelineSink& sink, Diagnostics& diag, std::string trace_path,
                       trace::TraceFormat format)
    : sink_(sink), diag_(diag), path_(std::move(trace_path)), format_(format) {
  modelview_stack_.assign(1, Mat4{});
  projection_stack_.assign(1, Mat4{});
  texture_stack_.assign(1, Mat4{});
  for (auto& a : arrays_) a = std::make_unique<ArrayPointer>();
  state_.lighting.lights[0].diffuse = {1, 1, 1, 1};
  state_.lighting.lights[0].specular = {1, 1, 1, 1};
}

GlFrontEnd::~GlFrontEnd() = default;

std::string GlFrontEnd::where(const Call& c) const {
  if (format_ == trace::TraceFormat::Text) return fmt::format("{}:{}", path_, c.source_pos);
  return fmt::format("{}: offset {}", path_, c.source_pos);
}

void GlFrontEnd::fail(const Call& c, const std::string& message) const {
  throw trace::TraceError(fmt::format("{}: error: {}", where(c), message));
}

void GlFrontEnd::gl_error(const Call& c, const char* error, const std::string& detail) {
  std::string what = fmt::format("{}: {}", error, trace::call_info(c.id).name);
  if (!detail.empty()) what += " (" + detail + ")";
  diag_.gl_error(what, where(c));
}

void GlFrontEnd::unmodelled(const Call& c, const std::string& what) { diag_.unmodelled(what, where(c)); }

void GlFrontEnd::require_window(const Call& c) const {
  if (width_ == 0) fail(c, fmt::format("{} before the trace's first 'window W H'", trace::call_info(c.id).name));
}

void GlFrontEnd::execute(const Call& c) {
  ++stats_.calls;
  if (compiling_ && compile(c)) return;
  dispatch(c);
}

std::shared_ptr<const RenderState> GlFrontEnd::snapshot() {
  if (dirty_ || !snapshot_) {
    TransformState& t = state_.transform;
    t.modelview = modelview_stack_.back();
    t.projection = projection_stack_.back();
    t.texture = texture_stack_.back();
    t.mvp = t.projection * t.modelview;
    Mat4 inv;
    invert(t.modelview, inv);
    t.normal_matrix = transpose(inv);
    snapshot_ = std::make_shared<const RenderState>(state_);
    dirty_ = false;
    ++stats_.state_snapshots;
  }
  return snapshot_;
}

Mat4& GlFrontEnd::current_matrix() {
  switch (matrix_mode_) {
    case GL_PROJECTION: return projection_stack_.back();
    case GL_TEXTURE: return texture_stack_.back();
    default: return modelview_stack_.back();
  }
}

void GlFrontEnd::matrix_changed() { dirty_ = true; }

void GlFrontEnd::dispatch(const Call& c) {
  const CallShape& shape = call_shape(c.id);
  if (shape.cls != CallClass::Other) {
    if (shape.cls == CallClass::Rect) return rect(c);
    return vertex_attribute(c, trace::call_info(c.id).name);
  }
  if (in_begin_ && !allowed_in_begin(c.id)) return gl_error(c, "GL_INVALID_OPERATION", "inside glBegin/glEnd");
  switch (call_group(c.id)) {
    case CallGroup::Core: break;
    case CallGroup::FragmentState: return fragment_state_call(c);
    case CallGroup::RasterState: return raster_state_call(c);
    case CallGroup::Pixels: return pixel_call(c);
    case CallGroup::Eval: return eval_call(c);
    case CallGroup::VertexData: return vertex_data_call(c);
    case CallGroup::Texture: return texture_call(c);
    case CallGroup::NoEffect: return;
  }
  switch (c.id) {
    case CallId::window: return window(c);
    case CallId::present: return present(c);
    case CallId::data: return data_block(c);
    case CallId::unmodelled:
      return unmodelled(c, std::string(c.data.begin(), c.data.end()));
    case CallId::glBegin: return begin(c, c[0].as_enum());
    case CallId::glEnd: return end(c);
    case CallId::glArrayElement: return array_element(c, c[0].as_int());
    case CallId::glDrawArrays: return draw_arrays(c, c[0].as_enum(), c[1].as_int(), c[2].as_int());
    case CallId::glDrawElements:
      return draw_elements(c, c[0].as_enum(), c[1].as_int(), c[2].as_enum(), c[3].ref, false, 0, 0);
    case CallId::glDrawRangeElements:
      return draw_elements(c, c[0].as_enum(), c[3].as_int(), c[4].as_enum(), c[5].ref, true,
                           static_cast<uint32_t>(c[1].u), static_cast<uint32_t>(c[2].u));
    case CallId::glVertexPointer: case CallId::glNormalPointer: case CallId::glColorPointer:
    case CallId::glTexCoordPointer:
      return pointer_call(c);
    case CallId::glInterleavedArrays: return interleaved_arrays(c);
    case CallId::glEnableClientState: return client_state(c, c[0].as_enum(), true);
    case CallId::glDisableClientState: return client_state(c, c[0].as_enum(), false);
    case CallId::glEnable: return enable(c, c[0].as_enum(), true);
    case CallId::glDisable: return enable(c, c[0].as_enum(), false);
    case CallId::glNewList: return new_list(c);
    case CallId::glEndList: return end_list(c);
    case CallId::glCallList: return call_list(c, static_cast<uint32_t>(c[0].u));
    case CallId::glCallLists: return call_lists(c);
    case CallId::glGenLists: case CallId::glFlush: case CallId::glFinish: case CallId::glHint:
      return;
    case CallId::glDeleteLists: {
      const int64_t range = c[1].as_int();
      if (range < 0) return gl_error(c, "GL_INVALID_VALUE", "negative range");
      for (int64_t k = 0; k < range; ++k) lists_.erase(static_cast<uint32_t>(c[0].u + k));
      return;
    }
    case CallId::glListBase: list_base_ = static_cast<uint32_t>(c[0].u); return;
    case CallId::glPushAttrib: return push_attrib(c);
    case CallId::glPopAttrib: return pop_attrib(c);
    case CallId::glClear: return clear(c);
    case CallId::glLightf: case CallId::glLighti: case CallId::glLightfv: case CallId::glLightiv:
    case CallId::glLightModelf: case CallId::glLightModeli: case CallId::glLightModelfv:
    case CallId::glLightModeliv: case CallId::glMaterialf: case CallId::glMateriali:
    case CallId::glMaterialfv: case CallId::glMaterialiv: case CallId::glColorMaterial:
      return lighting_call(c);
    case CallId::glMatrixMode: case CallId::glLoadIdentity: case CallId::glPushMatrix:
    case CallId::glPopMatrix: case CallId::glLoadMatrixf: case CallId::glLoadMatrixd:
    case CallId::glMultMatrixf: case CallId::glMultMatrixd: case CallId::glLoadTransposeMatrixf:
    case CallId::glLoadTransposeMatrixd: case CallId::glMultTransposeMatrixf:
    case CallId::glMultTransposeMatrixd: case CallId::glTranslatef: case CallId::glTranslated:
    case CallId::glRotatef: case CallId::glRotated: case CallId::glScalef: case CallId::glScaled:
    case CallId::glFrustum: case CallId::glOrtho:
      return matrix_call(c);
    default:
      return state_call(c);
  }
}

void GlFrontEnd::vertex_attribute(const Call& c, std::string_view) {
  const CallShape& s = call_shape(c.id);
  switch (s.cls) {
    case CallClass::Vertex: {
      Vec4 p{0, 0, 0, 1};
      for (int k = 0; k < s.components; ++k) p[k] = arg_to_float(c[k], false);
      if (!in_begin_) return;  // GL: undefined outside glBegin/glEnd; ignored
      return emit_vertex(p);
    }
    case CallClass::Normal:
      current_.normal = {arg_to_float(c[0], true), arg_to_float(c[1], true), arg_to_float(c[2], true)};
      return;
    case CallClass::Color: {
      Vec4 col{0, 0, 0, 1};
      for (int k = 0; k < s.components; ++k) col[k] = arg_to_float(c[k], true);
      current_.color = col;
      if (!in_begin_) track_color_material();
      return;
    }
    case CallClass::TexCoord: {
      Vec4 t{0, 0, 0, 1};
      for (int k = 0; k < s.components; ++k) t[k] = arg_to_float(c[k], false);
      current_.texcoord = t;
      return;
    }
    default:
      return;
  }
}

void GlFrontEnd::emit_vertex(const Vec4& position) {
  InputVertex v = current_;
  v.position = position;
  immediate_.push_back(v);
}

void GlFrontEnd::track_color_material() {
  // GL 1.5 2.14.3: with COLOR_MATERIAL enabled the tracked material
  // parameters follow the current colour and keep it when disabled later.
  LightingState& l = state_.lighting;
  if (!l.color_material) return;
  const Vec4& col = current_.color;
  for (int face = 0; face < 2; ++face) {
    const GLenum f = face == 0 ? GL_FRONT : GL_BACK;
    if (l.color_material_face != GL_FRONT_AND_BACK && l.color_material_face != f) continue;
    MaterialParams& m = face == 0 ? l.front : l.back;
    switch (l.color_material_mode) {
      case GL_AMBIENT: m.ambient = col; break;
      case GL_DIFFUSE: m.diffuse = col; break;
      case GL_SPECULAR: m.specular = col; break;
      case GL_EMISSION: m.emission = col; break;
      default: m.ambient = col; m.diffuse = col; break;
    }
  }
  dirty_ = true;
}

void GlFrontEnd::begin(const Call& c, GLenum mode) {
  if (!is_valid_mode(mode)) return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
  in_begin_ = true;
  begin_mode_ = mode;
  immediate_.clear();
}

void GlFrontEnd::end(const Call& c) {
  if (!in_begin_) return gl_error(c, "GL_INVALID_OPERATION", "glEnd without glBegin");
  in_begin_ = false;
  stats_.immediate_vertices += immediate_.size();
  if (!immediate_.empty()) draw_vertices(c, begin_mode_, immediate_);
  track_color_material();
}

void GlFrontEnd::rect(const Call& c) {
  if (in_begin_) return gl_error(c, "GL_INVALID_OPERATION", "inside glBegin/glEnd");
  const float x1 = c[0].as_float(), y1 = c[1].as_float(), x2 = c[2].as_float(), y2 = c[3].as_float();
  // GL 1.5 2.10: glRect is glBegin(GL_POLYGON) with four glVertex2 calls.
  std::vector<InputVertex> v(4, current_);
  v[0].position = {x1, y1, 0, 1};
  v[1].position = {x2, y1, 0, 1};
  v[2].position = {x2, y2, 0, 1};
  v[3].position = {x1, y2, 0, 1};
  draw_vertices(c, GL_POLYGON, v);
}

void GlFrontEnd::draw_vertices(const Call& c, GLenum mode, const std::vector<InputVertex>& vertices) {
  ArrayBindings b;
  const auto bind = [&](AttribArray& a, const void* first, int size) {
    a.enabled = true;
    a.base = static_cast<const uint8_t*>(first);
    a.size = size;
    a.type = GL_FLOAT;
    a.stride = sizeof(InputVertex);
  };
  bind(b.position, &vertices[0].position, 4);
  bind(b.normal, &vertices[0].normal, 3);
  bind(b.color, &vertices[0].color, 4);
  bind(b.texcoord, &vertices[0].texcoord, 4);
  DrawCommand d;
  d.mode = mode;
  d.arrays = &b;
  d.count = static_cast<uint32_t>(vertices.size());
  d.immediate = true;
  submit(c, d);
}

void GlFrontEnd::submit(const Call& c, DrawCommand& d) {
  require_window(c);
  d.state = snapshot();
  ++stats_.draws;
  sink_.draw(d);
}

void GlFrontEnd::matrix_call(const Call& c) {
  std::vector<Mat4>* stack = &modelview_stack_;
  size_t max_depth = kMaxModelviewDepth;
  if (matrix_mode_ == GL_PROJECTION) {
    stack = &projection_stack_;
    max_depth = kMaxProjectionDepth;
  } else if (matrix_mode_ == GL_TEXTURE) {
    stack = &texture_stack_;
    max_depth = kMaxTextureDepth;
  }
  const auto matrix_arg = [&]() {
    Mat4 m;
    for (int k = 0; k < 16; ++k) m.m[k] = c[k].as_float();
    return m;
  };
  Mat4& top = current_matrix();
  switch (c.id) {
    case CallId::glMatrixMode: {
      const GLenum mode = c[0].as_enum();
      if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
        return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
      matrix_mode_ = mode;
      return;
    }
    case CallId::glLoadIdentity: top = Mat4{}; break;
    case CallId::glPushMatrix:
      if (stack->size() >= max_depth) return gl_error(c, "GL_STACK_OVERFLOW");
      stack->push_back(stack->back());
      break;
    case CallId::glPopMatrix:
      if (stack->size() <= 1) return gl_error(c, "GL_STACK_UNDERFLOW");
      stack->pop_back();
      break;
    case CallId::glLoadMatrixf: case CallId::glLoadMatrixd: top = matrix_arg(); break;
    case CallId::glMultMatrixf: case CallId::glMultMatrixd: top = top * matrix_arg(); break;
    case CallId::glLoadTransposeMatrixf: case CallId::glLoadTransposeMatrixd:
      top = transpose(matrix_arg());
      break;
    case CallId::glMultTransposeMatrixf: case CallId::glMultTransposeMatrixd:
      top = top * transpose(matrix_arg());
      break;
    case CallId::glTranslatef: case CallId::glTranslated:
      mat_translate(top, c[0].as_float(), c[1].as_float(), c[2].as_float());
      break;
    case CallId::glScalef: case CallId::glScaled:
      mat_scale(top, c[0].as_float(), c[1].as_float(), c[2].as_float());
      break;
    case CallId::glRotatef: case CallId::glRotated:
      mat_rotate(top, c[0].as_float(), c[1].as_float(), c[2].as_float(), c[3].as_float());
      break;
    case CallId::glFrustum: case CallId::glOrtho: {
      const float l = c[0].as_float(), r = c[1].as_float(), b = c[2].as_float();
      const float t = c[3].as_float(), n = c[4].as_float(), f = c[5].as_float();
      if (c.id == CallId::glFrustum) {
        if (n <= 0 || f <= 0 || l == r || b == t || n == f) return gl_error(c, "GL_INVALID_VALUE");
        mat_frustum(top, l, r, b, t, n, f);
      } else {
        if (l == r || b == t || n == f) return gl_error(c, "GL_INVALID_VALUE");
        mat_ortho(top, l, r, b, t, n, f);
      }
      break;
    }
    default:
      return;
  }
  matrix_changed();
}

void GlFrontEnd::clear(const Call& c) {
  require_window(c);
  const GLbitfield mask = static_cast<GLbitfield>(c[0].u);
  constexpr GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                               GL_ACCUM_BUFFER_BIT;
  if (mask & ~known) return gl_error(c, "GL_INVALID_VALUE", trace::bitfield_to_string(mask));
  if (mask & (GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
    unmodelled(c, "glClear of the stencil or accumulation buffer");
  ClearCommand cc;
  cc.state = snapshot();
  cc.mask = mask;
  cc.color = clear_color_;
  cc.depth = clear_depth_;
  sink_.clear(cc);
}

void GlFrontEnd::window(const Call& c) {
  const int64_t w = c[0].as_int(), h = c[1].as_int();
  if (w < 1 || h < 1 || w > kMaxViewportSize || h > kMaxViewportSize)
    fail(c, fmt::format("window size {}x{} out of range (expected 1..{} in each dimension)", w, h,
                        kMaxViewportSize));
  if (in_begin_) fail(c, "'window' inside glBegin/glEnd");
  const bool first = width_ == 0;
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
  if (first) {
    // GL: the viewport and scissor start as the window the first time a
    // context is made current.
    state_.viewport.x = state_.viewport.y = 0;
    state_.viewport.width = width_;
    state_.viewport.height = height_;
    state_.raster.scissor_x = state_.raster.scissor_y = 0;
    state_.raster.scissor_w = width_;
    state_.raster.scissor_h = height_;
    dirty_ = true;
  }
  sink_.resize(width_, height_);
}

void GlFrontEnd::present(const Call& c) {
  require_window(c);
  if (in_begin_) fail(c, "'present' inside glBegin/glEnd");
  sink_.present();
  ++frames_;
}

void GlFrontEnd::data_block(const Call& c) {
  if (c.data_id == 0) fail(c, "data block id 0 is reserved for the null pointer");
  auto b = std::make_shared<Block>();
  b->type = c.data_type;
  b->bytes = c.data;
  stats_.data_bytes += c.data.size();
  blocks_[c.data_id] = std::move(b);
}

}  // namespace gfx
