// One replay of a trace: reads it, runs the GL front end and the pipeline,
// writes a PNG per presented frame and collects what the report needs.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "config.h"
#include "diagnostics.h"
#include "gl_frontend.h"
#include "pipeline_stats.h"
#include "trace_io.h"

namespace gfx {

struct RunOptions {
  std::string trace_path;
  std::string out_dir;
  uint64_t first_frame = 0;
  uint64_t last_frame = std::numeric_limits<uint64_t>::max();
  bool quiet = false;
  bool write_frames = true;
};

struct FrameRecord {
  uint64_t index = 0;
  std::string file;  // relative to the output folder; empty if not written
  StatTable stats;   // counters of this frame alone
};

struct RunResult {
  std::string trace_path;
  trace::TraceFormat format = trace::TraceFormat::Text;
  uint64_t trace_bytes = 0;
  int width = 0, height = 0;
  std::vector<FrameRecord> frames;
  StatTable total;
  FrontEndStats front_end;
  std::string error;  // a trace error that stopped the run (frames before it are kept)
};

// Throws trace::TraceError when the trace cannot be opened at all; a trace
// error later is returned in RunResult::error after the frames before it.
RunResult run_functional(const RunOptions& options, Config& config, Diagnostics& diag);

}  // namespace gfx
