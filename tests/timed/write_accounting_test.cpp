// Posted writes and the time of the unit that posts them. A ROP whose
// colour writes saturate the bus must show that wait (stall), be the
// frame's bottleneck, and a frame is in memory (rendered) only once its
// last colour write has moved.
#include <map>

#include "timed_test_util.h"

namespace gfx::timed_test {
namespace {

// Full-screen flat quads, no blending: the ROP only writes. At a 1-byte bus
// the writes take far longer than any unit's work.
class BusBoundWrites : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    write_file(dir_ / "t.gtr", quads_trace({.width = 160, .height = 120, .frames = 2, .quads = 8}));
  }
  nlohmann::json run(const std::string& extra) {
    return run_report(dir_ / "t.gtr", dir_ / "out", " --no-frames --set sim.fidelity=" + GetParam() + extra);
  }
  TempDir dir_{"writes"};
};

double render_cycles(const nlohmann::json& j) {
  double s = 0;
  for (const auto& f : j["frames"]) s += num(f["render_cycles"]);
  return s;
}

// The scene is write-bound: a narrower bus makes every frame slower.
TEST_P(BusBoundWrites, NarrowerBusSlowsEveryFrame) {
  const auto w1 = run(" --set bus.width_bytes=1"), w4 = run(" --set bus.width_bytes=4"),
             w16 = run(" --set bus.width_bytes=16");
  ASSERT_TRUE(w1.contains("frames") && w4.contains("frames") && w16.contains("frames"));
  for (size_t f = 0; f < 2; ++f) {
    EXPECT_GT(num(w1["frames"][f]["render_cycles"]), num(w4["frames"][f]["render_cycles"])) << f;
    EXPECT_GT(num(w4["frames"][f]["render_cycles"]), num(w16["frames"][f]["render_cycles"])) << f;
  }
  EXPECT_GT(render_cycles(w1), 10 * num(w1["units"]["rop"]["busy_cycles"])) << "the ROP's own work is not the limit";
}

// Every colour byte of a frame moves between the previous swap and the
// frame's end, so the frames' render cycles are at least the colour bytes
// over the bus width (all clocks 500 MHz: a bus cycle is a GPU cycle).
// (Was 3% short at 160x120, 8 quads, bus.width_bytes=1, before the ROP
// waited for its posted writes.)
TEST_P(BusBoundWrites, FramesAreNoFasterThanTheirColourBytesOverTheBusWidth) {
  const auto j = run(" --set bus.width_bytes=1");
  ASSERT_TRUE(j.contains("frames"));
  const double color = j["bus"]["masters"]["color"]["bytes"].get<double>();
  EXPECT_GE(render_cycles(j), color / 1.0);
}

// The ROP's wait for a full write buffer is stall time (the accepted time
// bus.write() returns; once dropped, so the ROP's local time fell behind).
TEST_P(BusBoundWrites, RopWaitingForTheBusIsStalledAndTheBottleneck) {
  const auto j = run(" --set bus.width_bytes=1");
  ASSERT_TRUE(j.contains("frames"));
  for (const auto& f : j["frames"]) {
    EXPECT_EQ(f["bottleneck"].get<std::string>(), "rop");
    EXPECT_GT(num(f["stall_cycles"]["rop"]) + num(f["busy_cycles"]["rop"]), 0.5 * num(f["render_cycles"]));
  }
  EXPECT_GT(num(j["units"]["rop"]["stall_cycles"]), 0);
}

// The end of the last colour grant before frame 0's swap, from --timeline.
double last_colour_grant_before(const fs::path& timeline, double before_us) {
  const nlohmann::json t = read_json(timeline);
  std::map<int, std::string> tracks;
  for (const auto& e : t["traceEvents"])
    if (e["ph"] == "M") tracks[e["tid"].get<int>()] = e["args"]["name"].get<std::string>();
  double end = 0;
  for (const auto& e : t["traceEvents"])
    if (e["ph"] == "X" && tracks[e["tid"].get<int>()] == "bus" && e["name"] == "color" && num(e["ts"]) < before_us)
      end = std::max(end, num(e["ts"]) + num(e["dur"]));
  return end;
}

// The ROP reports a frame done only once the flush of its dirty tiles has
// moved (BusPort::drain); it once reported it right after posting them, so
// that with vsync off the swap came before the frame was in memory.
TEST_P(BusBoundWrites, FrameIsRenderedOnlyOnceItsColourWritesHaveMoved) {
  const auto j = run(" --set bus.width_bytes=4 --timeline " + (dir_ / "tl.json").string());
  ASSERT_TRUE(j.contains("frames"));
  const auto& f0 = j["frames"][0];
  const double last = last_colour_grant_before(dir_ / "tl.json", num(f0["swapped_at_us"]));
  ASSERT_GT(last, 0);
  EXPECT_LE(last, num(f0["rendered_at_us"]) + 1e-6) << "frame 0 rendered at " << num(f0["rendered_at_us"])
                                                    << " us, its last colour write ends at " << last << " us";
}

INSTANTIATE_TEST_SUITE_P(Timed, BusBoundWrites, ::testing::Values("approx", "detailed"));

}  // namespace
}  // namespace gfx::timed_test
