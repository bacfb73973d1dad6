#include "trace_stats.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace gfx::trace {
namespace {

constexpr uint32_t kGlCompile = 0x1300;
constexpr uint32_t kGlCompileAndExecute = 0x1301;
constexpr uint32_t kLastMode = 9;  // GL_POLYGON

enum class Role : uint8_t { Other, Vertex, Rect };

const std::array<Role, kCallCount>& roles() {
  static const auto table = [] {
    std::array<Role, kCallCount> t{};
    for (size_t k = 0; k < kCallCount; ++k) {
      const std::string_view n = call_info(static_cast<CallId>(k)).name;
      if (n.size() > 8 && n.substr(0, 8) == "glVertex" && n[8] >= '2' && n[8] <= '4')
        t[k] = Role::Vertex;
      else if (n.substr(0, 6) == "glRect")
        t[k] = Role::Rect;
    }
    return t;
  }();
  return table;
}

uint64_t sat_add(uint64_t a, uint64_t b) {
  return a > std::numeric_limits<uint64_t>::max() - b ? std::numeric_limits<uint64_t>::max() : a + b;
}
uint64_t sat_mul(uint64_t a, uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > std::numeric_limits<uint64_t>::max() / b ? std::numeric_limits<uint64_t>::max() : a * b;
}

enum class Unit { Points, Lines, Triangles };
Unit unit_of_row(size_t row) {
  if (row == 0) return Unit::Points;
  if (row >= 1 && row <= 3) return Unit::Lines;
  return Unit::Triangles;
}

// Bytes per list name of a glCallLists `type`, or 0 for a type GL rejects.
size_t list_name_size(uint32_t type) {
  switch (type) {
    case 0x1400: case 0x1401: return 1;                   // GL_BYTE, GL_UNSIGNED_BYTE
    case 0x1402: case 0x1403: case 0x1407: return 2;      // GL_SHORT, GL_UNSIGNED_SHORT, GL_2_BYTES
    case 0x1408: return 3;                                // GL_3_BYTES
    case 0x1404: case 0x1405: case 0x1406: case 0x1409: return 4;  // GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_4_BYTES
  }
  return 0;
}

uint32_t list_name_at(uint32_t type, const uint8_t* p) {
  switch (type) {
    case 0x1400: return static_cast<uint32_t>(static_cast<int8_t>(p[0]));
    case 0x1401: return p[0];
    case 0x1402: { int16_t v; std::memcpy(&v, p, 2); return static_cast<uint32_t>(v); }
    case 0x1403: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case 0x1404: { int32_t v; std::memcpy(&v, p, 4); return static_cast<uint32_t>(v); }
    case 0x1405: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case 0x1406: {
      float v;
      std::memcpy(&v, p, 4);
      return std::isfinite(v) && v >= 0 && v < 4294967296.0f ? static_cast<uint32_t>(v) : 0;
    }
    // GL_n_BYTES: the bytes of the name, most significant first.
    case 0x1407: return (uint32_t{p[0]} << 8) | p[1];
    case 0x1408: return (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
    default: return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
  }
}

}  // namespace

uint64_t assembled_primitives(uint32_t mode, uint64_t n) {
  switch (mode) {
    case 0: return n;                                // GL_POINTS
    case 1: return n / 2;                            // GL_LINES
    case 2: return n >= 2 ? n : 0;                   // GL_LINE_LOOP
    case 3: return n >= 2 ? n - 1 : 0;               // GL_LINE_STRIP
    case 4: return n / 3;                            // GL_TRIANGLES
    case 5: case 6: case 9: return n >= 3 ? n - 2 : 0;  // strip, fan, polygon
    case 7: return n / 4 * 2;                        // GL_QUADS: 2 triangles each
    case 8: return n >= 4 ? (n / 2 - 1) * 2 : 0;     // GL_QUAD_STRIP
  }
  return 0;
}

std::string_view tally_row_name(size_t row) {
  static constexpr std::string_view names[] = {
      "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
      "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON", "glRect"};
  return row < std::size(names) ? names[row] : "?";
}

std::string_view tally_row_unit(size_t row) {
  switch (unit_of_row(row)) {
    case Unit::Points: return "points";
    case Unit::Lines: return "lines";
    default: return "triangles";
  }
}

uint64_t PrimitiveTally::triangles() const {
  uint64_t n = 0;
  for (size_t r = 0; r < kRows; ++r)
    if (unit_of_row(r) == Unit::Triangles) n = sat_add(n, rows[r].primitives);
  return n;
}
uint64_t PrimitiveTally::lines() const {
  uint64_t n = 0;
  for (size_t r = 0; r < kRows; ++r)
    if (unit_of_row(r) == Unit::Lines) n = sat_add(n, rows[r].primitives);
  return n;
}
uint64_t PrimitiveTally::points() const { return rows[0].primitives; }
uint64_t PrimitiveTally::vertices() const {
  uint64_t n = 0;
  for (const auto& r : rows) n = sat_add(n, r.vertices);
  return n;
}
bool PrimitiveTally::empty() const {
  for (const auto& r : rows)
    if (r.batches || r.vertices || r.primitives) return false;
  return true;
}

void PrimitiveTally::add_batch(uint32_t mode, uint64_t vertices) {
  Row& r = rows[mode];
  r.batches = sat_add(r.batches, 1);
  r.vertices = sat_add(r.vertices, vertices);
  r.primitives = sat_add(r.primitives, assembled_primitives(mode, vertices));
}

void PrimitiveTally::add_rect() {
  Row& r = rows[kRectRow];
  r.batches = sat_add(r.batches, 1);
  r.vertices = sat_add(r.vertices, 4);
  r.primitives = sat_add(r.primitives, 2);
}

void PrimitiveTally::add(const PrimitiveTally& other, uint64_t times) {
  for (size_t k = 0; k < kRows; ++k) {
    rows[k].batches = sat_add(rows[k].batches, sat_mul(other.rows[k].batches, times));
    rows[k].vertices = sat_add(rows[k].vertices, sat_mul(other.rows[k].vertices, times));
    rows[k].primitives = sat_add(rows[k].primitives, sat_mul(other.rows[k].primitives, times));
  }
}

void TraceStats::add(const Call& c) {
  ++calls_;
  ++by_id_[static_cast<size_t>(c.id)];
  switch (c.id) {
    case CallId::present: ++frames_; return;
    case CallId::window:
      if (!window_) window_ = std::make_pair(c.args[0].i, c.args[1].i);
      return;
    case CallId::data: on_data(c); return;
    case CallId::unmodelled: {
      ++unmodelled_calls_;
      const std::string_view name(reinterpret_cast<const char*>(c.data.data()), c.data.size());
      const auto it = unmodelled_.find(name);
      if (it != unmodelled_.end()) ++it->second;
      else unmodelled_.emplace(std::string(name), 1);
      return;
    }
    case CallId::glBegin: on_begin(c); return;
    case CallId::glEnd: on_end(); return;
    case CallId::glArrayElement:
      if (in_begin_) ++begin_vertices_;
      return;
    case CallId::glDrawArrays: on_draw(c.args[0].as_enum(), c.args[2].i); return;
    case CallId::glDrawElements: on_draw(c.args[0].as_enum(), c.args[1].i); return;
    case CallId::glDrawRangeElements: on_draw(c.args[0].as_enum(), c.args[3].i); return;
    case CallId::glNewList: on_new_list(c); return;
    case CallId::glEndList:
      if (!compiling_) {
        ++invalid_;
        return;
      }
      lists_[*compiling_] = std::move(pending_);
      pending_ = DisplayList{};
      compiling_.reset();
      expanded_memo_.clear();
      return;
    case CallId::glCallList: on_call_list(static_cast<uint32_t>(c.args[0].u)); return;
    case CallId::glCallLists: on_call_lists(c); return;
    case CallId::glDeleteLists: on_delete_lists(static_cast<uint32_t>(c.args[0].u), c.args[1].i); return;
    case CallId::glListBase: list_base_ = static_cast<uint32_t>(c.args[0].u); return;
    default: break;
  }
  const Role role = roles()[static_cast<size_t>(c.id)];
  if (role == Role::Vertex && in_begin_) ++begin_vertices_;
  if (role == Role::Rect) {
    if (in_begin_) ++invalid_;
    else emit([](PrimitiveTally& t) { t.add_rect(); });
  }
}

template <typename Add>
void TraceStats::emit(Add&& add) {
  if (compiling_) add(pending_.own);
  if (!compiling_ || compile_and_execute_) add(drawn_);
}

void TraceStats::on_begin(const Call& c) {
  const uint32_t mode = c.args[0].as_enum();
  if (in_begin_ || mode > kLastMode) {
    ++invalid_;
    return;
  }
  in_begin_ = true;
  begin_mode_ = mode;
  begin_vertices_ = 0;
}

void TraceStats::on_end() {
  if (!in_begin_) {
    ++invalid_;
    return;
  }
  in_begin_ = false;
  emit([&](PrimitiveTally& t) { t.add_batch(begin_mode_, begin_vertices_); });
}

void TraceStats::on_draw(uint32_t mode, int64_t count) {
  if (in_begin_ || mode > kLastMode || count < 0) {
    ++invalid_;
    return;
  }
  emit([&](PrimitiveTally& t) { t.add_batch(mode, static_cast<uint64_t>(count)); });
}

void TraceStats::on_new_list(const Call& c) {
  const auto name = static_cast<uint32_t>(c.args[0].u);
  const uint32_t mode = c.args[1].as_enum();
  if (compiling_ || in_begin_ || name == 0 || (mode != kGlCompile && mode != kGlCompileAndExecute)) {
    ++invalid_;
    return;
  }
  // GL replaces the old list only at glEndList, so build the new one apart.
  compiling_ = name;
  compile_and_execute_ = mode == kGlCompileAndExecute;
  pending_ = DisplayList{};
  ++lists_compiled_;
}

void TraceStats::on_call_list(uint32_t name) {
  if (compiling_) {
    ++pending_.calls[name];
    if (!compile_and_execute_) return;
  }
  ++list_executions_;
  drawn_.add(expanded(name, kMaxListNesting));
}

const PrimitiveTally& TraceStats::expanded(uint32_t name, int depth) {
  const auto key = std::make_pair(name, depth);
  if (const auto it = expanded_memo_.find(key); it != expanded_memo_.end()) return it->second;
  PrimitiveTally t;
  if (const auto list = lists_.find(name); list != lists_.end()) {
    t = list->second.own;
    if (depth > 1)
      for (const auto& [callee, times] : list->second.calls) t.add(expanded(callee, depth - 1), times);
  }
  return expanded_memo_.emplace(key, t).first->second;
}

void TraceStats::on_call_lists(const Call& c) {
  const int64_t n = c.args[0].i;
  const uint32_t type = c.args[1].as_enum();
  const DataRef ref = c.args[2].ref;
  const size_t size = list_name_size(type);
  if (n < 0 || size == 0) {
    ++invalid_;
    return;
  }
  if (n == 0) return;
  const auto block = blocks_.find(ref.id);
  if (block == blocks_.end() ||
      static_cast<uint64_t>(ref.offset) + static_cast<uint64_t>(n) * size > block->second.bytes.size()) {
    ++unresolved_call_lists_;
    return;
  }
  const uint8_t* p = block->second.bytes.data() + ref.offset;
  for (int64_t k = 0; k < n; ++k, p += size) on_call_list(list_base_ + list_name_at(type, p));
}

void TraceStats::on_delete_lists(uint32_t first, int64_t range) {
  if (range < 0) {
    ++invalid_;
    return;
  }
  const uint64_t last = static_cast<uint64_t>(first) + static_cast<uint64_t>(range);
  auto it = lists_.lower_bound(first);
  while (it != lists_.end() && it->first < last) it = lists_.erase(it);
  expanded_memo_.clear();
}

void TraceStats::on_data(const Call& c) {
  ++data_blocks_;
  data_bytes_ += c.data.size();
  if (c.data.size() <= kRetainedBlockBytes)
    blocks_[c.data_id] = Block{c.data_type, c.data};
  else
    blocks_.erase(c.data_id);
}

std::vector<std::pair<std::string_view, uint64_t>> TraceStats::calls_by_count() const {
  std::vector<std::pair<std::string_view, uint64_t>> v;
  for (size_t k = 0; k < kCallCount; ++k)
    if (by_id_[k] > 0) v.emplace_back(call_info(static_cast<CallId>(k)).name, by_id_[k]);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  return v;
}

std::vector<std::pair<std::string, uint64_t>> TraceStats::unmodelled_by_count() const {
  std::vector<std::pair<std::string, uint64_t>> v(unmodelled_.begin(), unmodelled_.end());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return v;
}

}  // namespace gfx::trace
