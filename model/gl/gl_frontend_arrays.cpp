// The GL front end: client vertex arrays and the draws that read them.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;
using trace::CallId;

namespace {

enum ArraySlot { kPosition, kNormal, kColor, kTexCoord };

const char* slot_name(int slot) {
  static const char* names[] = {"vertex", "normal", "color", "texture coordinate"};
  return names[slot];
}

int slot_of_client_state(GLenum a) {
  switch (a) {
    case GL_VERTEX_ARRAY: return kPosition;
    case GL_NORMAL_ARRAY: return kNormal;
    case GL_COLOR_ARRAY: return kColor;
    case GL_TEXTURE_COORD_ARRAY: return kTexCoord;
    default: return -1;
  }
}

bool valid_pointer(int slot, int size, GLenum type) {
  const bool sized = slot == kNormal ? size == 3 : (size >= (slot == kTexCoord ? 1 : slot == kColor ? 3 : 2) && size <= 4);
  if (!sized) return false;
  switch (type) {
    case GL_SHORT: case GL_INT: case GL_FLOAT: case GL_DOUBLE: return true;
    case GL_BYTE: return slot == kNormal || slot == kColor;
    case GL_UNSIGNED_BYTE: case GL_UNSIGNED_SHORT: case GL_UNSIGNED_INT: return slot == kColor;
    default: return false;
  }
}

}  // namespace

void GlFrontEnd::client_state(const Call& c, GLenum array, bool on) {
  const int slot = slot_of_client_state(array);
  if (slot < 0) {
    if (array == GL_INDEX_ARRAY) return;  // colour indices: no effect on an RGBA visual
    if (array == GL_EDGE_FLAG_ARRAY || array == GL_FOG_COORD_ARRAY || array == GL_SECONDARY_COLOR_ARRAY) {
      if (on) unmodelled(c, fmt::format("glEnableClientState({})", enum_text(array)));
      return;
    }
    return gl_error(c, "GL_INVALID_ENUM", enum_text(array));
  }
  arrays_[slot]->enabled = on;
}

void GlFrontEnd::pointer_call(const Call& c) {
  int slot, size, k = 0;
  switch (c.id) {
    case CallId::glVertexPointer: slot = kPosition; break;
    case CallId::glNormalPointer: slot = kNormal; break;
    case CallId::glColorPointer: slot = kColor; break;
    default: slot = kTexCoord; break;
  }
  if (slot == kNormal) {
    size = 3;
  } else {
    size = static_cast<int>(c[0].as_int());
    k = 1;
  }
  const GLenum type = c[k].as_enum();
  const int64_t stride = c[k + 1].as_int();
  const trace::DataRef ref = c[k + 2].ref;
  if (stride < 0) return gl_error(c, "GL_INVALID_VALUE", "negative stride");
  if (!valid_pointer(slot, size, type))
    return gl_error(c, "GL_INVALID_VALUE", fmt::format("size {} type {}", size, enum_text(type)));
  ArrayPointer& p = *arrays_[slot];
  p.size = size;
  p.type = type;
  p.stride = static_cast<int>(std::min<int64_t>(stride, 1 << 20));
  p.offset = ref.offset;
  p.block.reset();
  if (!ref.is_null()) p.block = block_at(c, ref, 0, "pointer");  // its extent is checked at each draw
}

std::shared_ptr<const GlFrontEnd::Block> GlFrontEnd::block_at(const Call& c, const trace::DataRef& ref,
                                                              uint64_t bytes, const char* what) const {
  if (ref.is_null()) fail(c, fmt::format("{} is null", what));
  auto it = blocks_.find(ref.id);
  if (it == blocks_.end()) fail(c, fmt::format("{} @{} names no data block defined before it", what, ref.id));
  const uint64_t need = ref.offset + bytes;
  if (need > it->second->bytes.size())
    fail(c, fmt::format("{}: {} bytes at offset {} run past the end of data block {} ({} bytes)", what, bytes,
                        ref.offset, ref.id, it->second->bytes.size()));
  return it->second;
}

void GlFrontEnd::read_indices(const Call& c, int64_t count, GLenum type, const trace::DataRef& ref,
                              std::vector<uint32_t>& out, uint32_t& lo, uint32_t& hi) const {
  const uint32_t isize = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  const auto blk = block_at(c, ref, static_cast<uint64_t>(count) * isize, "indices");
  out.resize(static_cast<size_t>(count));
  const uint8_t* p = blk->bytes.data() + ref.offset;
  lo = UINT32_MAX;
  hi = 0;
  for (int64_t k = 0; k < count; ++k) {
    uint32_t v = 0;
    std::memcpy(&v, p + k * isize, isize);  // little-endian
    out[static_cast<size_t>(k)] = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

void GlFrontEnd::interleaved_arrays(const Call& c) {
  // GL 1.5 Table 2.5: enables, sizes and offsets of each format.
  struct Format {
    GLenum name;
    int tex, col, norm, vert;  // component counts (0 = absent)
    GLenum col_type;
  };
  static const Format formats[] = {
      {GL_V2F, 0, 0, 0, 2, GL_FLOAT},          {GL_V3F, 0, 0, 0, 3, GL_FLOAT},
      {GL_C4UB_V2F, 0, 4, 0, 2, GL_UNSIGNED_BYTE}, {GL_C4UB_V3F, 0, 4, 0, 3, GL_UNSIGNED_BYTE},
      {GL_C3F_V3F, 0, 3, 0, 3, GL_FLOAT},      {GL_N3F_V3F, 0, 0, 3, 3, GL_FLOAT},
      {GL_C4F_N3F_V3F, 0, 4, 3, 3, GL_FLOAT},  {GL_T2F_V3F, 2, 0, 0, 3, GL_FLOAT},
      {GL_T4F_V4F, 4, 0, 0, 4, GL_FLOAT},      {GL_T2F_C4UB_V3F, 2, 4, 0, 3, GL_UNSIGNED_BYTE},
      {GL_T2F_C3F_V3F, 2, 3, 0, 3, GL_FLOAT},  {GL_T2F_N3F_V3F, 2, 0, 3, 3, GL_FLOAT},
      {GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3, GL_FLOAT}, {GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4, GL_FLOAT},
  };
  const GLenum name = c[0].as_enum();
  const int64_t stride = c[1].as_int();
  const trace::DataRef ref = c[2].ref;
  const Format* f = nullptr;
  for (const Format& x : formats)
    if (x.name == name) f = &x;
  if (!f) return gl_error(c, "GL_INVALID_ENUM", enum_text(name));
  if (stride < 0) return gl_error(c, "GL_INVALID_VALUE", "negative stride");
  const int col_bytes = f->col == 0 ? 0 : (f->col_type == GL_UNSIGNED_BYTE ? 4 : f->col * 4);
  const int total = f->tex * 4 + col_bytes + f->norm * 4 + f->vert * 4;
  const int s = stride == 0 ? total : static_cast<int>(std::min<int64_t>(stride, 1 << 20));
  std::shared_ptr<const Block> block;
  if (!ref.is_null()) block = block_at(c, ref, 0, "pointer");
  uint32_t off = ref.offset;
  const auto set = [&](int slot, int size, GLenum type, int bytes) {
    ArrayPointer& p = *arrays_[slot];
    p.enabled = size > 0;
    if (size == 0) return;
    p.size = size;
    p.type = type;
    p.stride = s;
    p.block = block;
    p.offset = off;
    off += bytes;
  };
  set(kTexCoord, f->tex, GL_FLOAT, f->tex * 4);
  set(kColor, f->col, f->col_type, col_bytes);
  set(kNormal, f->norm, GL_FLOAT, f->norm * 4);
  set(kPosition, f->vert, GL_FLOAT, f->vert * 4);
}

ArrayBindings GlFrontEnd::bindings(const Call& c, uint32_t max_index, bool need_position) {
  ArrayBindings b;
  b.current = current_;
  AttribArray* out[4] = {&b.position, &b.normal, &b.color, &b.texcoord};
  for (int slot = 0; slot < 4; ++slot) {
    const ArrayPointer& p = *arrays_[slot];
    if (!p.enabled) continue;
    if (!p.block)
      fail(c, fmt::format("{} array is enabled but its pointer is null", slot_name(slot)));
    AttribArray& a = *out[slot];
    a.enabled = true;
    a.size = p.size;
    a.type = p.type;
    a.stride = p.stride;
    const uint64_t need = p.offset + static_cast<uint64_t>(max_index) * a.effective_stride() + a.element_bytes();
    if (need > p.block->bytes.size())
      fail(c, fmt::format("{} array reads {} bytes of its data block (index {} at offset {}, stride {}), "
                          "the block has {}",
                          slot_name(slot), need, max_index, p.offset, a.effective_stride(),
                          p.block->bytes.size()));
    a.base = p.block->bytes.data() + p.offset;
  }
  if (need_position && !b.position.enabled) fail(c, "draw from arrays with GL_VERTEX_ARRAY disabled");
  return b;
}

std::vector<InputVertex> GlFrontEnd::fetch_range(const Call& c, const uint32_t* indices, uint32_t count,
                                                 uint32_t first, uint32_t max_index) {
  const ArrayBindings b = bindings(c, max_index);
  std::vector<InputVertex> v(count);
  for (uint32_t k = 0; k < count; ++k) v[k] = fetch_vertex(b, indices ? indices[k] : first + k);
  return v;
}

void GlFrontEnd::draw_arrays(const Call& c, GLenum mode, int64_t first, int64_t count) {
  if (!is_valid_mode(mode)) return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
  if (count < 0 || first < 0) return gl_error(c, "GL_INVALID_VALUE", "negative first or count");
  if (count == 0) return;
  if (first + count - 1 > UINT32_MAX) fail(c, "vertex range beyond 2^32");
  const auto last = static_cast<uint32_t>(first + count - 1);
  require_window(c);
  ArrayBindings b = bindings(c, last);
  stats_.array_vertices += static_cast<uint64_t>(count);
  DrawCommand d;
  d.mode = mode;
  d.arrays = &b;
  d.first = static_cast<uint32_t>(first);
  d.count = static_cast<uint32_t>(count);
  d.min_index = d.first;
  d.max_index = last;
  submit(c, d);
}

void GlFrontEnd::draw_elements(const Call& c, GLenum mode, int64_t count, GLenum type,
                               const trace::DataRef& ref, bool ranged, uint32_t start, uint32_t end) {
  if (!is_valid_mode(mode)) return gl_error(c, "GL_INVALID_ENUM", enum_text(mode));
  if (count < 0) return gl_error(c, "GL_INVALID_VALUE", "negative count");
  if (ranged && end < start) return gl_error(c, "GL_INVALID_VALUE", "end < start");
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return gl_error(c, "GL_INVALID_ENUM", enum_text(type));
  if (count == 0) return;
  require_window(c);
  uint32_t lo, hi;
  read_indices(c, count, type, ref, index_scratch_, lo, hi);
  const uint32_t isize = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  // glDrawRangeElements promises indices within [start, end]; a trace that
  // breaks the promise is still drawn (Mesa does), as the indices say.
  if (ranged && (lo < start || hi > end))
    diag_.gl_error("glDrawRangeElements indices outside [start, end] (drawn as glDrawElements)", where(c));
  ArrayBindings b = bindings(c, hi);
  stats_.array_vertices += static_cast<uint64_t>(count);
  DrawCommand d;
  d.mode = mode;
  d.arrays = &b;
  d.count = static_cast<uint32_t>(count);
  d.indices = index_scratch_.data();
  d.index_bytes = isize;
  d.min_index = lo;
  d.max_index = hi;
  submit(c, d);
}

void GlFrontEnd::array_element(const Call& c, int64_t index) {
  if (index < 0) return gl_error(c, "GL_INVALID_VALUE", "negative index");
  const auto i = static_cast<uint32_t>(std::min<int64_t>(index, UINT32_MAX));
  // Only enabled arrays are read; with the vertex array off the call only
  // sets current attributes.
  const bool has_position = arrays_[kPosition]->enabled;
  if (!has_position && !arrays_[kNormal]->enabled && !arrays_[kColor]->enabled &&
      !arrays_[kTexCoord]->enabled)
    return;
  const ArrayBindings b = bindings(c, i, has_position);
  const InputVertex v = fetch_vertex(b, i);
  // GL 1.5 2.8: glArrayElement is the glNormal/glColor/glTexCoord/glVertex
  // calls of the enabled arrays, in that order.
  if (arrays_[kNormal]->enabled) current_.normal = v.normal;
  if (arrays_[kColor]->enabled) {
    current_.color = v.color;
    if (!in_begin_) track_color_material();
  }
  if (arrays_[kTexCoord]->enabled) current_.texcoord = v.texcoord;
  if (has_position && in_begin_) {
    ++stats_.array_vertices;
    emit_vertex(v.position);
  }
}

}  // namespace gfx
