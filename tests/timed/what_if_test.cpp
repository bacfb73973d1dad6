// What-ifs move the right way: each test replays one scene under two
// configurations and asserts the direction (and, where the scene is built
// to hit one limit, the size) of the change.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "timed_test_util.h"

namespace gfx::timed_test {
namespace {

double render_cycles(const nlohmann::json& j) {
  double s = 0;
  for (const auto& f : j["frames"]) s += num(f["render_cycles"]);
  return s;
}

class Fidelity : public ::testing::TestWithParam<std::string> {
 protected:
  std::string fidelity() const { return " --set sim.fidelity=" + GetParam(); }
};

// Blended full-screen quads: the ROP reads and writes every tile. With a
// memory fast enough not to matter, the bus is the limit: the frame cannot
// be faster than its bytes over bus.width_bytes, and 4x the width must cut
// the cycles by far more than a third.
TEST_P(Fidelity, WiderBusLowersCyclesOfABusBoundScene) {
  TempDir dir("bus");
  write_file(dir / "t.gtr", quads_trace({.width = 160, .height = 120, .frames = 2, .quads = 6, .blend = true}));
  const std::string fast_memory = sets({"memory.bytes_per_cycle=64", "memory.row_miss_cycles=0"});
  const auto narrow = run_report(dir / "t.gtr", dir / "narrow", fidelity() + fast_memory + " --no-frames --set bus.width_bytes=8");
  const auto wide = run_report(dir / "t.gtr", dir / "wide", fidelity() + fast_memory + " --no-frames --set bus.width_bytes=32");
  ASSERT_TRUE(narrow.contains("units") && wide.contains("units"));
  const double color = narrow["bus"]["masters"]["color"]["bytes"].get<double>();
  EXPECT_EQ(color, wide["bus"]["masters"]["color"]["bytes"].get<double>()) << "the bus width changes time, not traffic";
  const double n = render_cycles(narrow), w = render_cycles(wide);
  EXPECT_GE(n, 0.9 * color / 8) << "the narrow run is not bus-bound: the scene does not test the bus";
  EXPECT_LT(w, 0.66 * n) << "narrow " << n << " wide " << w;
  EXPECT_LT(num(wide["total"]["cycles"]), num(narrow["total"]["cycles"]) + 1e-6);
}

// The same scene at the default memory: the memory now limits too, so a
// wider bus helps less, but never hurts.
TEST_P(Fidelity, WiderBusNeverRaisesCyclesAtTheDefaultMemory) {
  TempDir dir("bus");
  write_file(dir / "t.gtr", quads_trace({.width = 160, .height = 120, .frames = 2, .quads = 6, .blend = true}));
  const auto narrow = run_report(dir / "t.gtr", dir / "narrow", fidelity() + " --no-frames --set bus.width_bytes=8");
  const auto wide = run_report(dir / "t.gtr", dir / "wide", fidelity() + " --no-frames --set bus.width_bytes=32");
  EXPECT_LT(render_cycles(wide), render_cycles(narrow));
}

// Colour and depth in a memory of their own: video reads the frame buffer
// on fb_bus, so it neither waits on the system bus nor moves bytes there,
// and the system bus keeps only the CPU's and the command processor's traffic.
TEST_P(Fidelity, DedicatedFrameBufferRemovesVideoFromTheSystemBus) {
  TempDir dir("fb");
  write_file(dir / "t.gtr", quads_trace({.width = 320, .height = 240, .frames = 1, .quads = 8, .depth = true}));
  const auto shared = run_report(dir / "t.gtr", dir / "system", fidelity() + " --no-frames");
  const auto own = run_report(dir / "t.gtr", dir / "dedicated", fidelity() + " --no-frames --set memory.frame_buffer=dedicated");
  ASSERT_TRUE(own.contains("fb_bus")) << "no fb_bus with memory.frame_buffer=dedicated";
  EXPECT_FALSE(shared.contains("fb_bus"));
  // Shared: video contends with colour and depth on the system bus.
  EXPECT_GT(num(shared["bus"]["masters"]["video"]["wait_cycles"]), 0);
  const auto& sys = own["bus"]["masters"];
  for (const char* m : {"video", "color", "depth"}) {
    if (!sys.contains(m)) continue;
    EXPECT_EQ(sys[m]["bytes"].get<uint64_t>(), 0u) << m << " on the system bus";
    EXPECT_EQ(num(sys[m]["wait_cycles"]), 0) << m << " waits on the system bus";
  }
  const auto& fb = own["fb_bus"]["masters"];
  ASSERT_TRUE(fb.contains("video"));
  EXPECT_EQ(fb["video"]["bytes"].get<uint64_t>(), own["video"]["bytes"].get<uint64_t>());
  EXPECT_GT(fb["color"]["bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(fb["depth"]["bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(sys["cpu"]["bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(own["memory"]["frame_buffer_memory"]["row_misses"].get<uint64_t>(), 0u);
  // The traffic is the same, split over two buses.
  EXPECT_EQ(shared["bus"]["bytes"].get<uint64_t>(), own["bus"]["bytes"].get<uint64_t>() + own["fb_bus"]["bytes"].get<uint64_t>());
}

// A heavy fill at 1280x720 saturates the bus during the first refresh's
// scan-out; with a small line FIFO, video at the lowest fixed priority is
// starved and underruns, at the highest it never does.
class Underruns : public ::testing::Test {
 protected:
  void SetUp() override { gen("fill --size 1280x720 --frames 1", dir_ / "fill.gtr"); }
  nlohmann::json run(int video_priority, const std::string& name) {
    return run_report(dir_ / "fill.gtr", dir_ / name,
                      " --no-frames" + sets({"bus.arbitration=fixed_priority", "display.fifo_bytes=2048",
                                             "bus.priority.video=" + std::to_string(video_priority)}));
  }
  TempDir dir_{"underrun"};
};

TEST_F(Underruns, LowPriorityVideoUnderrunsOnASaturatedBus) {
  const auto j = run(9, "low");
  ASSERT_TRUE(j.contains("video"));
  const auto& v = j["video"];
  EXPECT_GT(v["underruns"].get<uint64_t>(), 0u);
  EXPECT_GT(num(j["bus"]["utilization"]), 0.5) << "the bus is not saturated: the scene does not test priority";
  const auto& pos = v["underrun_positions"];
  EXPECT_EQ(pos.size(), std::min<uint64_t>(1000, v["underruns"].get<uint64_t>()));
  for (const auto& p : pos) {
    EXPECT_GE(p["x"].get<int>(), 0);
    EXPECT_LT(p["x"].get<int>(), 1280);
    EXPECT_EQ(p["x"].get<int>() % 256, 0) << "an underrun is at the first pixel of a 1024-byte fetch";
    EXPECT_GE(p["y"].get<int>(), 0);
    EXPECT_LT(p["y"].get<int>(), 720);
    EXPECT_LT(p["refresh"].get<uint64_t>(), v["refreshes"].get<uint64_t>());
    EXPECT_GT(num(p["late_ns"]), 0);
  }
}

TEST_F(Underruns, HighPriorityVideoNeverUnderruns) {
  const auto j = run(0, "high");
  ASSERT_TRUE(j.contains("video"));
  EXPECT_EQ(j["video"]["underruns"].get<uint64_t>(), 0u);
  EXPECT_TRUE(j["video"]["underrun_positions"].empty());
  EXPECT_GT(num(j["bus"]["masters"]["video"]["wait_cycles"]), 0) << "video never contended: the scene does not test priority";
}

// Depth test off (and no depth clear): the depth unit is bypassed, no
// cycles, no traffic, no cache use. The same quads depth-tested: all three.
TEST_P(Fidelity, DisabledDepthTestCostsNothing) {
  TempDir dir("depth");
  write_file(dir / "off.gtr", quads_trace({.frames = 2, .quads = 4, .depth = false}));
  write_file(dir / "on.gtr", quads_trace({.frames = 2, .quads = 4, .depth = true}));
  const auto off = run_report(dir / "off.gtr", dir / "off", fidelity() + " --no-frames");
  const auto on = run_report(dir / "on.gtr", dir / "on", fidelity() + " --no-frames");
  ASSERT_TRUE(off.contains("units") && on.contains("units"));
  const auto& d = off["units"]["depth"];
  EXPECT_EQ(num(d["busy_cycles"]), 0);
  EXPECT_EQ(num(d["stall_cycles"]), 0);
  EXPECT_EQ(off["bus"]["masters"]["depth"]["bytes"].get<uint64_t>(), 0u);
  EXPECT_EQ(off["bus"]["masters"]["depth"]["requests"].get<uint64_t>(), 0u);
  EXPECT_EQ(off["caches"]["depth"]["hits"].get<uint64_t>() + off["caches"]["depth"]["misses"].get<uint64_t>(), 0u);
  for (const auto& f : off["frames"]) EXPECT_EQ(num(f["busy_cycles"]["depth"]), 0);
  EXPECT_GT(num(on["units"]["depth"]["busy_cycles"]), 0);
  EXPECT_GT(on["bus"]["masters"]["depth"]["bytes"].get<uint64_t>(), 0u);
  // The AA unit is bypassed in both (no antialiasing mode yet).
  for (const auto* j : {&off, &on}) {
    EXPECT_EQ(num((*j)["units"]["aa"]["busy_cycles"]), 0);
    EXPECT_EQ(num((*j)["units"]["aa"]["stall_cycles"]), 0);
    EXPECT_FALSE((*j)["bus"]["masters"].contains("aa"));
  }
}

// sim.quantum_ns is a simulation knob. What the time stamps decide is the
// same at any quantum: cycles, frame times, bytes, items. How a unit's
// waiting splits into stall, blocked and idle, the bus wait, the number of
// write requests and FIFO stall counts may move a little: a unit gathers the
// blocks its input FIFO holds when it runs, and how many are there depends
// on how far the producer ran ahead (loosely-timed decoupling). Measured on
// fill 160x120: at most 2.6% (detailed: ROP stall 67392 vs 66849 cycles,
// colour requests 1268 vs 1236).
void expect_same_up_to_scheduling(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_object()) {
    ASSERT_TRUE(b.is_object()) << path;
    for (const auto& [k, v] : a.items()) {
      if (path == ".config.sim" && k == "quantum_ns") continue;
      ASSERT_TRUE(b.contains(k)) << path << "." << k;
      expect_same_up_to_scheduling(v, b[k], path + "." + k);
    }
    EXPECT_EQ(a.size(), b.size()) << path;
    return;
  }
  if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (size_t i = 0; i < a.size(); ++i) expect_same_up_to_scheduling(a[i], b[i], path + "[" + std::to_string(i) + "]");
    return;
  }
  bool scheduling = path.size() > 15 && path.compare(path.size() - 15, 15, ".color.requests") == 0;
  for (const char* k : {"stall_cycles", "blocked_cycles", "idle_cycles", "wait_cycles", "full_stalls", "mean_occupancy"})
    scheduling = scheduling || path.find(k) != std::string::npos;
  if (scheduling && a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 0.03 * std::max(std::abs(x), std::abs(y)) + 1e-9) << path << ": " << x << " vs " << y;
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

TEST_P(Fidelity, QuantumChangesOnlyTheSplitOfWaitingTimes) {
  TempDir dir("quantum");
  gen("fill --size 160x120 --frames 2", dir / "fill.gtr");
  const auto a = run_report(dir / "fill.gtr", dir / "a", fidelity() + " --no-frames --set sim.quantum_ns=1");
  const auto b = run_report(dir / "fill.gtr", dir / "b", fidelity() + " --no-frames --set sim.quantum_ns=100000");
  ASSERT_TRUE(a.contains("frames") && b.contains("frames"));
  EXPECT_EQ(a["total"]["cycles"], b["total"]["cycles"]);
  for (size_t f = 0; f < a["frames"].size(); ++f)
    EXPECT_EQ(a["frames"][f]["render_cycles"], b["frames"][f]["render_cycles"]) << f;
  expect_same_up_to_scheduling(a, b, "");
}

INSTANTIATE_TEST_SUITE_P(Timed, Fidelity, ::testing::Values("approx", "detailed"));

}  // namespace
}  // namespace gfx::timed_test
