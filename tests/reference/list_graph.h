// Which display lists call which, to bound the work one glCallList starts.
//
// GL bounds the depth of nested list calls (Mesa: 64, MAX_LIST_NESTING) but
// not their breadth: a list that calls itself twice executes 2^64 lists, a
// hang. The reference computes, before executing a call, an upper bound of
// the list executions it starts and refuses it beyond a budget. The bound is
// exact for glCallList; names a glCallLists inside a list adds to the list
// base at execution time count as calls to every list once any list sets the
// base itself (glListBase compiled into a list), as the base is then unknown.
// Plain C++: no GL call.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace gfx::ref {

class ListGraph {
 public:
  static constexpr int kMaxNesting = 64;  // Mesa's MAX_LIST_NESTING

  struct Body {
    std::vector<uint32_t> calls;          // glCallList names
    std::vector<uint32_t> relative_calls; // glCallLists names (list base added when run)
    bool sets_base = false;               // holds a glListBase
  };

  // glEndList of `list`: its new contents (an empty body for glGenLists).
  void define(uint32_t list, Body body);
  // glGenLists: names that exist from now on, empty unless defined later.
  void reserve(uint32_t first, uint32_t count);
  // glDeleteLists(first, count).
  void erase(uint32_t first, uint64_t count);
  bool exists(uint32_t list) const { return lists_.count(list) != 0; }
  size_t size() const { return lists_.size(); }
  bool any_sets_base() const { return base_setters_ > 0; }

  // Upper bound of the list executions that calling `names` at nesting
  // depth 1 starts: each name plus `add`, or, with no `add` (an unknown
  // base), any list. `base` is the list base the glCallLists inside lists
  // will see (nullopt: unknown). Saturates at kSaturated.
  static constexpr uint64_t kSaturated = uint64_t(1) << 62;
  uint64_t executions(const std::vector<uint32_t>& names, std::optional<uint32_t> add,
                      std::optional<uint32_t> base) const;

 private:
  // depth1_[i]: executions list i (in map order) starts when run at depth 1;
  // rebuilt when the graph or the base changes.
  void rebuild(std::optional<uint32_t> base) const;

  std::map<uint32_t, Body> lists_;
  size_t base_setters_ = 0;
  mutable bool cache_valid_ = false;
  mutable std::optional<uint32_t> cache_base_;
  mutable std::map<uint32_t, size_t> index_;
  mutable std::vector<uint64_t> depth1_;
  mutable uint64_t all_depth1_ = 0;
};

}  // namespace gfx::ref
