// The reference renderer: the OSMesa context and frame buffer, the call
// dispatch, and the calls that read client memory for textures.
#include "reference_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <fmt/format.h>

#include "gl_dispatch.h"
#include "gl_query.h"

namespace gfx::ref {

using trace::Call;
using trace::CallId;
using namespace gl;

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

void ReferenceRenderer::run_renderer_call(const Call& c) {
  switch (c.id) {
    case CallId::glEnableClientState: glEnableClientState(as_enum(c, 0)); sync_arrays(nullptr); return;
    case CallId::glDisableClientState: glDisableClientState(as_enum(c, 0)); sync_arrays(nullptr); return;
    case CallId::glEnable: case CallId::glDisable: enable(c); return;
    case CallId::glVertexPointer: set_pointer(c, ArrayKind::Vertex); return;
    case CallId::glNormalPointer: set_pointer(c, ArrayKind::Normal); return;
    case CallId::glColorPointer: set_pointer(c, ArrayKind::Color); return;
    case CallId::glTexCoordPointer: set_pointer(c, ArrayKind::TexCoord); return;
    case CallId::glInterleavedArrays: interleaved_arrays(c); return;
    case CallId::glDrawArrays: draw_arrays(c); return;
    case CallId::glDrawElements: draw_elements(c, false); return;
    case CallId::glDrawRangeElements: draw_elements(c, true); return;
    case CallId::glArrayElement: array_element(c); return;
    case CallId::glCallList: call_list(c); return;
    case CallId::glCallLists: call_lists(c); return;
    case CallId::glListBase: list_base(c); return;
    case CallId::glGenLists: gen_lists(c); return;
    case CallId::glDeleteLists: delete_lists(c); return;
    case CallId::glNewList: new_list(c); return;
    case CallId::glEndList: end_list(); return;
    case CallId::glTexImage2D: tex_image_2d(c); return;
    case CallId::glBitmap: case CallId::glDrawPixels: case CallId::glReadPixels: case CallId::glPixelMapfv:
    case CallId::glPixelMapuiv: case CallId::glPixelMapusv: case CallId::glPolygonStipple: case CallId::glMap1f:
    case CallId::glMap1d: case CallId::glMap2f: case CallId::glMap2d: case CallId::glSelectBuffer:
    case CallId::glFeedbackBuffer: case CallId::glSecondaryColorPointer: case CallId::glFogCoordPointer:
    case CallId::glEdgeFlagPointer: case CallId::glMultiDrawArrays: case CallId::glBufferData:
    case CallId::glBufferSubData: case CallId::glDeleteBuffers: case CallId::glDeleteQueries:
    case CallId::glDeleteTextures: case CallId::glPrioritizeTextures: case CallId::glTexImage1D:
    case CallId::glTexImage3D: case CallId::glTexSubImage1D: case CallId::glTexSubImage2D:
    case CallId::glTexSubImage3D: case CallId::glCompressedTexImage1D: case CallId::glCompressedTexImage2D:
    case CallId::glCompressedTexImage3D: case CallId::glCompressedTexSubImage1D:
    case CallId::glCompressedTexSubImage2D: case CallId::glCompressedTexSubImage3D:
      client_memory_call(c);
      return;
    default:
      throw ReplayError(fmt::format("{}: the reference has no handler for this call",
                                    trace::call_info(c.id).name));
  }
}

void ReferenceRenderer::tex_image_2d(const Call& c) {
  // (target, level, internalformat, width, height, border, format, type, pixels)
  const int w = as_int(c, 3), h = as_int(c, 4);
  const GLenum format = as_enum(c, 6), type = as_enum(c, 7);
  const Resolved at = blocks_.resolve(c.args[8].ref);
  if (at.ptr && w > 0 && h > 0) {
    const size_t need = image_bytes(c, 8, w, h, 1, format, type);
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
