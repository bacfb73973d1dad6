#include "replay_timing.h"

#include <algorithm>
#include <chrono>

namespace gfx::ref {

ReplayTiming time_replay(const std::vector<trace::Call>& calls, const TraceSource& source) {
  using Clock = std::chrono::steady_clock;
  ReferenceRenderer renderer(source);
  ReplayTiming t;
  auto last = Clock::now();
  for (const auto& call : calls) {
    if (!renderer.execute(call, /*borrow_data=*/true)) continue;
    const auto now = Clock::now();
    t.frame_ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  }
  t.gl_renderer = renderer.gl_renderer();
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace gfx::ref
