// The independent reference: a trace executed call by call on a real GL,
// Mesa's OSMesa with the llvmpipe driver, to compare gfxsim's frames with.
//
// Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL) - RGBA8
// colour, 24-bit depth, no stencil or accumulation buffer, GL's default
// state untouched (the renderer itself never changes GL state: only the
// trace's calls do). `window W H` binds a zero-filled W x H RGBA8 buffer with
// OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H); a later `window` of
// another size binds a new buffer to the same context, so GL state carries
// over and, as GL does for a resized window, the viewport and scissor box
// keep the size of the first window until the trace sets them. `present`
// calls glFinish, after which frame() holds the image.
// GALLIUM_DRIVER is set to llvmpipe unless the environment already names a
// driver; LP_NUM_THREADS is left to the caller.
//
// Robustness: GL itself is trusted with bad values (it raises a GL error and
// ignores the call), but calls that would make GL read outside client
// memory, crash Mesa 22.3 (found by fuzzing) or run for minutes are refused
// with a TraceError instead of being passed on: see client_memory.h,
// reference_arrays.cpp, reference_lists.cpp and the limits below.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "call.h"
#include "client_memory.h"
#include "list_graph.h"
#include "image.h"
#include "trace_io.h"

struct osmesa_context;

namespace gfx::ref {

// Where the calls come from, for error messages.
struct TraceSource {
  std::string path;  // empty: calls built in memory
  trace::TraceFormat format = trace::TraceFormat::Text;
};

class ReferenceRenderer {
 public:
  // The largest window side (OSMesa's OSMESA_MAX_WIDTH / _HEIGHT).
  static constexpr int kMaxWindowSide = 16384;
  // Limits on calls that would make Mesa run for minutes or take gigabytes
  // (measured on Mesa 22.3: glGenLists(2e8) 10 GB, glDeleteLists(1, 2e9)
  // 19 s, a 2e9-vertex glDrawArrays without arrays over 2 minutes).
  static constexpr uint64_t kMaxListExecutions = uint64_t(1) << 22;  // per top-level call
  static constexpr int64_t kMaxGenLists = int64_t(1) << 16;
  static constexpr int64_t kMaxDeleteRange = int64_t(1) << 24;
  static constexpr int64_t kMaxArraylessVertices = int64_t(1) << 24;

  // Throws std::runtime_error when OSMesa cannot create a context.
  explicit ReferenceRenderer(TraceSource source = {});
  ~ReferenceRenderer();
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  // Executes one call; true when it was a `present`. Throws
  // trace::TraceError, located at the call's line or offset, for a call
  // that the trace format forbids or that would read outside client memory.
  // `borrow_data`: a `data` call's bytes are referenced, not copied (the
  // call must then outlive this renderer).
  bool execute(const trace::Call& call, bool borrow_data = false);

  // The colour buffer as of the last glFinish, top scanline first.
  Image frame() const;
  uint64_t frames_presented() const { return frames_; }
  bool has_window() const { return width_ > 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  // GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)";
  // empty before the first window.
  std::string gl_renderer() const;

 private:
  void make_current();
  void on_window(const trace::Call& c);
  void run_renderer_call(const trace::Call& c);
  // Client arrays (reference_arrays.cpp).
  void enable(const trace::Call& c);
  void set_pointer(const trace::Call& c, ArrayKind kind);
  void interleaved_arrays(const trace::Call& c);
  void draw_arrays(const trace::Call& c);
  void array_element(const trace::Call& c);
  void sync_arrays(const Resolved* candidate);
  void check_enabled_arrays(int64_t first, int64_t last) const;
  void draw_elements(const trace::Call& c, bool ranged);
  // Display lists (reference_lists.cpp).
  void track_list_compile(const trace::Call& c);
  void list_base(const trace::Call& c);
  void gen_lists(const trace::Call& c);
  void delete_lists(const trace::Call& c);
  void call_list(const trace::Call& c);
  void call_lists(const trace::Call& c);
  void check_list_budget(const char* call, const std::vector<uint32_t>& names, std::optional<uint32_t> add);
  bool list_calls_execute() const;
  void new_list(const trace::Call& c);
  void end_list();
  void tex_image_2d(const trace::Call& c);
  // Pixel rectangles, maps, texture images, name lists, output buffers
  // (reference_client_calls.cpp).
  void client_memory_call(const trace::Call& c);
  const void* client_bytes(const trace::Call& c, size_t k, uint64_t need) const;
  uint64_t image_bytes(const trace::Call& c, size_t ref, int w, int h, int d, uint32_t format, uint32_t type) const;
  [[noreturn]] void fail(const trace::Call& c, const std::string& what) const;

  TraceSource source_;
  osmesa_context* context_ = nullptr;
  std::vector<uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  uint64_t frames_ = 0;
  BlockStore blocks_;
  std::array<ClientArray, kArrayKinds> arrays_{};
  bool other_array_enabled_ = false;  // edge flag, index, fog or secondary colour
  bool lists_may_change_arrays_ = false;
  // Display list being compiled (GL_LIST_INDEX != 0): whether it has
  // called lists, lists that did not exist, and held a glBegin - a mix Mesa
  // 22.3 crashes on (see track_list_compile).
  bool compiling_list_ = false;
  uint32_t compiling_name_ = 0;
  uint32_t compiling_mode_ = 0;  // GL_COMPILE or GL_COMPILE_AND_EXECUTE
  ListGraph::Body compiling_body_;
  ListGraph list_graph_;
  std::optional<uint32_t> list_base_ = 0;  // nullopt once a list may have set it
  bool list_calls_any_ = false;
  bool list_calls_missing_ = false;
  bool list_had_begin_ = false;
  std::string gl_renderer_;
  // Output buffers GL writes into: glReadPixels, glSelectBuffer, glFeedbackBuffer.
  std::vector<uint8_t> read_back_;
  std::vector<uint32_t> select_buffer_;
  std::vector<float> feedback_buffer_;
};

}  // namespace gfx::ref
