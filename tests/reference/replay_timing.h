// Timing of the reference: a trace held in memory replayed on fresh
// OSMesa/llvmpipe contexts, each frame timed from the previous present to
// the glFinish of its own, for benchmarks that compare gfxsim's speed with
// llvmpipe's. llvmpipe reads LP_NUM_THREADS when OSMesa creates its screen,
// at the first context of the process: set it before the first replay.
#pragma once

#include <string>
#include <vector>

#include "call.h"
#include "reference_renderer.h"

namespace gfx::ref {

struct ReplayTiming {
  std::vector<double> frame_ms;  // one entry per present, in trace order
  std::string gl_renderer;
};

// One replay on a new context (its creation is not timed). The first frame
// includes llvmpipe's shader compilation for that context. Throws
// trace::TraceError for a bad call. `calls` must outlive the call: data
// blocks are borrowed, not copied.
ReplayTiming time_replay(const std::vector<trace::Call>& calls, const TraceSource& source);

// Median of `values` (empty: 0).
double median(std::vector<double> values);

}  // namespace gfx::ref
