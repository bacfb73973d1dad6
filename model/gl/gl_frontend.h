// The GL front end: the driver the CPU runs. It executes a trace's calls with
// OpenGL 1.x semantics (state machine, matrix stacks, immediate mode,
// client arrays, display lists, glPushAttrib) and hands the hardware a stream
// of commands: resize, clear, draw, present (common/commands.h).
//
// Fidelity note: GL errors are handled as GL does (the call is ignored) and
// reported through Diagnostics; calls and enables that change the image but
// are not modelled (textures, fog, stipple, smooth points/lines/polygons,
// polygon offset, stencil) are reported as unmodelled. What a real GL
// cannot define either (a data reference to a missing block or past its
// end, drawing before the first `window`) is a trace error: TraceError.
// Immediate-mode vertices are batched into a vertex buffer per glBegin/
// glEnd, as Mesa's vbo module does; draws compiled into a display list
// keep their dereferenced vertex data, as GL requires.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "call.h"
#include "common/commands.h"
#include "common/render_state.h"
#include "common/vertex.h"
#include "diagnostics.h"
#include "trace_io.h"
#include "vertex/vertex_fetch.h"

namespace gfx {

struct FrontEndStats {
  uint64_t calls = 0;
  uint64_t draws = 0;
  uint64_t immediate_vertices = 0;
  uint64_t array_vertices = 0;
  uint64_t list_calls = 0;      // glCallList executions (nested included)
  uint64_t data_bytes = 0;      // bytes of data blocks received
  uint64_t state_snapshots = 0; // distinct render states handed to the hardware
};

class GlFrontEnd {
 public:
  GlFrontEnd(PipelineSink& sink, Diagnostics& diag, std::string trace_path, trace::TraceFormat format);
  ~GlFrontEnd();

  // Executes one call. Throws trace::TraceError for what no GL can define.
  void execute(const trace::Call& call);

  const FrontEndStats& stats() const { return stats_; }
  uint64_t frames() const { return frames_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // "FILE:LINE" (text) or "FILE: offset N" (binary) of a call.
  std::string where(const trace::Call& call) const;

  static constexpr int kMaxModelviewDepth = 32;
  static constexpr int kMaxProjectionDepth = 32;
  static constexpr int kMaxTextureDepth = 10;
  static constexpr int kMaxAttribDepth = 16;
  static constexpr int kMaxListNesting = 64;

 private:
  struct Block;
  struct ArrayPointer;
  struct ListItem;
  struct AttribFrame;

  // Dispatch by kind of call.
  void dispatch(const trace::Call& c);
  bool compile(const trace::Call& c);  // true if the call was only compiled
  void vertex_attribute(const trace::Call& c, const std::string_view name);
  void matrix_call(const trace::Call& c);
  void state_call(const trace::Call& c);
  void lighting_call(const trace::Call& c);
  void enable(const trace::Call& c, GLenum cap, bool on);
  void client_state(const trace::Call& c, GLenum array, bool on);
  void pointer_call(const trace::Call& c);
  void interleaved_arrays(const trace::Call& c);
  void draw_arrays(const trace::Call& c, GLenum mode, int64_t first, int64_t count);
  void draw_elements(const trace::Call& c, GLenum mode, int64_t count, GLenum type,
                     const trace::DataRef& ref, bool ranged, uint32_t start, uint32_t end);
  void array_element(const trace::Call& c, int64_t index);
  void begin(const trace::Call& c, GLenum mode);
  void end(const trace::Call& c);
  void emit_vertex(const Vec4& position);
  void rect(const trace::Call& c);
  void clear(const trace::Call& c);
  void window(const trace::Call& c);
  void present(const trace::Call& c);
  void data_block(const trace::Call& c);
  void new_list(const trace::Call& c);
  void end_list(const trace::Call& c);
  void call_list(const trace::Call& c, uint32_t list);
  void call_lists(const trace::Call& c);
  void push_attrib(const trace::Call& c);
  void pop_attrib(const trace::Call& c);

  // Sends a draw of `vertices` (immediate or captured by a display list).
  // Feature groups, one file each (gl_call_groups.cpp says which call goes
  // where). The *_enable functions take the glEnable/glDisable
  // capabilities of their group and return false for any other.
  void fragment_state_call(const trace::Call& c);  // gl_fragment_state.cpp
  bool fragment_state_enable(const trace::Call& c, GLenum cap, bool on);
  void raster_state_call(const trace::Call& c);    // gl_raster_state.cpp
  bool raster_state_enable(const trace::Call& c, GLenum cap, bool on);
  void pixel_call(const trace::Call& c);           // gl_pixels.cpp
  void eval_call(const trace::Call& c);            // gl_eval.cpp
  bool eval_enable(const trace::Call& c, GLenum cap, bool on);
  void vertex_data_call(const trace::Call& c);     // gl_buffers.cpp
  void texture_call(const trace::Call& c);         // gl_texture.cpp
  bool texture_enable(const trace::Call& c, GLenum cap, bool on);

  void draw_vertices(const trace::Call& c, GLenum mode, const std::vector<InputVertex>& vertices);
  void submit(const trace::Call& c, DrawCommand& d);
  void require_window(const trace::Call& c) const;
  std::shared_ptr<const RenderState> snapshot();
  Mat4& current_matrix();
  void matrix_changed();
  void track_color_material();
  ArrayBindings bindings(const trace::Call& c, uint32_t max_index, bool need_position = true);
  std::vector<InputVertex> fetch_range(const trace::Call& c, const uint32_t* indices, uint32_t count,
                                       uint32_t first, uint32_t max_index);
  // The data block `ref` names, which must hold `bytes` from its offset
  // (what: "indices", "pointer", ...); a missing or short one is a
  // trace error.
  std::shared_ptr<const Block> block_at(const trace::Call& c, const trace::DataRef& ref, uint64_t bytes,
                                        const char* what) const;
  // Reads `count` indices of `type` at `ref` into `out`, with their range.
  void read_indices(const trace::Call& c, int64_t count, GLenum type, const trace::DataRef& ref,
                    std::vector<uint32_t>& out, uint32_t& lo, uint32_t& hi) const;
  void gl_error(const trace::Call& c, const char* error, const std::string& detail = {});
  void unmodelled(const trace::Call& c, const std::string& what);
  [[noreturn]] void fail(const trace::Call& c, const std::string& message) const;

  PipelineSink& sink_;
  Diagnostics& diag_;
  std::string path_;
  trace::TraceFormat format_;

  RenderState state_;
  bool dirty_ = true;
  std::shared_ptr<const RenderState> snapshot_;
  GLenum matrix_mode_ = GL_MODELVIEW;
  std::vector<Mat4> modelview_stack_, projection_stack_, texture_stack_;

  InputVertex current_;
  bool in_begin_ = false;
  GLenum begin_mode_ = GL_POINTS;
  std::vector<InputVertex> immediate_;
  Vec4 clear_color_{0, 0, 0, 0};
  double clear_depth_ = 1.0;

  std::unordered_map<uint32_t, std::shared_ptr<const Block>> blocks_;
  std::unique_ptr<ArrayPointer> arrays_[4];  // vertex, normal, color, texcoord

  std::unordered_map<uint32_t, std::shared_ptr<std::vector<ListItem>>> lists_;
  uint32_t compiling_list_ = 0;
  GLenum compile_mode_ = GL_COMPILE;
  std::shared_ptr<std::vector<ListItem>> compiling_;
  int list_depth_ = 0;
  uint32_t list_base_ = 0;

  std::vector<AttribFrame> attrib_stack_;

  int width_ = 0, height_ = 0;
  uint64_t frames_ = 0;
  FrontEndStats stats_;
  std::vector<uint32_t> index_scratch_;
};

}  // namespace gfx
