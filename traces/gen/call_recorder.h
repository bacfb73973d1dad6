// A TraceWriter that keeps the calls in memory: for tests, and for callers
// that want a generated scene as a call list rather than a file.
#pragma once

#include <vector>

#include "trace_io.h"

namespace gfx::gen {

class CallRecorder : public trace::TraceWriter {
 public:
  void write(const trace::Call& call) override { calls.push_back(call); }
  void finish() override {}
  std::vector<trace::Call> calls;
};

}  // namespace gfx::gen
