// Invariants of the timed model on several scenes (full-screen fill, random
// triangles, a lit depth-tested sphere, the glmark2 bunny, lines and points)
// at both fidelities, read from report.json of `gfxsim run`:
// - bytes: the masters' bytes add up to each bus's total; video moved exactly
//   refreshes x width x height x 4 bytes; a scene without depth moves none;
// - utilization in [0, 1], and equal to busy / total;
// - no rate above its configured peak: bytes per bus cycle <= bus.width_bytes
//   and bytes per memory cycle <= memory.bytes_per_cycle, over the time the
//   bus spent on them; per frame, raster work, fragments and blocks within
//   the frame's render cycles at their configured rates;
// - per unit busy + stall + blocked + idle = total, none negative;
// - per frame render_cycles <= cycles, a unit's busy + stall within the
//   frame <= its render cycles, and the times of a frame in order;
// - the frames are byte-identical to sim.mode=functional's (with vsync on
//   the timed model shows exactly the rendered frames), and so are the
//   functional counters;
// - the same input gives byte-identical report.json, report.txt, frames,
//   timeline and scan-out log.
#include <fmt/format.h>

#include <set>

#include "timed_test_util.h"

namespace gfx::timed_test {
namespace {

struct Scene {
  std::string name;
  bool depth;  // the scene tests depth
  bool fill_bound;
  // Writes the trace into `dir`, returns its path.
  fs::path (*make)(const TempDir& dir);
};

fs::path make_fill(const TempDir& d) { return gen("fill --size 160x120 --frames 2", d / "fill.gtr"); }
fs::path make_random(const TempDir& d) { return gen("random --size 160x120 --count 300 --frames 2", d / "random.gtr"); }
fs::path make_sphere(const TempDir& d) { return gen("sphere --size 160x120 --count 2000 --frames 2", d / "sphere.gtr"); }
fs::path make_bunny(const TempDir& d) {
  return gen(std::string("mesh ") + kBunny + " --size 160x120 --frames 2", d / "bunny.gtrb");
}
fs::path make_lines(const TempDir& d) {
  write_file(d / "lines.gtr", lines_points_trace(160, 120, 2));
  return d / "lines.gtr";
}

const Scene kScenes[] = {
    {"fill", false, true, make_fill},   {"random", false, false, make_random}, {"sphere", true, false, make_sphere},
    {"bunny", true, false, make_bunny}, {"lines", false, false, make_lines},
};

struct Case {
  Scene scene;
  std::string fidelity;
};

std::vector<Case> cases() {
  std::vector<Case> v;
  for (const Scene& s : kScenes)
    for (const char* f : {"approx", "detailed"}) v.push_back({s, f});
  return v;
}

class TimedInvariants : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    if (GetParam().scene.name == "bunny" && !fs::exists(kBunny))
      GTEST_SKIP() << kBunny << " is missing (Debian package glmark2-data)";
    trace_ = GetParam().scene.make(dir_);
    ASSERT_TRUE(fs::exists(trace_));
  }
  std::string fidelity() const { return " --set sim.fidelity=" + GetParam().fidelity; }
  TempDir dir_{"inv"};
  fs::path trace_;
};

// The GPU units that work on a frame between the previous swap and its end.
const char* const kPipelineUnits[] = {"vertex", "clip", "setup", "raster", "depth", "fragment", "aa", "rop"};

void expect_bytes_add_up(const nlohmann::json& j, bool scene_has_depth) {
  uint64_t video = 0, depth = 0;
  for (const char* bus : {"bus", "fb_bus"}) {
    if (!j.contains(bus)) continue;
    const auto& b = j[bus];
    uint64_t bytes = 0;
    double busy = 0;
    for (const auto& [name, m] : b["masters"].items()) {
      bytes += m["bytes"].get<uint64_t>();
      busy += num(m["busy_cycles"]);
      if (name == "video") video += m["bytes"].get<uint64_t>();
      if (name == "depth") depth += m["bytes"].get<uint64_t>();
      EXPECT_EQ(m["bytes"].get<uint64_t>() > 0, m["requests"].get<uint64_t>() > 0) << bus << "." << name;
    }
    EXPECT_EQ(bytes, b["bytes"].get<uint64_t>()) << bus << ": the masters' bytes do not add up to the bus total";
    EXPECT_NEAR(busy, num(b["busy_cycles"]), close_tol(busy)) << bus << ": the masters' busy cycles";
  }
  const auto& v = j["video"];
  const uint64_t frame_bytes = v["width"].get<uint64_t>() * v["height"].get<uint64_t>() * 4;
  EXPECT_EQ(v["bytes"].get<uint64_t>(), v["refreshes"].get<uint64_t>() * frame_bytes) << "video.bytes";
  EXPECT_EQ(video, v["bytes"].get<uint64_t>()) << "bus master video against video.bytes";
  EXPECT_EQ(v["lines"].get<uint64_t>(), v["refreshes"].get<uint64_t>() * v["height"].get<uint64_t>());
  if (scene_has_depth) {
    EXPECT_GT(depth, 0u) << "no depth traffic in a depth-tested scene";
  } else {
    EXPECT_EQ(depth, 0u) << "depth traffic in a scene without depth";
  }
  // Every burst is a row hit or a miss; a burst holds at most burst_bytes.
  const double burst = config_num(j, "bus", "burst_bytes");
  uint64_t hits = 0, misses = 0, bus_bytes = j["bus"]["bytes"].get<uint64_t>();
  if (j.contains("fb_bus")) bus_bytes += j["fb_bus"]["bytes"].get<uint64_t>();
  for (const auto& [name, m] : j["memory"].items())
    if (m.is_object()) {
      hits += m["row_hits"].get<uint64_t>();
      misses += m["row_misses"].get<uint64_t>();
    }
  EXPECT_EQ(hits, j["memory"]["row_hits"].get<uint64_t>());
  EXPECT_EQ(misses, j["memory"]["row_misses"].get<uint64_t>());
  EXPECT_GE(static_cast<double>(hits + misses), static_cast<double>(bus_bytes) / burst) << "fewer bursts than bytes allow";
}

void expect_utilization_and_time_sums(const nlohmann::json& j) {
  for (const auto& [name, u] : j["units"].items()) {
    const double total = total_cycles_at(j, num(u["clock_mhz"]));
    const double busy = num(u["busy_cycles"]), stall = num(u["stall_cycles"]), blocked = num(u["blocked_cycles"]),
                 idle = num(u["idle_cycles"]);
    for (double x : {busy, stall, blocked, idle}) EXPECT_GE(x, 0) << name;
    EXPECT_LE(busy + stall + blocked, total + close_tol(total)) << name << ": more time accounted than simulated";
    EXPECT_NEAR(busy + stall + blocked + idle, total, close_tol(total)) << name << ": busy+stall+blocked+idle";
    EXPECT_GE(num(u["utilization"]), 0) << name;
    EXPECT_LE(num(u["utilization"]), 1) << name;
    EXPECT_NEAR(num(u["utilization"]), busy / total, 1e-9) << name;
  }
  EXPECT_EQ(num(j["units"]["aa"]["busy_cycles"]), 0) << "the AA unit is bypassed";
  for (const char* bus : {"bus", "fb_bus"}) {
    if (!j.contains(bus)) continue;
    const auto& b = j[bus];
    const double total = total_cycles_at(j, num(b["clock_mhz"]));
    EXPECT_GE(num(b["utilization"]), 0) << bus;
    EXPECT_LE(num(b["utilization"]), 1) << bus;
    EXPECT_NEAR(num(b["utilization"]), num(b["busy_cycles"]) / total, 1e-9) << bus;
  }
  EXPECT_NEAR(num(j["total"]["cycles"]), total_cycles_at(j, num(j["gpu_clock_mhz"])), 1e-6 * num(j["total"]["cycles"]));
}

// Over the time a bus spent on a master's chunks, no more bytes than the
// bus width and the memory's bytes per cycle allow.
void expect_bus_and_memory_rates(const nlohmann::json& j) {
  const double width = config_num(j, "bus", "width_bytes"), bus_mhz = config_num(j, "bus", "clock_mhz");
  const double mem_bpc = config_num(j, "memory", "bytes_per_cycle"), mem_mhz = config_num(j, "memory", "clock_mhz");
  for (const char* bus : {"bus", "fb_bus"}) {
    if (!j.contains(bus)) continue;
    const auto& b = j[bus];
    EXPECT_EQ(num(b["peak_bytes_per_cycle"]), width) << bus;
    EXPECT_LE(num(b["bytes_per_cycle"]), width) << bus;
    const auto check = [&](const std::string& who, double bytes, double busy_cycles) {
      EXPECT_LE(bytes, busy_cycles * width * (1 + 1e-9) + 1e-6)
          << bus << " " << who << ": " << bytes << " bytes in " << busy_cycles << " bus cycles of " << width << " B";
      const double mem_cycles = busy_cycles * mem_mhz / bus_mhz;
      EXPECT_LE(bytes, mem_cycles * mem_bpc * (1 + 1e-9) + 1e-6)
          << bus << " " << who << ": " << bytes << " bytes in " << mem_cycles << " memory cycles of " << mem_bpc << " B";
    };
    check("total", b["bytes"].get<double>(), num(b["busy_cycles"]));
    for (const auto& [name, m] : b["masters"].items()) check(name, m["bytes"].get<double>(), num(m["busy_cycles"]));
  }
}

// Per frame: a unit's work of the frame at its configured rate fits in the
// frame's render cycles (all GPU units run at sim.gpu_clock_mhz).
void expect_frame_rates(const nlohmann::json& j, bool fill_bound) {
  const double per_tile = config_num(j, "raster", "cycles_per_tile"), per_b16 = config_num(j, "raster", "cycles_per_block16"),
               per_block = config_num(j, "raster", "cycles_per_block");
  const double fpc = config_num(j, "fragment", "fragments_per_cycle");
  const double rop_block = std::min(config_num(j, "rop", "cycles_per_block"), config_num(j, "rop", "blend_cycles_per_block"));
  for (const auto& f : j["frames"]) {
    SCOPED_TRACE(fmt::format("frame {}", f["index"].get<uint64_t>()));
    const double render = num(f["render_cycles"]);
    const double raster_work = per_tile * frame_stat(f, "raster.tiles64") + per_b16 * frame_stat(f, "raster.blocks16") +
                               per_block * frame_stat(f, "raster.blocks4");
    EXPECT_NEAR(num(f["busy_cycles"]["raster"]), raster_work, 1e-6 * raster_work + 1e-6)
        << "raster busy against tiles, 16x16 and 4x4 blocks at their configured cycles";
    EXPECT_LE(raster_work, render + 1e-6) << "raster faster than its configured rate";
    const double shaded = static_cast<double>(frame_stat(f, "fragment.fragments_shaded"));
    EXPECT_NEAR(num(f["busy_cycles"]["fragment"]), shaded / fpc, 1e-6 * shaded + 1e-6);
    EXPECT_GE(render, shaded / fpc) << "more fragments than fragment.fragments_per_cycle allows";
    const double blocks = static_cast<double>(frame_stat(f, "fragment.blocks"));
    EXPECT_GE(num(f["busy_cycles"]["rop"]) + 1e-6, blocks * rop_block);
    EXPECT_GE(render, blocks * rop_block) << "more blocks than rop.cycles_per_block allows";
    if (fill_bound) {
      // A fill-bound scene: the whole frame's fragments and blocks.
      const double fragments = static_cast<double>(frame_stat(f, "raster.fragments"));
      EXPECT_GE(num(f["cycles"]), fragments / fpc);
      EXPECT_GE(num(f["cycles"]), frame_stat(f, "raster.blocks4") * rop_block);
      EXPECT_GT(fragments, 0u);
    }
  }
}

void expect_frame_times(const nlohmann::json& j) {
  const double mhz = num(j["gpu_clock_mhz"]);
  double previous_end_us = 0, sum_cycles = 0;
  ASSERT_FALSE(j["frames"].empty());
  const double refresh_us = 1e6 / num(j["video"]["refresh_hz"]);
  double first_swap = -1;
  for (const auto& f : j["frames"]) {
    SCOPED_TRACE(fmt::format("frame {}", f["index"].get<uint64_t>()));
    const double cycles = num(f["cycles"]), render = num(f["render_cycles"]);
    EXPECT_GT(render, 0);
    EXPECT_LE(render, cycles + 1e-6) << "render cycles longer than the frame";
    const double rendered = num(f["rendered_at_us"]), swapped = num(f["swapped_at_us"]), shown = num(f["shown_at_us"]);
    EXPECT_NEAR(cycles, (rendered - previous_end_us) * mhz, 1e-3) << "cycles: from the previous frame's end to this one's";
    EXPECT_LE(rendered, swapped + 1e-9);
    EXPECT_LT(swapped, shown) << "shown before it was on the front buffer";
    EXPECT_LE(shown, num(j["total"]["simulated_us"]) + 1e-6);
    // With vsync, swaps land on vertical blanks, one refresh apart.
    if (first_swap < 0) first_swap = swapped;
    const double refreshes = (swapped - first_swap) / refresh_us;
    EXPECT_NEAR(refreshes, std::round(refreshes), 1e-6) << "a swap off the vertical blank";
    // Everything a unit did for this frame happened between the swap of the
    // previous one (when it could start) and its end.
    double most = -1;
    std::string bottleneck;
    for (const char* u : kPipelineUnits) {
      const double used = num(f["busy_cycles"][u]) + num(f["stall_cycles"][u]);
      EXPECT_LE(used, render * (1 + 1e-9) + 1e-6) << u << ": busy+stall of the frame longer than its render cycles";
      if (used > most) {
        most = used;
        bottleneck = u;
      }
    }
    EXPECT_EQ(f["bottleneck"].get<std::string>(), bottleneck) << "bottleneck is the unit busy or stalled longest";
    previous_end_us = rendered;
    sum_cycles += cycles;
  }
  EXPECT_LE(sum_cycles, num(j["total"]["cycles"]) + 1e-6);
}

// Each unit takes its items from one FIFO; occupancy by Little's law
// cannot exceed the depth.
void expect_fifos_and_caches(const nlohmann::json& j) {
  const std::pair<const char*, const char*> inputs[] = {
      {"display_processor", "fifo.doorbell"}, {"vertex", "fifo.commands"},      {"clip", "fifo.vertex_clip"},
      {"setup", "fifo.clip_setup"},           {"raster", "fifo.setup_raster"},  {"depth", "fifo.raster_depth"},
      {"fragment", "fifo.depth_fragment"},    {"aa", "fifo.fragment_aa"},       {"rop", "fifo.aa_rop"}};
  for (const auto& [unit, fifo] : inputs)
    EXPECT_EQ(j["units"][unit]["items"].get<uint64_t>(), j["fifos"][fifo]["items"].get<uint64_t>()) << unit;
  for (const auto& [name, f] : j["fifos"].items()) {
    EXPECT_GE(num(f["mean_occupancy"]), 0) << name;
    EXPECT_LE(num(f["mean_occupancy"]), num(f["depth"])) << name;
    EXPECT_LE(f["full_stalls"].get<uint64_t>(), f["items"].get<uint64_t>()) << name;
  }
  // The colour cache sees every block the ROP writes, once.
  const auto& c = j["caches"]["color"];
  EXPECT_EQ(c["hits"].get<uint64_t>() + c["misses"].get<uint64_t>(), j["total"]["fragment.blocks"]["value"].get<uint64_t>());
}

// The fields issue 4 names.
void expect_required_fields(const nlohmann::json& j) {
  EXPECT_TRUE(j["total"].contains("cycles"));
  for (const auto& f : j["frames"])
    for (const char* k : {"cycles", "render_cycles", "bottleneck", "busy_cycles", "stall_cycles"})
      EXPECT_TRUE(f.contains(k)) << k;
  for (const auto& [name, u] : j["units"].items())
    for (const char* k : {"busy_cycles", "stall_cycles", "utilization", "items"}) EXPECT_TRUE(u.contains(k)) << name << "." << k;
  for (const char* m : {"cpu", "cmd_fetch", "vertex_fetch", "depth", "color", "video"}) {
    ASSERT_TRUE(j["bus"]["masters"].contains(m)) << m;
    for (const char* k : {"bytes", "requests", "wait_cycles"}) EXPECT_TRUE(j["bus"]["masters"][m].contains(k)) << m << "." << k;
  }
  EXPECT_TRUE(j["bus"].contains("utilization"));
  EXPECT_TRUE(j["memory"].contains("row_hits") && j["memory"].contains("row_misses"));
  EXPECT_TRUE(j["video"].contains("underruns") && j["video"]["underrun_positions"].is_array());
  EXPECT_TRUE(j.contains("bottleneck"));
  EXPECT_TRUE(j.contains("dropped_primitives"));
}

TEST_P(TimedInvariants, ReportIsConsistent) {
  const nlohmann::json j = run_report(trace_, dir_ / "out", fidelity() + " --no-frames");
  ASSERT_TRUE(j.contains("units")) << "no timing in the report";
  ASSERT_EQ(j["frames"].size(), 2u);
  {
    SCOPED_TRACE("fields");
    expect_required_fields(j);
  }
  {
    SCOPED_TRACE("bytes");
    expect_bytes_add_up(j, GetParam().scene.depth);
  }
  {
    SCOPED_TRACE("utilization and time");
    expect_utilization_and_time_sums(j);
  }
  {
    SCOPED_TRACE("bus and memory rates");
    expect_bus_and_memory_rates(j);
  }
  {
    SCOPED_TRACE("frame rates");
    expect_frame_rates(j, GetParam().scene.fill_bound);
  }
  {
    SCOPED_TRACE("frame times");
    expect_frame_times(j);
  }
  {
    SCOPED_TRACE("fifos and caches");
    expect_fifos_and_caches(j);
  }
  EXPECT_EQ(j["video"]["underruns"].get<uint64_t>(), 0u) << "default configuration, small window: no underrun";
}

// The timed model adds time, never changes pixels: the frames it scanned out
// (vsync on) are byte-identical to the functional path's, and the functional
// counters are the same.
TEST_P(TimedInvariants, FramesMatchFunctionalMode) {
  const nlohmann::json t = run_report(trace_, dir_ / "timed", fidelity() + " --set display.vsync=true");
  const nlohmann::json f = run_report(trace_, dir_ / "func", " --set sim.mode=functional");
  ASSERT_EQ(t["frames"].size(), f["frames"].size());
  ASSERT_EQ(t["frames"].size(), 2u);
  for (size_t i = 0; i < t["frames"].size(); ++i) {
    const std::string file = t["frames"][i]["file"].get<std::string>();
    ASSERT_FALSE(file.empty()) << "frame " << i << " was never shown";
    EXPECT_EQ(file, f["frames"][i]["file"].get<std::string>());
    const std::string a = read_file(dir_ / "timed" / file), b = read_file(dir_ / "func" / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between sim.mode=timed and functional";
    EXPECT_EQ(t["frames"][i]["stats"], f["frames"][i]["stats"]) << "frame " << i << " counters";
  }
  for (const auto& [k, v] : f["total"].items())
    if (v.is_object()) {
      EXPECT_EQ(t["total"][k]["value"], v["value"]) << k;
    }
}

// Same trace and configuration: every output byte-identical, including
// the timeline and the scan-out log.
TEST_P(TimedInvariants, SameInputGivesByteIdenticalOutput) {
  const std::string extra = fidelity() + " --timeline ";
  const Result a = gfxsim("run " + trace_.string() + " --out " + (dir_ / "a").string() + " -q" + extra +
                          (dir_ / "a.json").string() + " --scanout " + (dir_ / "sa").string());
  const Result b = gfxsim("run " + trace_.string() + " --out " + (dir_ / "b").string() + " -q" + extra +
                          (dir_ / "b.json").string() + " --scanout " + (dir_ / "sb").string());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_TRUE(read_file(dir_ / "a/report.json") == read_file(dir_ / "b/report.json")) << "report.json";
  EXPECT_TRUE(read_file(dir_ / "a/report.txt") == read_file(dir_ / "b/report.txt")) << "report.txt";
  EXPECT_TRUE(read_file(dir_ / "a.json") == read_file(dir_ / "b.json")) << "timeline";
  EXPECT_TRUE(read_file(dir_ / "sa/scanlines.csv") == read_file(dir_ / "sb/scanlines.csv")) << "scanlines.csv";
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "a/frames")) files.insert("a/frames/" + e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir_ / "sa")) files.insert("sa/" + e.path().filename().string());
  EXPECT_GE(files.size(), 4u);
  for (std::string f : files) {
    const std::string other = (f[0] == 'a' ? "b" : "sb") + f.substr(f.find('/'));
    EXPECT_TRUE(read_file(dir_ / f) == read_file(dir_ / other)) << f;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, TimedInvariants, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return i.param.scene.name + "_" + i.param.fidelity;
                         });

}  // namespace
}  // namespace gfx::timed_test
