// The timing formulas of the timed model at their boundaries, one module or
// a bus alone (each TEST runs in its own process: SystemC elaborates once):
// - VideoTimings::make: a line is htotal = active + porches + sync pixel
//   clocks, a refresh vtotal lines, vertical blanking at line `height`;
// - Clock: cycles <-> time exact for integral periods;
// - TimedFifo: the (D+1)-th put into a FIFO of depth D enters exactly at the
//   first pop's time; a consumer starts an item at max(own time, ready);
// - Memory::transfer: row hits cost bytes / bytes_per_cycle, each row miss
//   adds row_miss_cycles exactly, strided accesses in one bank miss per row;
// - SystemBus: a read's completion is max(bus cycles, memory time) + CAS
//   latency; fixed priority, round robin and weighted grant orders; a posted
//   write is accepted late only when the write buffer is full.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/timing.h"
#include "memory.h"
#include "system_bus.h"
#include "video_controller.h"

namespace gfx {
namespace {

using sc_core::SC_NS;
using sc_core::SC_PS;

// A timed unit whose thread runs `body`.
class Actor : public TimedUnit {
 public:
  SC_HAS_PROCESS(Actor);
  Actor(sc_core::sc_module_name name, std::function<void(Actor&)> body, Clock clock = Clock(500e6))
      : TimedUnit(name, clock, sc_time(1000, SC_NS)), body_(std::move(body)) {
    SC_THREAD(run);
  }

 private:
  void run() { body_(*this); }
  std::function<void(Actor&)> body_;
};

// ---- VideoTimings ----

DisplayParams display(int hfp, int hs, int hbp, int vfp, int vs, int vbp, double hz) {
  DisplayParams p;
  p.h_front_porch = hfp;
  p.h_sync = hs;
  p.h_back_porch = hbp;
  p.v_front_porch = vfp;
  p.v_sync = vs;
  p.v_back_porch = vbp;
  p.refresh_hz = hz;
  return p;
}

TEST(VideoTimings, LineIsActivePlusPorchesPlusSyncPixelClocks) {
  // Every porch different, so that a horizontal/vertical mix-up shows.
  const VideoTimings t = VideoTimings::make(10, 7, display(1, 2, 3, 4, 5, 6, 60));
  EXPECT_EQ(t.htotal, 10 + 1 + 2 + 3);
  EXPECT_EQ(t.vtotal, 7 + 4 + 5 + 6);
  EXPECT_EQ(t.line_ps(), t.pixel_ps * 16);
  EXPECT_EQ(t.refresh_ps(), t.line_ps() * 22);
  for (uint64_t r : {0u, 1u, 7u})
    for (int y = 0; y < 7; ++y) {
      EXPECT_EQ(t.line_start_ps(r, y + 1) - t.line_start_ps(r, y), 16 * t.pixel_ps) << "refresh " << r << " line " << y;
    }
  // Vertical blanking starts right after the last active line (height, not
  // height - 1), and the next refresh vtotal lines after the first.
  EXPECT_EQ(t.vblank_ps(0), t.line_start_ps(0, 6) + t.line_ps());
  EXPECT_EQ(t.vblank_ps(0), 7 * t.line_ps());
  EXPECT_EQ(t.vblank_ps(3), 3 * t.refresh_ps() + 7 * t.line_ps());
  EXPECT_EQ(t.line_start_ps(1, 0), t.refresh_ps());
  EXPECT_EQ(t.line_start_ps(0, 7 + 4 + 5 + 6), t.line_start_ps(1, 0));
}

TEST(VideoTimings, VgaPixelClockAndRefresh) {
  // 640x480 at 60 Hz with the default (VGA) porches: 800 x 525, 25.2 MHz.
  const VideoTimings t = VideoTimings::make(640, 480, DisplayParams{});
  EXPECT_EQ(t.htotal, 800);
  EXPECT_EQ(t.vtotal, 525);
  EXPECT_EQ(t.pixel_ps, static_cast<uint64_t>(std::llround(1e12 / (60.0 * 800 * 525))));
  EXPECT_NEAR(t.pixel_clock_hz(), 25.2e6, 25.2e6 * 1e-4);  // the period is rounded to 39683 ps
  EXPECT_NEAR(t.refresh_hz(), 60, 60 * 1e-4);
  EXPECT_EQ(t.refresh_ps(), 525 * 800 * t.pixel_ps);
}

TEST(VideoTimings, ZeroPorchesLeaveOnlyTheActiveArea) {
  const VideoTimings t = VideoTimings::make(64, 48, display(0, 0, 0, 0, 0, 0, 100));
  EXPECT_EQ(t.htotal, 64);
  EXPECT_EQ(t.vtotal, 48);
  EXPECT_EQ(t.vblank_ps(0), t.refresh_ps());  // no blanking: the next refresh starts at once
  // An integral pixel period: 1e12 / (100 * 64 * 48) = 3255208.33 -> 3255208 ps.
  EXPECT_EQ(t.pixel_ps, 3255208u);
}

// ---- Clock ----

TEST(Clock, CyclesAndTimeAreExactForIntegralPeriods) {
  EXPECT_EQ(sc_time(1, SC_PS), ps(1)) << "the model assumes a 1 ps time resolution";
  const Clock gpu(500e6), mem(800e6);
  EXPECT_EQ(gpu.period_ps(), 2000u);
  EXPECT_EQ(mem.period_ps(), 1250u);
  EXPECT_EQ(gpu.cycles(3), ps(6000));
  EXPECT_EQ(gpu.cycles(0.5), ps(1000));
  EXPECT_EQ(mem.cycles(2.5), ps(3125));
  EXPECT_EQ(gpu.cycles(0), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(gpu.cycles(-4), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(gpu.to_cycles(ps(6000)), 3.0);
  EXPECT_EQ(mem.to_cycles(ps(3125)), 2.5);
  // Large counts stay exact: 1e9 cycles at 2000 ps.
  EXPECT_EQ(gpu.cycles(1e9), ps(2'000'000'000'000ull));
  EXPECT_EQ(gpu.to_cycles(ps(2'000'000'000'000ull)), 1e9);
  for (double n : {1.0, 7.0, 12345.0, 1e6 + 1}) EXPECT_EQ(gpu.to_cycles(gpu.cycles(n)), n) << n;
}

TEST(Clock, PeriodIsRoundedToWholePicoseconds) {
  EXPECT_EQ(Clock(3e9).period_ps(), 333u);  // 333.33 ps
  EXPECT_EQ(Clock(1.5e12).period_ps(), 1u);  // never zero
  EXPECT_EQ(Clock(3e12).period_ps(), 1u);
}

// ---- TimedFifo ----

TEST(TimedFifo, PutBeyondDepthWaitsExactlyUntilTheFirstPop) {
  constexpr size_t kDepth = 2;
  TimedFifo<int> fifo("f", kDepth);
  std::vector<sc_time> put_done;
  sc_time blocked;
  std::vector<sc_time> started;
  Actor producer("producer", [&](Actor& a) {
    for (int i = 0; i < 4; ++i) {
      fifo.put(a, i);
      put_done.push_back(a.local_time());
    }
    blocked = a.times().blocked;
  });
  Actor consumer("consumer", [&](Actor& a) {
    a.work(100);  // 200 ns before it takes anything
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(fifo.get(a), i);
      started.push_back(a.local_time());
      a.work(10);
    }
  });
  sc_core::sc_start();
  ASSERT_EQ(put_done.size(), 4u);
  ASSERT_EQ(started.size(), 4u);
  // The first D puts find room at once.
  EXPECT_EQ(put_done[0], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(put_done[1], sc_core::SC_ZERO_TIME);
  // The consumer starts at its own time (200 ns) when items were ready earlier.
  EXPECT_EQ(started[0], sc_time(200, SC_NS));
  EXPECT_EQ(started[1], sc_time(220, SC_NS));
  // Put D+1 enters when pop 1 freed its slot, not a cycle earlier; put D+2 at pop 2.
  EXPECT_EQ(put_done[2], started[0]);
  EXPECT_EQ(put_done[3], started[1]);
  EXPECT_EQ(blocked, started[1]) << "the producer's blocked time is its wait for room";
  EXPECT_EQ(started[2], sc_time(240, SC_NS));
  EXPECT_EQ(fifo.stats().items, 4u);
}

TEST(TimedFifo, ConsumerStartsAnItemWhenItIsReady) {
  TimedFifo<int> fifo("f", 4);
  std::vector<sc_time> started;
  sc_time consumer_busy;
  Actor producer("producer", [&](Actor& a) {
    for (int i = 0; i < 3; ++i) {
      a.work(50);  // ready at 100, 200, 300 ns
      fifo.put(a, i);
      a.sync_if_needed();
    }
  });
  Actor consumer("consumer", [&](Actor& a) {
    for (int i = 0; i < 3; ++i) {
      fifo.get(a);
      started.push_back(a.local_time());
      a.work(10);
    }
    consumer_busy = a.times().busy;
  });
  sc_core::sc_start();
  ASSERT_EQ(started.size(), 3u);
  EXPECT_EQ(started[0], sc_time(100, SC_NS));
  EXPECT_EQ(started[1], sc_time(200, SC_NS));
  EXPECT_EQ(started[2], sc_time(300, SC_NS));
  EXPECT_EQ(consumer_busy, sc_time(60, SC_NS));
  EXPECT_EQ(fifo.stats().full_stalls, 0u);
  EXPECT_EQ(fifo.stats().residence, sc_core::SC_ZERO_TIME) << "each item was taken the moment it was ready";
}

TEST(TimedFifo, DepthOneAlternatesProducerAndConsumer) {
  TimedFifo<int> fifo("f", 1);
  std::vector<sc_time> put_done, started;
  Actor producer("producer", [&](Actor& a) {
    for (int i = 0; i < 3; ++i) {
      fifo.put(a, i);
      put_done.push_back(a.local_time());
    }
  });
  Actor consumer("consumer", [&](Actor& a) {
    for (int i = 0; i < 3; ++i) {
      fifo.get(a);
      started.push_back(a.local_time());
      a.work(25);  // 50 ns per item
    }
  });
  sc_core::sc_start();
  ASSERT_EQ(put_done.size(), 3u);
  EXPECT_EQ(put_done[0], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(put_done[1], started[0]);
  EXPECT_EQ(put_done[2], started[1]);
  EXPECT_EQ(started[1], sc_time(50, SC_NS));
  EXPECT_EQ(started[2], sc_time(100, SC_NS));
}

// ---- Memory ----

MemoryParams memory_params(int64_t bytes_per_cycle = 8, int64_t row_miss = 28) {
  MemoryParams p;
  p.clock_mhz = 800;  // 1250 ps
  p.bytes_per_cycle = bytes_per_cycle;
  p.row_bytes = 2048;
  p.banks = 8;
  p.row_miss_cycles = row_miss;
  p.cas_cycles = 14;
  return p;
}

MemAccess linear(uint64_t addr, uint32_t bytes) { return MemAccess{addr, bytes, 1, 0}; }

TEST(Memory, RowHitCostsBytesOverBytesPerCycleAndAMissAddsRowMissCycles) {
  Memory m("m", memory_params(), 64);
  const uint64_t cycle = 1250;
  // A closed bank: the first burst opens the row.
  EXPECT_EQ(m.transfer(linear(0, 64), 0, 64, false), ps((28 + 8) * cycle));
  EXPECT_EQ(m.stats().row_misses, 1u);
  // Same row: a hit, bytes / bytes_per_cycle.
  EXPECT_EQ(m.transfer(linear(64, 64), 0, 64, true), ps(8 * cycle));
  EXPECT_EQ(m.transfer(linear(2040, 8), 0, 8, false), ps(1 * cycle));
  EXPECT_EQ(m.stats().row_hits, 2u);
  // Fractional cycles are kept (a transfer of 4 bytes is half a cycle).
  EXPECT_EQ(m.transfer(linear(128, 4), 0, 4, false), ps(cycle / 2));
  // Bank 0 again, another row: a miss; then back to row 0: a miss again.
  const uint64_t same_bank_next_row = 2048 * 8;
  EXPECT_EQ(m.transfer(linear(same_bank_next_row, 64), 0, 64, false), ps((28 + 8) * cycle));
  EXPECT_EQ(m.transfer(linear(0, 64), 0, 64, false), ps((28 + 8) * cycle));
  // Bank 1 is independent: opening it leaves bank 0's row open.
  EXPECT_EQ(m.transfer(linear(2048, 64), 0, 64, false), ps((28 + 8) * cycle));
  EXPECT_EQ(m.transfer(linear(192, 64), 0, 64, false), ps(8 * cycle));
  EXPECT_EQ(m.stats().row_misses, 4u);
  EXPECT_EQ(m.stats().bytes_read + m.stats().bytes_written, 64u * 6 + 8 + 4);
}

TEST(Memory, RowMissAddsExactlyRowMissCyclesPerMiss) {
  const MemAccess big = linear(100, 5000);  // crosses rows 0..2 of banks 0..2, 3 misses
  Memory with("a", memory_params(8, 28), 64), without("b", memory_params(8, 0), 64);
  const sc_time a = with.transfer(big, 0, big.bytes(), false), b = without.transfer(big, 0, big.bytes(), false);
  EXPECT_EQ(with.stats().row_misses, 3u);
  EXPECT_EQ(a - b, ps(3 * 28 * 1250));
  EXPECT_EQ(b, ps(5000 * 1250 / 8));
}

TEST(Memory, StridedAccessTouchingKRowsOfOneBankMissesKTimes) {
  constexpr uint32_t kRows = 5;
  const uint64_t same_bank = 2048 * 8;  // pitch of one bank's consecutive rows
  Memory m("m", memory_params(), 64);
  const MemAccess a{0, 32, kRows, same_bank};
  EXPECT_EQ(m.transfer(a, 0, a.bytes(), false), ps((kRows * 28 + kRows * 32 / 8) * 1250));
  EXPECT_EQ(m.stats().row_misses, kRows);
  // Again: the bank holds only the last row, so each segment closes the
  // previous one and all miss again.
  m.transfer(a, 0, a.bytes(), false);
  EXPECT_EQ(m.stats().row_misses, 2 * kRows);
  // Rows in different banks stay open: a second pass hits everywhere.
  Memory n("n", memory_params(), 64);
  const MemAccess spread{0, 32, kRows, 2048};
  n.transfer(spread, 0, spread.bytes(), false);
  EXPECT_EQ(n.stats().row_misses, kRows);
  EXPECT_EQ(n.transfer(spread, 0, spread.bytes(), false), ps(kRows * 32 / 8 * 1250));
  EXPECT_EQ(n.stats().row_misses, kRows);
}

TEST(Memory, ChunksOfAStridedAccessContinueWhereTheyStopped) {
  Memory m("m", memory_params(), 64);
  const MemAccess a{0, 48, 4, 4096};  // four segments of 48 bytes in banks 0, 2, 4 and 6
  // Chunk 1: segment 0 and 16 bytes of segment 1; chunk 2: the rest.
  m.transfer(a, 0, 64, false);
  EXPECT_EQ(m.stats().bursts, 2u);
  m.transfer(a, 64, a.bytes() - 64, false);
  EXPECT_EQ(m.stats().bursts, 5u);  // 32 bytes of segment 1, then segments 2 and 3
  EXPECT_EQ(m.stats().bytes_read, a.bytes());
  // Four banks opened once each; the rest of segment 1 hits.
  EXPECT_EQ(m.stats().row_misses, 4u);
}

// ---- SystemBus ----

BusParams bus_params(int64_t width, const std::string& arbitration = "round_robin") {
  BusParams p;
  p.width_bytes = width;
  p.clock_mhz = 500;  // 2000 ps
  p.burst_bytes = 64;
  p.chunk_bytes = 1024;
  p.arbitration = arbitration;
  return p;
}

// A memory fast enough that the bus decides (4096 B per cycle, no row misses).
MemoryParams fast_memory() { return memory_params(4096, 0); }

TEST(SystemBus, SingleReadCompletesAfterItsBusCyclesPlusCasLatency) {
  Memory mem("m", fast_memory(), 64);
  SystemBus bus("bus", bus_params(16), false, mem);
  const int m = bus.master("depth");
  sc_time a, b, c;
  Actor master("master", [&](Actor&) {
    a = bus.read(m, linear(0, 1000), sc_core::SC_ZERO_TIME);     // ceil(1000 / 16) = 63 cycles
    b = bus.read(m, linear(4096, 1024), a);                       // 64 cycles
    c = bus.read(m, linear(8192, 1), b + sc_time(10, SC_NS));     // 1 cycle, issued 10 ns later
  });
  sc_core::sc_start();
  const sc_time cas = ps(14 * 1250);
  EXPECT_EQ(a, ps(63 * 2000) + cas);
  EXPECT_EQ(b, a + ps(64 * 2000) + cas);
  EXPECT_EQ(c, b + sc_time(10, SC_NS) + ps(2000) + cas);
  EXPECT_EQ(bus.masters()[m].bytes, 2025u);
  EXPECT_EQ(bus.masters()[m].requests, 3u);
  EXPECT_EQ(bus.busy_time(), ps((63 + 64 + 1) * 2000));
  EXPECT_EQ(bus.masters()[m].wait, sc_core::SC_ZERO_TIME) << "alone on the bus, nothing waits";
}

TEST(SystemBus, MemoryTimeDecidesWhenLongerThanTheBus) {
  Memory mem("m", memory_params(1, 28), 64);  // 1 B per 1250 ps cycle, and a row miss
  SystemBus bus("bus", bus_params(16), false, mem);
  const int m = bus.master("color");
  sc_time done;
  Actor master("master", [&](Actor&) { done = bus.read(m, linear(0, 1000), sc_core::SC_ZERO_TIME); });
  sc_core::sc_start();
  EXPECT_EQ(done, ps((28 + 1000) * 1250) + ps(14 * 1250));
}

TEST(SystemBus, DetailedFidelityMovesOneBurstPerGrant) {
  Memory mem("m", fast_memory(), 64);
  SystemBus bus("bus", bus_params(48), true, mem);
  const int m = bus.master("video");
  sc_time done;
  // 256 bytes = 4 bursts of 64; each ceil(64 / 48) = 2 bus cycles.
  Actor master("master", [&](Actor&) { done = bus.read(m, linear(0, 256), sc_core::SC_ZERO_TIME); });
  sc_core::sc_start();
  EXPECT_EQ(bus.masters()[m].chunks, 4u);
  EXPECT_EQ(done, ps(4 * 2 * 2000) + ps(14 * 1250));
}

// Two masters reading at the same time; returns their completion times.
std::pair<sc_time, sc_time> race(const BusParams& p, const std::string& first, const std::string& second,
                                 uint32_t bytes, const std::string& timeline = "") {
  Memory mem("m", fast_memory(), 64);
  SystemBus bus("bus", p, false, mem);
  Timeline tl;
  if (!timeline.empty()) bus.set_timeline(&tl);
  const int a = bus.master(first), b = bus.master(second);
  std::pair<sc_time, sc_time> done;
  Actor ma("a", [&](Actor&) { done.first = bus.read(a, linear(0, bytes), sc_core::SC_ZERO_TIME); });
  Actor mb("b", [&](Actor&) { done.second = bus.read(b, linear(1 << 20, bytes), sc_core::SC_ZERO_TIME); });
  sc_core::sc_start();
  if (!timeline.empty()) tl.write(timeline);
  return done;
}

// The masters granted, in order, from a --timeline file.
std::vector<std::string> grants(const std::string& timeline) {
  std::ifstream f(timeline);
  const nlohmann::json j = nlohmann::json::parse(f);
  std::vector<std::pair<double, std::string>> g;
  for (const auto& e : j["traceEvents"])
    if (e["ph"] == "X") g.emplace_back(e["ts"].get<double>(), e["name"].get<std::string>());
  std::sort(g.begin(), g.end());
  std::vector<std::string> out;
  for (auto& [t, n] : g) out.push_back(n);
  return out;
}

const sc_time kChunk = ps(64 * 2000);  // 1024 bytes at 16 B per 2000 ps cycle
const sc_time kCas = ps(14 * 1250);

TEST(SystemBus, FixedPriorityGrantsTheHigherPriorityFirst) {
  BusParams p = bus_params(16, "fixed_priority");
  p.priority_video = 0;
  p.priority_color = 6;
  // "color" registers first, so a grant by registration order would be wrong.
  const auto [color, video] = race(p, "color", "video", 1024);
  EXPECT_EQ(video, kChunk + kCas);
  EXPECT_EQ(color, 2 * kChunk + kCas);
}

TEST(SystemBus, FixedPriorityFollowsTheConfiguredRanks) {
  BusParams p = bus_params(16, "fixed_priority");
  p.priority_video = 9;
  p.priority_color = 6;
  const auto [video, color] = race(p, "video", "color", 3 * 1024);
  EXPECT_EQ(color, 3 * kChunk + kCas) << "color outranks video: all its chunks first";
  EXPECT_EQ(video, 6 * kChunk + kCas);
}

TEST(SystemBus, RoundRobinAlternatesChunks) {
  const std::string tl = (std::filesystem::temp_directory_path() / ("gfx_rr_" + std::to_string(::getpid()) + ".json")).string();
  const auto [a, b] = race(bus_params(16, "round_robin"), "cpu", "depth", 3 * 1024, tl);
  EXPECT_EQ(a, 5 * kChunk + kCas);
  EXPECT_EQ(b, 6 * kChunk + kCas);
  EXPECT_EQ(grants(tl), (std::vector<std::string>{"cpu", "depth", "cpu", "depth", "cpu", "depth"}));
  std::filesystem::remove(tl);
}

TEST(SystemBus, WeightedGivesAMasterItsWeightInChunksPerRound) {
  BusParams p = bus_params(16, "weighted");
  p.weight_cpu = 2;
  p.weight_depth = 1;
  const std::string tl = (std::filesystem::temp_directory_path() / ("gfx_w_" + std::to_string(::getpid()) + ".json")).string();
  race(p, "cpu", "depth", 3 * 1024, tl);
  EXPECT_EQ(grants(tl), (std::vector<std::string>{"cpu", "cpu", "depth", "cpu", "depth", "depth"}));
  std::filesystem::remove(tl);
}

TEST(SystemBus, PostedWriteIsAcceptedLateOnlyWhenTheBufferIsFull) {
  Memory mem("m", fast_memory(), 64);
  BusParams p = bus_params(16);
  p.write_buffer = 2;
  SystemBus bus("bus", p, false, mem);
  const int m = bus.master("color");
  std::vector<sc_time> accepted;
  Actor master("master", [&](Actor&) {
    for (int i = 0; i < 4; ++i) accepted.push_back(bus.write(m, linear(4096 * i, 1024), sc_core::SC_ZERO_TIME));
  });
  sc_core::sc_start();
  ASSERT_EQ(accepted.size(), 4u);
  EXPECT_EQ(accepted[0], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(accepted[1], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(accepted[2], kChunk) << "room when the first write has moved";
  EXPECT_EQ(accepted[3], 2 * kChunk);
  EXPECT_EQ(bus.busy_time(), 4 * kChunk);
  EXPECT_EQ(bus.masters()[m].bytes, 4096u);
}

}  // namespace
}  // namespace gfx
