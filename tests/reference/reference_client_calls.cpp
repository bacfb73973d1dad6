// The reference renderer's handlers for calls that read client memory
// (pixel rectangles, stipples, evaluator maps, texture images, name lists,
// buffer data) or write into an output buffer (glReadPixels, selection and
// feedback buffers). Each sizes what GL would read from the unpack state GL
// holds and refuses a data block that is too short, so that Mesa never
// reads outside client memory; a null pointer is passed on only where GL
// defines it (no image, or a buffer object offset of 0), and otherwise the
// call is skipped as an invalid pointer.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>

#include <algorithm>

#include "gl_query.h"
#include "reference_renderer.h"

namespace gfx::ref {

using gl::as_enum;
using gl::as_int;
using trace::Call;
using trace::CallId;

namespace {

PixelUnpack current_unpack() {
  PixelUnpack u;
  u.alignment = gl::get_integer(GL_UNPACK_ALIGNMENT);
  u.row_length = gl::get_integer(GL_UNPACK_ROW_LENGTH);
  u.skip_pixels = gl::get_integer(GL_UNPACK_SKIP_PIXELS);
  u.skip_rows = gl::get_integer(GL_UNPACK_SKIP_ROWS);
  u.image_height = gl::get_integer(GL_UNPACK_IMAGE_HEIGHT);
  u.skip_images = gl::get_integer(GL_UNPACK_SKIP_IMAGES);
  return u;
}

// Values a map of `target` holds per control point (GL 1.5 table 5.1); 0 for
// a target that is not a map.
int map_components(GLenum target) {
  switch (target) {
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    default: return 0;
  }
}

// The largest output buffer the reference allocates (a 4096x4096 RGBA float read).
constexpr uint64_t kMaxOutputBytes = uint64_t(1) << 28;

}  // namespace

// Resolves argument k and checks that `need` bytes follow it; nullptr for a
// null reference.
const void* ReferenceRenderer::client_bytes(const Call& c, size_t k, uint64_t need) const {
  const Resolved at = blocks_.resolve(c.args[k].ref);
  if (!at.ptr) return nullptr;
  if (need > at.available())
    throw ReplayError(fmt::format("{}: needs {} bytes of client memory, data block {} has {} from there",
                                  trace::call_info(c.id).name, need, at.block->id, at.available()));
  return at.ptr;
}

// Bytes of an image argument, or a ReplayError when GL would read it but the
// reference cannot size it.
uint64_t ReferenceRenderer::image_bytes(const Call& c, size_t ref, int w, int h, int d, GLenum format,
                                        GLenum type) const {
  if (c.args[ref].ref.is_null() || w <= 0 || h <= 0 || d <= 0) return 0;
  const size_t need = unpacked_image_bytes(w, h, d, format, type, current_unpack());
  if (need == 0)
    throw ReplayError(fmt::format("{}: format 0x{:X} with type 0x{:X} is not a combination the reference can size",
                                  trace::call_info(c.id).name, format, type));
  return need;
}

void ReferenceRenderer::client_memory_call(const Call& c) {
  const auto n_of = [&](size_t k) { return std::max<int64_t>(0, c.args[k].as_int()); };
  switch (c.id) {
    case CallId::glBitmap: {
      const int w = as_int(c, 0), h = as_int(c, 1);
      const void* p = client_bytes(c, 6, image_bytes(c, 6, w, h, 1, GL_COLOR_INDEX, GL_BITMAP));
      return glBitmap(w, h, c.args[2].as_float(), c.args[3].as_float(), c.args[4].as_float(),
                      c.args[5].as_float(), static_cast<const GLubyte*>(p));
    }
    case CallId::glDrawPixels: {
      const int w = as_int(c, 0), h = as_int(c, 1);
      const void* p = client_bytes(c, 4, image_bytes(c, 4, w, h, 1, as_enum(c, 2), as_enum(c, 3)));
      if (!p && w > 0 && h > 0) return;  // no pixels to read: an invalid pointer
      return glDrawPixels(w, h, as_enum(c, 2), as_enum(c, 3), p);
    }
    case CallId::glPolygonStipple: {
      const void* p = client_bytes(c, 0, image_bytes(c, 0, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP));
      if (p) glPolygonStipple(static_cast<const GLubyte*>(p));
      return;
    }
    case CallId::glPixelMapfv: case CallId::glPixelMapuiv: case CallId::glPixelMapusv: {
      const int64_t n = n_of(1);
      const uint64_t each = c.id == CallId::glPixelMapusv ? 2 : 4;
      const void* p = client_bytes(c, 2, uint64_t(n) * each);
      if (!p) return;
      if (c.id == CallId::glPixelMapfv) return glPixelMapfv(as_enum(c, 0), GLsizei(n), static_cast<const GLfloat*>(p));
      if (c.id == CallId::glPixelMapuiv) return glPixelMapuiv(as_enum(c, 0), GLsizei(n), static_cast<const GLuint*>(p));
      return glPixelMapusv(as_enum(c, 0), GLsizei(n), static_cast<const GLushort*>(p));
    }
    case CallId::glMap1f: case CallId::glMap1d: {
      // (target, u1, u2, stride, order, points): order points, stride values apart.
      const int comps = map_components(as_enum(c, 0));
      const int64_t stride = c.args[3].as_int(), order = c.args[4].as_int();
      if (comps == 0 || stride < comps || order < 1 || order > 64) return;  // GL refuses it before reading
      const uint64_t each = c.id == CallId::glMap1f ? 4 : 8;
      const void* p = client_bytes(c, 5, (uint64_t(order - 1) * uint64_t(stride) + uint64_t(comps)) * each);
      if (!p) return;
      if (c.id == CallId::glMap1f)
        return glMap1f(as_enum(c, 0), c.args[1].as_float(), c.args[2].as_float(), GLint(stride), GLint(order),
                       static_cast<const GLfloat*>(p));
      return glMap1d(as_enum(c, 0), c.args[1].as_double(), c.args[2].as_double(), GLint(stride), GLint(order),
                     static_cast<const GLdouble*>(p));
    }
    case CallId::glMap2f: case CallId::glMap2d: {
      // (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)
      const int comps = map_components(as_enum(c, 0));
      const int64_t us = c.args[3].as_int(), uo = c.args[4].as_int(), vs = c.args[7].as_int(),
                    vo = c.args[8].as_int();
      if (comps == 0 || us < comps || vs < comps || uo < 1 || vo < 1 || uo > 64 || vo > 64) return;
      const uint64_t each = c.id == CallId::glMap2f ? 4 : 8;
      const uint64_t values = uint64_t(uo - 1) * uint64_t(us) + uint64_t(vo - 1) * uint64_t(vs) + uint64_t(comps);
      const void* p = client_bytes(c, 9, values * each);
      if (!p) return;
      if (c.id == CallId::glMap2f)
        return glMap2f(as_enum(c, 0), c.args[1].as_float(), c.args[2].as_float(), GLint(us), GLint(uo),
                       c.args[5].as_float(), c.args[6].as_float(), GLint(vs), GLint(vo), static_cast<const GLfloat*>(p));
      return glMap2d(as_enum(c, 0), c.args[1].as_double(), c.args[2].as_double(), GLint(us), GLint(uo),
                     c.args[5].as_double(), c.args[6].as_double(), GLint(vs), GLint(vo), static_cast<const GLdouble*>(p));
    }
    case CallId::glDeleteTextures: case CallId::glDeleteBuffers: case CallId::glDeleteQueries: {
      const int64_t n = n_of(0);
      const auto* names = static_cast<const GLuint*>(client_bytes(c, 1, uint64_t(n) * 4));
      if (!names) return;
      if (c.id == CallId::glDeleteTextures) return glDeleteTextures(GLsizei(n), names);
      if (c.id == CallId::glDeleteBuffers) return glDeleteBuffers(GLsizei(n), names);
      return glDeleteQueries(GLsizei(n), names);
    }
    case CallId::glPrioritizeTextures: {
      const int64_t n = n_of(0);
      const auto* names = static_cast<const GLuint*>(client_bytes(c, 1, uint64_t(n) * 4));
      const auto* prios = static_cast<const GLclampf*>(client_bytes(c, 2, uint64_t(n) * 4));
      if (names && prios) glPrioritizeTextures(GLsizei(n), names, prios);
      return;
    }
    case CallId::glReadPixels: {
      // (x, y, width, height, format, type) into a buffer of the reference's own.
      const int w = as_int(c, 2), h = as_int(c, 3);
      if (w <= 0 || h <= 0) return glReadPixels(as_int(c, 0), as_int(c, 1), w, h, as_enum(c, 4), as_enum(c, 5), nullptr);
      PixelUnpack pack;
      pack.alignment = gl::get_integer(GL_PACK_ALIGNMENT);
      pack.row_length = gl::get_integer(GL_PACK_ROW_LENGTH);
      pack.skip_pixels = gl::get_integer(GL_PACK_SKIP_PIXELS);
      pack.skip_rows = gl::get_integer(GL_PACK_SKIP_ROWS);
      const uint64_t need = unpacked_image_bytes(w, h, 1, as_enum(c, 4), as_enum(c, 5), pack);
      if (need == 0 || need > kMaxOutputBytes) return;  // GL_INVALID_ENUM, or more than the reference reads back
      read_back_.assign(need, 0);
      return glReadPixels(as_int(c, 0), as_int(c, 1), w, h, as_enum(c, 4), as_enum(c, 5), read_back_.data());
    }
    case CallId::glSelectBuffer: {
      const int64_t n = c.args[0].as_int();
      if (n < 0 || uint64_t(n) * 4 > kMaxOutputBytes) return glSelectBuffer(-1, nullptr);  // GL_INVALID_VALUE
      select_buffer_.assign(size_t(std::max<int64_t>(n, 1)), 0);
      return glSelectBuffer(GLsizei(n), select_buffer_.data());
    }
    case CallId::glFeedbackBuffer: {
      const int64_t n = c.args[0].as_int();
      if (n < 0 || uint64_t(n) * 4 > kMaxOutputBytes) return glFeedbackBuffer(-1, as_enum(c, 1), nullptr);
      feedback_buffer_.assign(size_t(std::max<int64_t>(n, 1)), 0.0f);
      return glFeedbackBuffer(GLsizei(n), as_enum(c, 1), feedback_buffer_.data());
    }
    case CallId::glTexImage1D: {
      // (target, level, internalformat, width, border, format, type, pixels)
      const int w = as_int(c, 3);
      const void* p = client_bytes(c, 7, image_bytes(c, 7, w, 1, 1, as_enum(c, 5), as_enum(c, 6)));
      return glTexImage1D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), w, as_int(c, 4), as_enum(c, 5), as_enum(c, 6), p);
    }
    case CallId::glTexImage3D: {
      // (target, level, internalformat, width, height, depth, border, format, type, pixels)
      const int w = as_int(c, 3), h = as_int(c, 4), d = as_int(c, 5);
      const void* p = client_bytes(c, 9, image_bytes(c, 9, w, h, d, as_enum(c, 7), as_enum(c, 8)));
      return glTexImage3D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), w, h, d, as_int(c, 6), as_enum(c, 7),
                          as_enum(c, 8), p);
    }
    case CallId::glTexSubImage1D: {
      // (target, level, xoffset, width, format, type, pixels)
      const int w = as_int(c, 3);
      const void* p = client_bytes(c, 6, image_bytes(c, 6, w, 1, 1, as_enum(c, 4), as_enum(c, 5)));
      if (!p) return;
      return glTexSubImage1D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), w, as_enum(c, 4), as_enum(c, 5), p);
    }
    case CallId::glTexSubImage2D: {
      // (target, level, xoffset, yoffset, width, height, format, type, pixels)
      const int w = as_int(c, 4), h = as_int(c, 5);
      const void* p = client_bytes(c, 8, image_bytes(c, 8, w, h, 1, as_enum(c, 6), as_enum(c, 7)));
      if (!p) return;
      return glTexSubImage2D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), as_int(c, 3), w, h, as_enum(c, 6),
                             as_enum(c, 7), p);
    }
    case CallId::glTexSubImage3D: {
      // (target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels)
      const int w = as_int(c, 5), h = as_int(c, 6), d = as_int(c, 7);
      const void* p = client_bytes(c, 10, image_bytes(c, 10, w, h, d, as_enum(c, 8), as_enum(c, 9)));
      if (!p) return;
      return glTexSubImage3D(as_enum(c, 0), as_int(c, 1), as_int(c, 2), as_int(c, 3), as_int(c, 4), w, h, d,
                             as_enum(c, 8), as_enum(c, 9), p);
    }
    case CallId::glCompressedTexImage1D: case CallId::glCompressedTexImage2D: case CallId::glCompressedTexImage3D:
    case CallId::glCompressedTexSubImage1D: case CallId::glCompressedTexSubImage2D:
    case CallId::glCompressedTexSubImage3D: {
      // imageSize is the argument before the data: GL reads exactly that many bytes.
      const size_t ref = c.argc - 1;
      const int64_t size = c.args[ref - 1].as_int();
      if (size < 0) return;  // GL_INVALID_VALUE before reading
      const void* p = client_bytes(c, ref, uint64_t(size));
      const GLsizei n = GLsizei(size);
      const auto i = [&](size_t k) { return as_int(c, k); };
      switch (c.id) {
        case CallId::glCompressedTexImage1D:
          return glCompressedTexImage1D(as_enum(c, 0), i(1), as_enum(c, 2), i(3), i(4), n, p);
        case CallId::glCompressedTexImage2D:
          return glCompressedTexImage2D(as_enum(c, 0), i(1), as_enum(c, 2), i(3), i(4), i(5), n, p);
        case CallId::glCompressedTexImage3D:
          return glCompressedTexImage3D(as_enum(c, 0), i(1), as_enum(c, 2), i(3), i(4), i(5), i(6), n, p);
        case CallId::glCompressedTexSubImage1D:
          if (p) glCompressedTexSubImage1D(as_enum(c, 0), i(1), i(2), i(3), as_enum(c, 4), n, p);
          return;
        case CallId::glCompressedTexSubImage2D:
          if (p) glCompressedTexSubImage2D(as_enum(c, 0), i(1), i(2), i(3), i(4), i(5), as_enum(c, 6), n, p);
          return;
        default:
          if (p) glCompressedTexSubImage3D(as_enum(c, 0), i(1), i(2), i(3), i(4), i(5), i(6), i(7), as_enum(c, 8), n, p);
          return;
      }
    }
    default:
      // Buffer objects, the 1.4 arrays and glMultiDrawArrays make later draws
      // read memory the reference does not track yet.
      if (c.argc > 0)
        for (size_t k = 0; k < c.argc; ++k)
          if (c.args[k].kind == trace::ArgKind::DataRef && !c.args[k].ref.is_null())
            throw ReplayError(fmt::format("{}: the reference does not replay this call with client memory yet",
                                          trace::call_info(c.id).name));
      return;  // null pointers: nothing GL could read
  }
}

}  // namespace gfx::ref
