#include "video_controller.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gfx {

VideoTimings VideoTimings::make(int width, int height, const DisplayParams& p) {
  VideoTimings t;
  t.width = width;
  t.height = height;
  t.htotal = width + static_cast<int>(p.h_front_porch + p.h_sync + p.h_back_porch);
  t.vtotal = height + static_cast<int>(p.v_front_porch + p.v_sync + p.v_back_porch);
  const double pixel_hz = p.refresh_hz * t.htotal * t.vtotal;
  t.pixel_ps = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1e12 / pixel_hz)));
  return t;
}

VideoController::VideoController(sc_core::sc_module_name name, const DisplayParams& p, BusPort& bus, FrameBuffer& fb,
                                 sc_time quantum)
    : TimedUnit(name, Clock(1e9), quantum), p_(p), bus_(bus), master_(bus.master("video")), fb_(fb) {
  SC_THREAD(scan);
}

void VideoController::scan() {
  // Nothing to show before the first window.
  while (!fb_.layout().valid()) sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
  // The display starts in vertical blanking, so the FIFO can fill before
  // the first active line.
  const uint64_t t0 = to_ps(sc_core::sc_time_stamp());
  {
    const FrameLayout& L = fb_.layout();
    const VideoTimings first = VideoTimings::make(L.width, L.height, p_);
    next_refresh_ps_ = t0 + first.refresh_ps() - first.vblank_ps(0);
  }
  idle_until(ps(t0));
  for (uint64_t r = 0;; ++r) {
    const FrameLayout& L = fb_.layout();
    timings_ = VideoTimings::make(L.width, L.height, p_);
    refresh(r);
    next_refresh_ps_ += timings_.refresh_ps();
    if (done && done()) {
      sc_core::sc_stop();
      return;
    }
  }
}

void VideoController::refresh(uint64_t r) {
  // A copy: the CPU may re-map the frame buffer (a window that changes size)
  // while this refresh waits for the bus. The refresh keeps the geometry it
  // started with; what it would read after a re-map is shown black.
  const FrameLayout L = fb_.layout();
  const VideoTimings& T = timings_;
  const uint64_t refresh_start = next_refresh_ps_;
  const uint64_t line_bytes = static_cast<uint64_t>(L.width) * 4;
  const uint64_t fetch = std::max<uint64_t>(4, std::min<uint64_t>(line_bytes, static_cast<uint64_t>(p_.fetch_bytes) / 4 * 4));
  const uint64_t fifo_chunks = std::max<uint64_t>(1, static_cast<uint64_t>(p_.fifo_bytes) / fetch);
  image_.resize(line_bytes * static_cast<uint64_t>(L.height));
  std::vector<uint64_t> frames;
  struct Chunk {
    uint64_t due, drained, arrived, bytes;
  };
  std::vector<Chunk> chunks;
  chunks.reserve(static_cast<size_t>(L.height) * ((line_bytes + fetch - 1) / fetch));
  std::vector<uint32_t> line_underruns(static_cast<size_t>(L.height), 0);
  // The FIFO may fill during the blanking before the refresh.
  const uint64_t prefetch_from = refresh_start - (T.refresh_ps() - T.vblank_ps(0));
  for (int y = 0; y < L.height; ++y) {
    const uint64_t line_start = refresh_start + static_cast<uint64_t>(y) * T.line_ps();
    for (uint64_t off = 0; off < line_bytes; off += fetch) {
      const uint64_t bytes = std::min(fetch, line_bytes - off);
      Chunk c;
      c.bytes = bytes;
      c.due = line_start + (off / 4) * T.pixel_ps;
      c.drained = c.due + (bytes / 4) * T.pixel_ps;
      const size_t k = chunks.size();
      const uint64_t room = k >= fifo_chunks ? chunks[k - fifo_chunks].drained : prefetch_from;
      idle_until(ps(std::max(room, to_ps(local_time()))));
      const MemAccess a{L.front_addr() + static_cast<uint64_t>(y) * L.pitch + off, static_cast<uint32_t>(bytes), 1, 0};
      const sc_time arrived = bus_.read(master_, a, local_time());
      stall_until(arrived);
      c.arrived = to_ps(arrived);
      ++stats_.reads;
      stats_.bytes += bytes;
      if (c.arrived > c.due) {
        ++stats_.underruns;
        ++line_underruns[static_cast<size_t>(y)];
        if (stats_.underrun_positions.size() < 1000)
          stats_.underrun_positions.push_back({r, static_cast<int>(off / 4), y, ps(c.arrived - c.due)});
      }
      // What the front buffer holds now is what reaches the display.
      const FrameLayout& now = fb_.layout();
      uint8_t* dst = image_.data() + static_cast<uint64_t>(y) * line_bytes + off;
      if (now.generation == L.generation) {
        std::memcpy(dst, now.front_data() + static_cast<uint64_t>(y) * now.pitch + off, bytes);
        const uint64_t f = now.frame_in[1 - now.back];
        if (f != UINT64_MAX && std::find(frames.begin(), frames.end(), f) == frames.end()) frames.push_back(f);
      } else {
        std::memset(dst, 0, bytes);
      }
      chunks.push_back(c);
    }
    ++stats_.lines;
  }
  if (keep_scanlines) {
    size_t arrived = 0, drained = 0;
    std::vector<uint64_t> by_arrival(chunks.size());
    for (size_t i = 0; i < chunks.size(); ++i) by_arrival[i] = chunks[i].arrived;
    std::sort(by_arrival.begin(), by_arrival.end());
    int64_t level = 0;
    for (int y = 0; y < L.height; ++y) {
      const uint64_t t = refresh_start + static_cast<uint64_t>(y) * T.line_ps();
      while (arrived < by_arrival.size() && by_arrival[arrived] <= t) level += static_cast<int64_t>(chunks[arrived++].bytes);
      while (drained < chunks.size() && chunks[drained].drained <= t) level -= static_cast<int64_t>(chunks[drained++].bytes);
      scanlines_.push_back({r, y, t, std::max<int64_t>(0, level), line_underruns[static_cast<size_t>(y)]});
    }
  }
  // Vertical blanking: the frame buffer may swap now.
  idle_until(ps(refresh_start + T.vblank_ps(0)));
  const sc_time now = sc_core::sc_time_stamp();
  if (local_time() > now) sc_core::wait(local_time() - now);
  fb_.vblank(sc_core::sc_time_stamp());
  ++stats_.refreshes;
  fb_.refreshed(frames);
  if (on_refresh) on_refresh(r, image_, frames);
}

}  // namespace gfx
