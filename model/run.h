// One replay of a trace: reads it, runs the GL front end and the pipeline,
// writes a PNG per presented frame and collects what the report needs.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config.h"
#include "diagnostics.h"
#include "gl_frontend.h"
#include "image.h"
#include "pipeline_stats.h"
#include "trace_io.h"
#include "video_controller.h"

namespace gfx {

struct RunOptions {
  std::string trace_path;
  std::string out_dir;
  std::string timeline_path;  // --timeline: Chrome trace-event JSON
  std::string scanout_dir;    // --scanout: every refresh and the scanline log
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

// What the timed model adds to a run.
struct UnitTiming {
  std::string name;
  double clock_mhz = 0;
  double busy_cycles = 0, stall_cycles = 0, blocked_cycles = 0, idle_cycles = 0;
  double utilization = 0;  // busy / total
  uint64_t items = 0;
};

struct MasterTiming {
  std::string name;
  uint64_t bytes = 0, requests = 0;
  double wait_cycles = 0, busy_cycles = 0;  // bus clock
};

struct BusTiming {
  std::string name, memory;
  double clock_mhz = 0;
  double busy_cycles = 0, utilization = 0;
  double bytes_per_cycle = 0, peak_bytes_per_cycle = 0;
  uint64_t bytes = 0;
  std::vector<MasterTiming> masters;
  uint64_t row_hits = 0, row_misses = 0;
};

struct FrameTiming {
  uint64_t index = 0;
  double cycles = 0;         // GPU cycles from the previous frame's end to this one's
  double render_cycles = 0;  // GPU cycles from the previous swap (when the frame could start) to its end
  double rendered_at_us = 0; // in memory (the ROP's flush)
  double swapped_at_us = 0;  // on the front buffer
  double shown_at_us = -1;   // end of the first refresh that showed it; -1: never shown (replaced before scan-out, vsync off)
  std::string bottleneck;    // the unit busy or waiting for memory the longest during the frame
  std::map<std::string, double> busy;   // per unit, cycles of its clock, during the frame
  std::map<std::string, double> stall;  // per unit: waiting for memory or the display
};

struct TimingResult {
  double gpu_clock_mhz = 0;
  double total_cycles = 0;  // GPU cycles until the last frame was shown (or the pipeline drained)
  double simulated_us = 0;
  std::vector<UnitTiming> units;
  std::vector<BusTiming> buses;
  std::vector<FrameTiming> frames;
  struct Fifo {
    std::string name;
    uint64_t depth = 0, items = 0, full_stalls = 0;
    double mean_occupancy = 0;
  };
  std::vector<Fifo> fifos;
  struct Cache {
    std::string name;
    uint64_t hits = 0, misses = 0, writebacks = 0;
  };
  std::vector<Cache> caches;
  struct Video {
    int width = 0, height = 0, htotal = 0, vtotal = 0;
    double pixel_clock_mhz = 0, refresh_hz = 0;
    uint64_t refreshes = 0, lines = 0, bytes = 0, underruns = 0;
    std::vector<Underrun> underrun_positions;
  } video;
  struct VertexCache {
    uint64_t hits = 0, misses = 0;
  } vertex_cache;
  uint64_t swaps = 0;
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
  std::optional<TimingResult> timing;
};

// An image of `height` rows of `width` RGBA8 pixels, `pitch` bytes apart,
// top row first (a colour buffer or a scanned-out refresh).
Image image_of_rows(int width, int height, const uint8_t* rows, size_t pitch);

// Throws trace::TraceError when the trace cannot be opened at all; a trace
// error later is returned in RunResult::error after the frames before it.
// Passes what the reader inferred (e.g. a window) to the diagnostics, once each.
inline void report_inferred(const trace::TraceReader& reader, Diagnostics& diag) {
  for (const trace::TraceReader::Note& n : reader.notes()) diag.inferred(n.what, n.where);
}

RunResult run_functional(const RunOptions& options, Config& config, Diagnostics& diag);
// The SystemC model: cycles, bandwidth, contention and scan-out. Frames are
// what the video controller showed. One per process (SystemC elaborates once).
RunResult run_timed(const RunOptions& options, Config& config, Diagnostics& diag);

}  // namespace gfx
