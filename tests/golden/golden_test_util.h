// What the golden tests share: the conditions under which a comparison with
// llvmpipe means anything (an FMA CPU, the llvmpipe driver), and running one
// group of golden_cases.h on one reused reference renderer.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/cpu.h"
#include "golden_cases.h"
#include "golden_compare.h"

namespace gfx::golden::testing {

// Empty when the comparison can run, else why not.
inline std::string skip_reason(ref::ReferenceRenderer& renderer) {
  if (!cpu_has_fma())
    return "this CPU has no FMA: llvmpipe then rounds the viewport transform and attribute "
           "evaluation twice, which gfxsim's exact model does not follow (MESA_RULES.md)";
  renderer.execute(trace::make_call(trace::CallId::window, {1, 1}));
  if (renderer.gl_renderer().find("llvmpipe") == std::string::npos)
    return "GALLIUM_DRIVER selects '" + renderer.gl_renderer() + "', not llvmpipe";
  return {};
}

struct TraceOutcome {
  std::string label;
  SceneResult result;
};

// Renders every trace of the group both ways on one renderer.
inline std::vector<TraceOutcome> run_group(ref::ReferenceRenderer& renderer, const GoldenGroup& group) {
  std::vector<TraceOutcome> out;
  for (const GoldenTrace& t : group.traces) out.push_back({t.label, compare_scene(renderer, t.make(), t.label)});
  return out;
}

// Checks what every golden trace must satisfy whatever its tolerance: it
// drew something (a comparison of two black frames proves nothing) and
// gfxsim's front end met no GL error or unmodelled call.
inline void expect_meaningful(const TraceOutcome& o) {
  EXPECT_GT(o.result.diff.frames, 0u) << o.label;
  EXPECT_GT(o.result.stats.fragment.fragments_shaded, 0u) << o.label << ": nothing drawn";
  for (const auto& d : o.result.diagnostics) ADD_FAILURE() << o.label << ": " << d;
}

inline SceneDiff total_of(const std::vector<TraceOutcome>& outcomes) {
  SceneDiff t;
  for (const auto& o : outcomes) t.add(o.result.diff);
  return t;
}

// The group's figures as test properties (in the XML report) and on stdout.
inline void record_figures(const std::string& group, const SceneDiff& t) {
  ::testing::Test::RecordProperty("frames", std::to_string(t.frames));
  ::testing::Test::RecordProperty("pixels", std::to_string(t.pixels));
  ::testing::Test::RecordProperty("differing_pixels", std::to_string(t.differing_pixels));
  ::testing::Test::RecordProperty("max_abs_diff", std::to_string(t.max_abs_diff));
  ::testing::Test::RecordProperty("min_psnr_db", std::to_string(t.min_psnr_db));
  std::printf("[ figures  ] %s: %s\n", group.c_str(), t.describe().c_str());
}

}  // namespace gfx::golden::testing
