// The bound of list executions: exact on chains and recursion to GL's
// nesting limit, saturating on branching recursion, wildcards for an
// unknown list base.
#include <gtest/gtest.h>

#include "list_graph.h"

namespace {

using gfx::ref::ListGraph;

ListGraph::Body calls(std::vector<uint32_t> names, std::vector<uint32_t> relative = {}, bool sets_base = false) {
  return {std::move(names), std::move(relative), sets_base};
}

TEST(ListGraph, CountsExistingListsOnly) {
  ListGraph g;
  g.reserve(1, 3);
  EXPECT_EQ(g.executions({1}, 0u, 0u), 1u);
  EXPECT_EQ(g.executions({1, 2, 9}, 0u, 0u), 2u);
  g.erase(2, 5);
  EXPECT_FALSE(g.exists(2));
  EXPECT_TRUE(g.exists(1));
  EXPECT_EQ(g.executions({2}, 0u, 0u), 0u);
}

TEST(ListGraph, ChainsAndRecursionToTheNestingLimit) {
  ListGraph g;
  g.define(1, calls({2, 2}));
  g.define(2, calls({3}));
  g.define(3, {});
  EXPECT_EQ(g.executions({1}, 0u, 0u), 1u + 2 * 2);
  // A list calling itself runs at depths 1..64.
  g.define(4, calls({4}));
  EXPECT_EQ(g.executions({4}, 0u, 0u), uint64_t(ListGraph::kMaxNesting));
  // Calling itself twice: 2^64 - 1, saturated.
  g.define(5, calls({5, 5}));
  EXPECT_EQ(g.executions({5}, 0u, 0u), ListGraph::kSaturated);
  // Redefining replaces the calls.
  g.define(5, {});
  EXPECT_EQ(g.executions({5}, 0u, 0u), 1u);
}

TEST(ListGraph, RelativeNamesUseTheBase) {
  ListGraph g;
  g.define(10, {});
  g.define(11, calls({10}));
  g.define(1, calls({}, {1, 0}));  // glCallLists of names 1 and 0
  EXPECT_EQ(g.executions({1}, 0u, 10u), 1u + 2 + 1);  // lists 11 (-> 10) and 10
  EXPECT_EQ(g.executions({1}, 10u, 10u), 2u);          // top-level names 1 and 0 plus base 10
  // An unknown base: each relative name may run any list (lists 1, 10, 11
  // here, 1 recursing through its own wildcard): bounded by saturation.
  EXPECT_GE(g.executions({1}, 0u, std::nullopt), 1u + 2 * 4);
  // A list that sets the base makes every base unknown.
  g.define(20, calls({}, {}, true));
  EXPECT_TRUE(g.any_sets_base());
  EXPECT_GT(g.executions({1}, 0u, 10u), 4u);
  g.erase(20, 1);
  EXPECT_FALSE(g.any_sets_base());
  EXPECT_EQ(g.executions({1}, 0u, 10u), 4u);
}

TEST(ListGraph, EraseHandlesRangesPastTheLastName) {
  ListGraph g;
  g.reserve(0xFFFFFFF0u, 16);
  EXPECT_EQ(g.size(), 16u);
  g.erase(0xFFFFFFF8u, uint64_t(1) << 31);
  EXPECT_EQ(g.size(), 8u);
}

}  // namespace
