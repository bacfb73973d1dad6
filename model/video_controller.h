// The video controller: scans the front buffer out to the display, line by
// line, through a line FIFO that it fills with bus reads (master "video").
//
// Fidelity note: display timings as a CRT/VGA controller has them. A line
// is `htotal = width + h_front_porch + h_sync + h_back_porch` pixel clocks,
// active pixels first; a refresh is `vtotal = height + v_front_porch +
// v_sync + v_back_porch` lines, active lines first, so vertical blanking
// starts right after the last active line. The pixel clock is refresh_hz *
// htotal * vtotal, rounded to a whole picosecond period. The FIFO holds
// display.fifo_bytes; the controller reads display.fetch_bytes at a time, as
// soon as there is room (the FIFO drains at the pixel rate during active
// pixels), one read outstanding. A read whose data arrives after its first
// pixel was due is an underrun, counted with that pixel's (x, y); the
// display then shows what memory holds when the data arrives. Each fetch
// copies the bytes the front buffer holds at that moment, so a swap during
// a refresh (vsync off) shows up as tearing.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/timing.h"
#include "frame_buffer.h"

namespace gfx {

struct VideoTimings {
  int width = 0, height = 0;
  int htotal = 0, vtotal = 0;
  uint64_t pixel_ps = 0;  // pixel clock period
  uint64_t line_ps() const { return pixel_ps * static_cast<uint64_t>(htotal); }
  uint64_t refresh_ps() const { return line_ps() * static_cast<uint64_t>(vtotal); }
  double refresh_hz() const { return 1e12 / static_cast<double>(refresh_ps()); }
  double pixel_clock_hz() const { return 1e12 / static_cast<double>(pixel_ps); }
  // Start of the active part of line y of refresh r.
  uint64_t line_start_ps(uint64_t refresh, int y) const { return refresh * refresh_ps() + y * line_ps(); }
  // Vertical blanking of refresh r starts after its last active line.
  uint64_t vblank_ps(uint64_t refresh) const { return line_start_ps(refresh, height); }
  static VideoTimings make(int width, int height, const DisplayParams& p);
};

struct Underrun {
  uint64_t refresh;
  int x, y;
  sc_time late;  // how late the data came
};

struct ScanLine {
  uint64_t refresh;
  int y;
  uint64_t sent_ps;     // start of the line's active pixels
  int64_t fifo_bytes;   // FIFO level then
  uint32_t underruns;   // underruns in the line
};

struct VideoStats {
  uint64_t refreshes = 0, lines = 0, bytes = 0, reads = 0;
  uint64_t underruns = 0;
  std::vector<Underrun> underrun_positions;  // the first 1000
};

class VideoController : public TimedUnit {
 public:
  SC_HAS_PROCESS(VideoController);
  VideoController(sc_core::sc_module_name name, const DisplayParams& p, BusPort& bus, FrameBuffer& fb,
                  sc_time quantum);

  // A refresh has been scanned: its image (top row first) and the frames it
  // showed any line of.
  std::function<void(uint64_t refresh, const std::vector<uint8_t>& rgba, const std::vector<uint64_t>& frames)>
      on_refresh;
  // Stop after the refresh in progress when this returns true.
  std::function<bool()> done;
  bool keep_scanlines = false;

  const VideoTimings& timings() const { return timings_; }
  const VideoStats& stats() const { return stats_; }
  const std::vector<ScanLine>& scanlines() const { return scanlines_; }

 private:
  void scan();
  void refresh(uint64_t r);

  DisplayParams p_;
  BusPort& bus_;
  int master_;
  FrameBuffer& fb_;
  VideoTimings timings_;
  std::vector<uint8_t> image_;
  VideoStats stats_;
  std::vector<ScanLine> scanlines_;
  uint64_t next_refresh_ps_ = 0;  // start of the next refresh
};

}  // namespace gfx
