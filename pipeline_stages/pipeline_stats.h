// Names, units and descriptions of the functional pipeline's counters, in
// one place, so reports, per-frame deltas and the timing model all agree.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "functional_pipeline.h"

namespace gfx {

struct StatInfo {
  uint64_t value;
  const char* unit;
  const char* description;
};

// "group.name" -> value with unit and description, in a stable order.
using StatTable = std::map<std::string, StatInfo>;

StatTable stat_table(const PipelineStats& s);
// a - b, field by field (for per-frame deltas).
StatTable stat_delta(const StatTable& a, const StatTable& b);

}  // namespace gfx
