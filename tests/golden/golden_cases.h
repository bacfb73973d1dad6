// The golden comparisons, as data: groups of generated traces, each group
// with the tolerance class the issue sets for it. The golden tests assert on
// these groups and gfx_golden_table prints their figures, so the README
// table and the tests measure exactly the same traces.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "call.h"

namespace gfx::golden {

enum class Tolerance {
  Exact,  // unlit, aliased primitives: zero differing pixels
  Lit,    // lit, smooth-shaded, depth-tested: max diff 2, PSNR >= 45 dB
};

struct GoldenTrace {
  std::string label;  // "random seed 3 320x240 count 1234"
  std::function<std::vector<trace::Call>()> make;
};

struct GoldenGroup {
  std::string name;  // "random_320x240"
  std::string what;  // one line for the table
  Tolerance tolerance;
  std::vector<GoldenTrace> traces;
  // Non-empty: gfxsim does not meet the claim yet and its test is
  // DISABLED_; says in a few words what differs.
  std::string pending = {};
};

std::vector<GoldenGroup> golden_groups();
// Throws std::out_of_range for an unknown name.
GoldenGroup golden_group(std::string_view name);

}  // namespace gfx::golden
