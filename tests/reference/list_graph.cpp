#include "list_graph.h"

#include <algorithm>

namespace gfx::ref {
namespace {

uint64_t add_sat(uint64_t a, uint64_t b) { return std::min(ListGraph::kSaturated, a + b); }
uint64_t mul_sat(uint64_t a, uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > ListGraph::kSaturated / b ? ListGraph::kSaturated : a * b;
}

}  // namespace

void ListGraph::define(uint32_t list, Body body) {
  erase(list, 1);
  base_setters_ += body.sets_base;
  lists_[list] = std::move(body);
  cache_valid_ = false;
}

void ListGraph::reserve(uint32_t first, uint32_t count) {
  for (uint64_t k = 0; k < count; ++k) lists_.try_emplace(uint32_t(first + k));
  cache_valid_ = false;
}

void ListGraph::erase(uint32_t first, uint64_t count) {
  if (count == 0) return;
  const uint64_t last = uint64_t(first) + count - 1;  // may pass 2^32: GL's names stop there
  for (auto it = lists_.lower_bound(first); it != lists_.end() && it->first <= last;) {
    base_setters_ -= it->second.sets_base;
    it = lists_.erase(it);
  }
  cache_valid_ = false;
}

// Executions at depth d: 1 (the list itself) plus those of its callees at
// d + 1; nothing runs beyond kMaxNesting. Computed for all lists, deepest
// level first: O(kMaxNesting * (lists + calls)).
void ListGraph::rebuild(std::optional<uint32_t> base) const {
  index_.clear();
  std::vector<const Body*> bodies;
  for (const auto& [name, body] : lists_) {
    index_[name] = bodies.size();
    bodies.push_back(&body);
  }
  const bool base_known = base.has_value() && !any_sets_base();
  std::vector<std::vector<size_t>> callees(bodies.size());
  std::vector<uint64_t> wildcard_calls(bodies.size(), 0);
  for (size_t i = 0; i < bodies.size(); ++i) {
    const auto add_callee = [&](uint32_t name) {
      if (auto it = index_.find(name); it != index_.end()) callees[i].push_back(it->second);
    };
    for (uint32_t n : bodies[i]->calls) add_callee(n);
    if (base_known)
      for (uint32_t n : bodies[i]->relative_calls) add_callee(uint32_t(n + *base));
    else
      wildcard_calls[i] = bodies[i]->relative_calls.size();
  }
  std::vector<uint64_t> next(bodies.size(), 0), cur(bodies.size());
  uint64_t next_sum = 0;
  for (int depth = kMaxNesting; depth >= 1; --depth) {
    uint64_t sum = 0;
    for (size_t i = 0; i < bodies.size(); ++i) {
      uint64_t n = add_sat(1, mul_sat(wildcard_calls[i], next_sum));
      for (size_t c : callees[i]) n = add_sat(n, next[c]);
      cur[i] = n;
      sum = add_sat(sum, n);
    }
    std::swap(cur, next);
    next_sum = sum;
  }
  depth1_ = std::move(next);
  all_depth1_ = next_sum;
  cache_base_ = base;
  cache_valid_ = true;
}

uint64_t ListGraph::executions(const std::vector<uint32_t>& names, std::optional<uint32_t> add,
                               std::optional<uint32_t> base) const {
  if (!cache_valid_ || cache_base_ != base) rebuild(base);
  uint64_t total = 0;
  for (uint32_t n : names) {
    if (!add) {
      total = add_sat(total, all_depth1_);
      continue;
    }
    if (auto it = index_.find(uint32_t(n + *add)); it != index_.end()) total = add_sat(total, depth1_[it->second]);
  }
  return total;
}

}  // namespace gfx::ref
