#include "client_memory.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

namespace gfx::ref {

void BlockStore::define(const trace::Call& call, bool borrow) {
  auto block = std::make_shared<Block>();
  block->id = call.data_id;
  if (borrow) {
    block->bytes = call.data.data();
  } else {
    block->owned = call.data;
    block->bytes = block->owned.data();
  }
  block->size = call.data.size();
  blocks_[call.data_id] = std::move(block);
}

Resolved BlockStore::resolve(trace::DataRef ref) const {
  if (ref.is_null()) return {};
  const auto it = blocks_.find(ref.id);
  if (it == blocks_.end())
    throw ReplayError(fmt::format("@{}+{}: data block {} is not defined before this call", ref.id,
                                  ref.offset, ref.id));
  const Block& b = *it->second;
  if (ref.offset > b.size)
    throw ReplayError(fmt::format("@{}+{}: offset is past the end of data block {} ({} bytes)", ref.id,
                                  ref.offset, ref.id, b.size));
  return {it->second, b.bytes + ref.offset};
}

const char* array_name(ArrayKind kind) {
  static constexpr const char* names[] = {"GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY",
                                          "GL_TEXTURE_COORD_ARRAY"};
  return names[static_cast<size_t>(kind)];
}

size_t array_element_bytes(int size, uint32_t type) {
  if (size < 1 || size > 4) return 0;
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return size_t(size);
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2 * size_t(size);
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_FIXED: return 4 * size_t(size);
    case GL_DOUBLE: return 8 * size_t(size);
    // Packed types hold a whole element in 32 bits.
    case GL_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_10F_11F_11F_REV: return 4;
    default: return 0;
  }
}

void check_array_range(ArrayKind kind, const ClientArray& a, int64_t first, int64_t last) {
  const char* name = array_name(kind);
  if (a.lost)
    throw ReplayError(fmt::format("{} points outside every data block the reference knows", name));
  if (!a.ptr)
    throw ReplayError(fmt::format("{} is enabled but its pointer is null (set it with a @ID reference)", name));
  const size_t elem = array_element_bytes(a.size, a.type);
  if (elem == 0)
    throw ReplayError(fmt::format("{} has size {} and type 0x{:X}, which the reference cannot check", name,
                                  a.size, a.type));
  const uint64_t stride = a.stride > 0 ? uint64_t(a.stride) : elem;
  const uint64_t offset = uint64_t(a.ptr - a.block->bytes);
  // first, last < 2^32 and stride < 2^31: no overflow in 64 bits.
  const uint64_t end = offset + uint64_t(last) * stride + elem;
  if (first < 0 || last < first || end > a.block->size)
    throw ReplayError(fmt::format(
        "{} elements {}..{} read bytes {}..{} of data block {}, which holds {} bytes", name, first, last,
        offset + uint64_t(first) * stride, end - 1, a.block->id, a.block->size));
}

size_t index_bytes(uint32_t type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return 1;
    case GL_UNSIGNED_SHORT: return 2;
    case GL_UNSIGNED_INT: return 4;
    default: return 0;
  }
}

IndexRange scan_indices(const Resolved& at, int64_t count, uint32_t type) {
  const size_t size = index_bytes(type);
  if (!at.ptr) throw ReplayError("the index pointer is null (give indices with a @ID reference)");
  if (uint64_t(count) * size > at.available())
    throw ReplayError(fmt::format("{} indices of {} bytes need {} bytes but data block {} has {} from there",
                                  count, size, uint64_t(count) * size, at.block->id, at.available()));
  IndexRange r{UINT32_MAX, 0};
  for (int64_t k = 0; k < count; ++k) {
    uint32_t v = 0;
    const uint8_t* p = at.ptr + k * size;
    if (size == 1) {
      v = *p;
    } else if (size == 2) {
      uint16_t s;
      std::memcpy(&s, p, 2);
      v = s;
    } else {
      std::memcpy(&v, p, 4);
    }
    r.min = std::min(r.min, v);
    r.max = std::max(r.max, v);
  }
  return r;
}

size_t call_lists_bytes(uint32_t type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
  }
}

std::vector<uint32_t> decode_list_names(const Resolved& at, int64_t n, uint32_t type) {
  const size_t each = call_lists_bytes(type);
  if (!at.ptr) throw ReplayError("glCallLists: the list of names is a null pointer");
  if (uint64_t(n) * each > at.available())
    throw ReplayError(fmt::format("glCallLists: {} names of {} bytes need {} bytes, data block {} has {} from there",
                                  n, each, uint64_t(n) * each, at.block->id, at.available()));
  std::vector<uint32_t> names(static_cast<size_t>(n));
  for (size_t k = 0; k < names.size(); ++k) {
    const uint8_t* p = at.ptr + k * each;
    uint32_t v = 0;
    switch (type) {
      case GL_BYTE: v = uint32_t(int32_t(int8_t(p[0]))); break;
      case GL_SHORT: { int16_t x; std::memcpy(&x, p, 2); v = uint32_t(int32_t(x)); break; }
      case GL_UNSIGNED_SHORT: { uint16_t x; std::memcpy(&x, p, 2); v = x; break; }
      case GL_INT: case GL_UNSIGNED_INT: std::memcpy(&v, p, 4); break;
      case GL_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        // Only whole names in range can name a list; anything else names none.
        v = (f >= 0 && f < 4294967296.0f) ? uint32_t(f) : 0;
        break;
      }
      default:  // GL_UNSIGNED_BYTE and GL_2/3/4_BYTES: big-endian bytes
        for (size_t b = 0; b < each; ++b) v = (v << 8) | p[b];
    }
    names[k] = v;
  }
  return names;
}

namespace {

int format_components(uint32_t format) {
  switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: case GL_RG: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

// Bytes of one pixel for packed types (the whole pixel in one value).
size_t packed_pixel_bytes(uint32_t type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 0;
  }
}

size_t component_bytes(uint32_t type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

}  // namespace

size_t unpacked_image_bytes(int width, int height, int depth, uint32_t format, uint32_t type,
                            const PixelUnpack& u) {
  if (width <= 0 || height <= 0 || depth <= 0 || u.row_length < 0 || u.skip_pixels < 0 || u.skip_rows < 0 ||
      u.image_height < 0 || u.skip_images < 0 || (u.alignment != 1 && u.alignment != 2 && u.alignment != 4 &&
                                                  u.alignment != 8))
    return 0;
  const uint64_t a = uint64_t(u.alignment);
  const uint64_t pixels_per_row = u.row_length > 0 ? uint64_t(u.row_length) : uint64_t(width);
  uint64_t stride = 0, first = 0, last_row = 0;
  if (type == GL_BITMAP) {
    if (format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return 0;
    stride = ((pixels_per_row + 7) / 8 + a - 1) / a * a;
    first = uint64_t(u.skip_pixels) / 8;
    last_row = (uint64_t(u.skip_pixels) + uint64_t(width) + 7) / 8 - first;
  } else {
    const int comps = format_components(format);
    const size_t packed = packed_pixel_bytes(type);
    const uint64_t component = packed ? packed : component_bytes(type);
    const uint64_t per_pixel = packed ? packed : uint64_t(comps) * component;
    if (comps == 0 || per_pixel == 0) return 0;
    const uint64_t row = pixels_per_row * per_pixel;
    stride = component >= a ? row : (row + a - 1) / a * a;
    first = uint64_t(u.skip_pixels) * per_pixel;
    last_row = uint64_t(width) * per_pixel;
  }
  const uint64_t rows_per_image = u.image_height > 0 ? uint64_t(u.image_height) : uint64_t(height);
  const uint64_t image = rows_per_image * stride;
  const uint64_t total = uint64_t(u.skip_images) * image + uint64_t(u.skip_rows) * stride + first +
                         uint64_t(depth - 1) * image + uint64_t(height - 1) * stride + last_row;
  return size_t(total);
}

size_t tex_image_bytes(int width, int height, uint32_t format, uint32_t type) {
  return unpacked_image_bytes(width, height, 1, format, type, PixelUnpack{});
}

}  // namespace gfx::ref
