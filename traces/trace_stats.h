// What a trace contains, counted call by call as a reader streams it: calls
// by name, frames (`present`), primitives after assembly (triangles, lines,
// points) and vertices per primitive mode, data blocks, unmodelled calls.
// Used by `gfxsim trace info`; plain C++ so other tools can extend it (e.g.
// screen-space triangle sizes once vertices are transformed).
//
// Counts follow GL's rules of assembly (a strip of n vertices makes n-2
// triangles, a quad 2 triangles, a rect 2 triangles). Display lists:
// calls between glNewList and glEndList are compiled into the list's tally
// and drawn only when glCallList executes it (GL_COMPILE_AND_EXECUTE does
// both); nested calls expand up to GL's nesting limit of 64. Simplified:
// glCallLists resolves its names when compiled, and only from data blocks
// of at most kRetainedBlockBytes (others count as unresolved); calls that GL
// would reject (glBegin inside glBegin, a bad mode, a negative count) are
// counted as invalid and draw nothing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string_view>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "call.h"

namespace gfx::trace {

struct PrimitiveTally {
  // One row per GL primitive mode (index = the mode's value, GL_POINTS 0 ..
  // GL_POLYGON 9) and one for glRect* (kRectRow).
  static constexpr size_t kRectRow = 10;
  static constexpr size_t kRows = 11;
  struct Row {
    uint64_t batches = 0;     // glBegin/glEnd pairs, draw calls, rects
    uint64_t vertices = 0;    // vertices sent
    uint64_t primitives = 0;  // points, lines or triangles after assembly
  };
  std::array<Row, kRows> rows{};

  uint64_t triangles() const;
  uint64_t lines() const;
  uint64_t points() const;
  uint64_t vertices() const;
  bool empty() const;

  // Adds `vertices` of primitive `mode` as one batch.
  void add_batch(uint32_t mode, uint64_t vertices);
  void add_rect();
  // Adds `times` copies of `other`; saturates rather than wraps.
  void add(const PrimitiveTally& other, uint64_t times = 1);
};

// The primitives that `n` vertices of `mode` assemble into.
uint64_t assembled_primitives(uint32_t mode, uint64_t n);
// "GL_TRIANGLES", ..., "glRect" for the rect row.
std::string_view tally_row_name(size_t row);
// "triangles", "lines" or "points".
std::string_view tally_row_unit(size_t row);

class TraceStats {
 public:
  static constexpr size_t kRetainedBlockBytes = 64 * 1024;
  static constexpr int kMaxListNesting = 64;

  void add(const Call& call);

  uint64_t calls() const { return calls_; }
  uint64_t calls_of(CallId id) const { return by_id_[static_cast<size_t>(id)]; }
  // Call names with their counts, most frequent first (ties by name).
  std::vector<std::pair<std::string_view, uint64_t>> calls_by_count() const;
  uint64_t frames() const { return frames_; }
  const PrimitiveTally& drawn() const { return drawn_; }
  uint64_t data_blocks() const { return data_blocks_; }
  uint64_t data_bytes() const { return data_bytes_; }
  // Unmodelled call names with their counts, most frequent first.
  std::vector<std::pair<std::string, uint64_t>> unmodelled_by_count() const;
  uint64_t unmodelled_calls() const { return unmodelled_calls_; }
  std::optional<std::pair<int64_t, int64_t>> first_window() const { return window_; }
  uint64_t lists_compiled() const { return lists_compiled_; }
  uint64_t list_executions() const { return list_executions_; }
  uint64_t unresolved_call_lists() const { return unresolved_call_lists_; }
  uint64_t invalid_calls() const { return invalid_; }

 private:
  struct DisplayList {
    PrimitiveTally own;
    std::map<uint32_t, uint64_t> calls;  // list name -> times called
  };

  void on_begin(const Call& c);
  void on_end();
  void on_draw(uint32_t mode, int64_t count);
  void on_new_list(const Call& c);
  void on_call_list(uint32_t name);
  void on_call_lists(const Call& c);
  void on_delete_lists(uint32_t first, int64_t range);
  void on_data(const Call& c);
  // Routes a tally to the list being compiled and/or to what is drawn.
  template <typename Add>
  void emit(Add&& add);
  const PrimitiveTally& expanded(uint32_t name, int depth);

  uint64_t calls_ = 0;
  std::array<uint64_t, kCallCount> by_id_{};
  uint64_t frames_ = 0;
  PrimitiveTally drawn_;
  uint64_t data_blocks_ = 0, data_bytes_ = 0;
  std::map<std::string, uint64_t, std::less<>> unmodelled_;
  uint64_t unmodelled_calls_ = 0;
  std::optional<std::pair<int64_t, int64_t>> window_;
  uint64_t invalid_ = 0;

  bool in_begin_ = false;
  uint32_t begin_mode_ = 0;
  uint64_t begin_vertices_ = 0;

  std::map<uint32_t, DisplayList> lists_;
  DisplayList pending_;  // the list being compiled; installed at glEndList
  std::optional<uint32_t> compiling_;
  bool compile_and_execute_ = false;
  uint32_t list_base_ = 0;
  std::map<std::pair<uint32_t, int>, PrimitiveTally> expanded_memo_;
  uint64_t lists_compiled_ = 0, list_executions_ = 0, unresolved_call_lists_ = 0;

  struct Block {
    ElemType type;
    std::vector<uint8_t> bytes;
  };
  std::map<uint32_t, Block> blocks_;
};

}  // namespace gfx::trace
