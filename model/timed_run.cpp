// The top of the timed model: builds the display architecture, wires the
// units with FIFOs, runs SystemC and gathers the figures for the report.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "aa/aa_unit.h"
#include "clip/clip_unit.h"
#include "cpu.h"
#include "depth/depth_unit.h"
#include "display_processor.h"
#include "fragment/fragment_unit.h"
#include "frame_buffer.h"
#include "image.h"
#include "memory.h"
#include "raster/raster_unit.h"
#include "rop/rop_unit.h"
#include "run.h"
#include "setup/setup_unit.h"
#include "system_bus.h"
#include "vertex/vertex_unit.h"
#include "video_controller.h"

namespace gfx {
namespace {

double us(const sc_time& t) { return static_cast<double>(to_ps(t)) / 1e6; }

struct Top {
  Config& cfg;
  bool detailed;
  sc_time quantum;
  Clock gpu, cpu_clock;
  Grain grain;
  Memory sysmem;
  std::unique_ptr<Memory> fbmem;
  SystemBus bus;
  std::unique_ptr<SystemBus> fbbus;
  FrameBuffer fb;
  WorkFifo doorbell, commands, prims_clip, prims_setup, prims_raster, blocks_depth, blocks_fragment, blocks_aa,
      blocks_rop;
  std::unique_ptr<CpuUnit> cpu;
  DisplayProcessor dp;
  VertexUnit vertex;
  ClipUnit clip;
  SetupUnit setup;
  RasterUnit raster;
  DepthUnit depth;
  FragmentUnit fragment;
  AaUnit aa;
  RopUnit rop;
  VideoController video;

  Top(Config& c, std::unique_ptr<trace::TraceReader> reader, Diagnostics& diag)
      : cfg(c), detailed(c.sim.fidelity == "detailed"), quantum(c.sim.quantum_ns, sc_core::SC_NS),
        gpu(c.sim.gpu_clock_mhz * 1e6), cpu_clock(c.cpu.clock_mhz * 1e6),
        grain{detailed, static_cast<size_t>(c.fifo.batch_primitives), static_cast<size_t>(c.fifo.batch_blocks)},
        sysmem("system_memory", c.memory, static_cast<uint32_t>(c.bus.burst_bytes)),
        fbmem(c.memory.frame_buffer == "dedicated"
                  ? std::make_unique<Memory>("frame_buffer_memory", c.memory, static_cast<uint32_t>(c.bus.burst_bytes))
                  : nullptr),
        bus("bus", c.bus, detailed, sysmem),
        fbbus(fbmem ? std::make_unique<SystemBus>("fb_bus", c.bus, detailed, *fbmem) : nullptr),
        fb("frame_buffer", fbmem ? *fbmem : sysmem, c.display.vsync),
        doorbell("fifo.doorbell", static_cast<size_t>(c.fifo.commands)),
        commands("fifo.commands", static_cast<size_t>(c.fifo.commands)),
        prims_clip("fifo.vertex_clip", static_cast<size_t>(c.fifo.primitives)),
        prims_setup("fifo.clip_setup", static_cast<size_t>(c.fifo.primitives)),
        prims_raster("fifo.setup_raster", static_cast<size_t>(c.fifo.primitives)),
        blocks_depth("fifo.raster_depth", static_cast<size_t>(c.fifo.blocks)),
        blocks_fragment("fifo.depth_fragment", static_cast<size_t>(c.fifo.blocks)),
        blocks_aa("fifo.fragment_aa", static_cast<size_t>(c.fifo.blocks)),
        blocks_rop("fifo.aa_rop", static_cast<size_t>(c.fifo.blocks)),
        cpu(std::make_unique<CpuUnit>("cpu", cpu_clock, quantum, c.cpu, c.memory, bus, sysmem, fb, std::move(reader),
                                      diag, doorbell)),
        dp("display_processor", gpu, quantum, c.dp, bus, fb),
        vertex("vertex", gpu, quantum, c.vertex, grain, bus, static_cast<float>(c.clip.guard_band)),
        clip("clip", gpu, quantum, c.clip, grain),
        setup("setup", gpu, quantum, c.setup,
              c.raster.fill_convention == "top_left" ? FillConvention::TopLeft : FillConvention::BottomLeft),
        raster("raster", gpu, quantum, c.raster, grain),
        depth("depth", gpu, quantum, c.depth, c.rop.clear_bytes_per_cycle, fb_port(), fb.layout()),
        fragment("fragment", gpu, quantum, c.fragment),
        aa("aa", gpu, quantum, c.raster, c.rop.clear_bytes_per_cycle, fb_port(), fb.layout(),
           [this](const std::string& region, uint64_t bytes) {
             Memory& m = fbmem ? *fbmem : sysmem;
             const uint64_t addr = m.map_region(region, bytes);
             return std::pair<uint64_t, uint8_t*>{addr, m.data(addr)};
           }),
        rop("rop", gpu, quantum, c.rop, fb_port(), fb.layout()),
        video("video", c.display, fb_port(), fb, quantum) {
    dp.connect(&doorbell, &commands);
    vertex.connect(&commands, &prims_clip);
    clip.connect(&prims_clip, &prims_setup);
    setup.connect(&prims_setup, &prims_raster);
    // With antialiasing the AA unit takes the primitives: depth and
    // fragment units are bypassed (they see no work).
    const bool aa_on = c.raster.aa != "none";
    setup.stage().core().set_conservative_bounds(aa_on);
    raster.connect(&prims_raster, aa_on ? &blocks_aa : &blocks_depth);
    depth.connect(&blocks_depth, &blocks_fragment);
    fragment.connect(&blocks_fragment, &blocks_aa);
    aa.connect(&blocks_aa, &blocks_rop);
    rop.connect(&blocks_rop, nullptr);
    vertex.on_draw_consumed = [this](uint64_t seq) { cpu->release_draw(seq); };
    rop.on_sync = [this](sc_time) { cpu->synced(); };
  }

  BusPort& fb_port() { return fbbus ? static_cast<BusPort&>(*fbbus) : static_cast<BusPort&>(bus); }

  std::vector<TimedUnit*> units() {
    return {cpu.get(), &dp, &vertex, &clip, &setup, &raster, &depth, &fragment, &aa, &rop, &video};
  }
  std::vector<WorkFifo*> fifos() {
    return {&doorbell, &commands, &prims_clip, &prims_setup, &prims_raster, &blocks_depth, &blocks_fragment,
            &blocks_aa, &blocks_rop};
  }

  // The functional counters, read from the units' stages.
  PipelineStats pipeline_stats() {
    PipelineStats s;
    s.vertex = vertex.stage().stats();
    s.assembly = vertex.stage().assembly_stats();
    s.clip = clip.stage().core().stats();
    s.setup = setup.stage().core().stats();
    s.raster = raster.engine().stats();
    s.fragment = fragment.core().stats();
    s.depth = depth.core().stats();
    s.rop = rop.core().stats();
    s.clear.clears = rop.clear_commands();
    s.clear.color_pixels = rop.clear_stats().color_pixels;
    s.clear.depth_pixels = depth.clear_stats().depth_pixels;
    s.aa = aa.stage().stats();
    return s;
  }
};

UnitTiming unit_timing(TimedUnit& u, const sc_time& total) {
  UnitTiming t;
  t.name = u.name();
  t.clock_mhz = u.clock().hz() / 1e6;
  t.busy_cycles = u.clock().to_cycles(u.times().busy);
  t.stall_cycles = u.clock().to_cycles(u.times().stall);
  t.blocked_cycles = u.clock().to_cycles(u.times().blocked);
  const double all = u.clock().to_cycles(total);
  t.idle_cycles = std::max(0.0, all - t.busy_cycles - t.stall_cycles - t.blocked_cycles);
  t.utilization = all > 0 ? t.busy_cycles / all : 0;
  t.items = u.times().items;
  return t;
}

BusTiming bus_timing(SystemBus& b, const sc_time& total, const BusParams& p) {
  BusTiming t;
  t.name = b.name();
  t.memory = b.memory().name();
  t.clock_mhz = b.clock().hz() / 1e6;
  t.busy_cycles = b.clock().to_cycles(b.busy_time());
  const double all = b.clock().to_cycles(total);
  t.utilization = all > 0 ? t.busy_cycles / all : 0;
  for (const BusMasterStats& m : b.masters()) {
    t.masters.push_back({m.name, m.bytes, m.requests, b.clock().to_cycles(m.wait), b.clock().to_cycles(m.busy)});
    t.bytes += m.bytes;
  }
  t.bytes_per_cycle = all > 0 ? static_cast<double>(t.bytes) / all : 0;
  t.peak_bytes_per_cycle = static_cast<double>(p.width_bytes);
  t.row_hits = b.memory().stats().row_hits;
  t.row_misses = b.memory().stats().row_misses;
  return t;
}

}  // namespace

RunResult run_timed(const RunOptions& opt, Config& config, Diagnostics& diag) {
  RunResult r;
  r.trace_path = opt.trace_path;
  auto reader = trace::open_trace(opt.trace_path);
  r.format = reader->format();
  r.trace_bytes = reader->file_size();
  const std::string frames_dir = opt.out_dir + "/frames";
  if (opt.write_frames) std::filesystem::create_directories(frames_dir);
  if (!opt.scanout_dir.empty()) std::filesystem::create_directories(opt.scanout_dir);

  auto top = std::make_unique<Top>(config, std::move(reader), diag);
  Timeline timeline;
  if (!opt.timeline_path.empty()) {
    for (TimedUnit* u : top->units()) u->set_timeline(&timeline);
    for (WorkFifo* f : top->fifos()) f->set_timeline(&timeline);
    top->bus.set_timeline(&timeline);
    if (top->fbbus) top->fbbus->set_timeline(&timeline);
  }

  // Per frame: the functional counters and every unit's busy time when the
  // ROP finished it (units before the display processor are then waiting
  // for the next frame, so the snapshot is that frame's).
  struct Mark {
    StatTable stats;
    std::vector<sc_time> busy, stall;
    sc_time at;
  };
  std::vector<Mark> marks;
  Mark last{stat_table(top->pipeline_stats()), std::vector<sc_time>(top->units().size()),
            std::vector<sc_time>(top->units().size()), sc_core::SC_ZERO_TIME};
  std::vector<FrameTiming> timings;
  bool pipeline_done = false;
  sc_time end_time;
  uint64_t presented = 0, shown = 0;
  const uint64_t last_wanted = opt.last_frame;

  top->rop.on_present = [&](uint64_t frame, sc_time done) {
    top->fb.request_swap(frame, done);
    Mark m{stat_table(top->pipeline_stats()), {}, {}, done};
    for (TimedUnit* u : top->units()) {
      m.busy.push_back(u->times().busy);
      m.stall.push_back(u->times().stall);
    }
    FrameTiming ft;
    ft.index = frame;
    ft.cycles = top->gpu.to_cycles(done - last.at);
    const sc_time start = frame == 0 ? sc_core::SC_ZERO_TIME : top->fb.swapped_at(frame - 1);
    ft.render_cycles = top->gpu.to_cycles(done - std::min(done, start));
    ft.rendered_at_us = us(done);
    const auto units = top->units();
    sc_time best;
    for (size_t i = 0; i < units.size(); ++i) {
      // The display processor's stall is the wait for the swap, not work.
      if (units[i] == &top->video || units[i] == top->cpu.get() || units[i] == &top->dp) continue;
      const sc_time busy = m.busy[i] - last.busy[i], stall = m.stall[i] - last.stall[i];
      ft.busy[units[i]->name()] = units[i]->clock().to_cycles(busy);
      ft.stall[units[i]->name()] = units[i]->clock().to_cycles(stall);
      if (busy + stall > best) {
        best = busy + stall;
        ft.bottleneck = units[i]->name();
      }
    }
    timings.push_back(ft);
    FrameRecord f;
    f.index = frame;
    f.stats = stat_delta(m.stats, last.stats);
    if (frame >= opt.first_frame && frame <= opt.last_frame) r.frames.push_back(std::move(f));
    last = std::move(m);
    ++presented;
  };
  top->fb.on_swap = [&](uint64_t frame, sc_time at) {
    if (frame < timings.size()) timings[frame].swapped_at_us = us(at);
  };
  top->rop.on_end = [&](sc_time done) {
    pipeline_done = true;
    end_time = done;
    if (presented == 0 || !top->fb.layout().valid()) sc_core::sc_stop();
  };
  std::vector<bool> was_shown;
  uint64_t scan_index = 0;
  top->video.keep_scanlines = !opt.scanout_dir.empty();
  top->video.on_refresh = [&](uint64_t, const std::vector<uint8_t>& rgba, const std::vector<uint64_t>& frames) {
    // The refresh's own size: the window may have changed since it began.
    const VideoTimings& L = top->video.timings();
    const sc_time now = sc_core::sc_time_stamp();
    // One image of the refresh, made when first needed: a torn refresh is
    // the first showing of several frames.
    std::optional<Image> image;
    const auto refresh_image = [&]() -> const Image& {
      if (!image) image = image_of_rows(L.width, L.height, rgba.data(), static_cast<size_t>(L.width) * 4);
      return *image;
    };
    for (uint64_t f : frames) {
      if (f >= was_shown.size()) was_shown.resize(f + 1, false);
      if (was_shown[f]) continue;
      was_shown[f] = true;
      ++shown;
      if (f < timings.size()) timings[f].shown_at_us = us(now);
      if (opt.write_frames && f >= opt.first_frame && f <= opt.last_frame) {
        const std::string file = fmt::format("frames/frame_{:04}.png", f);
        write_png(opt.out_dir + "/" + file, refresh_image());
        // Records are kept in frame order from first_frame.
        const size_t k = static_cast<size_t>(f - opt.first_frame);
        if (k < r.frames.size() && r.frames[k].index == f) r.frames[k].file = file;
      }
    }
    if (!opt.scanout_dir.empty())
      write_png(fmt::format("{}/refresh_{:05}.png", opt.scanout_dir, scan_index++), refresh_image());
  };
  top->video.done = [&] {
    if (shown > last_wanted) return true;  // --frames: the last wanted frame is on screen
    // Without vsync a frame may be replaced before any of it is scanned out,
    // so the run ends once the last presented frame has reached the screen.
    return pipeline_done && (presented == 0 || (presented <= was_shown.size() && was_shown[presented - 1]));
  };

  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  sc_core::sc_start();
  const sc_time total = sc_core::sc_time_stamp();

  r.width = top->fb.layout().width;
  r.height = top->fb.layout().height;
  r.total = stat_table(top->pipeline_stats());
  for (const RasterCounter& k : top->raster.engine().counters()) r.total[k.key] = {k.value, k.unit, k.description};
  r.front_end = top->cpu->front_end().stats();
  r.error = top->cpu->error();

  TimingResult t;
  t.gpu_clock_mhz = top->gpu.hz() / 1e6;
  t.total_cycles = top->gpu.to_cycles(total);
  t.simulated_us = us(total);
  for (TimedUnit* u : top->units()) t.units.push_back(unit_timing(*u, total));
  t.buses.push_back(bus_timing(top->bus, total, config.bus));
  if (top->fbbus) t.buses.push_back(bus_timing(*top->fbbus, total, config.bus));
  for (WorkFifo* f : top->fifos()) {
    const double secs = static_cast<double>(to_ps(total));
    t.fifos.push_back({f->name(), f->depth(), f->stats().items, f->stats().full_stalls,
                       secs > 0 ? static_cast<double>(to_ps(f->stats().residence)) / secs : 0.0});
  }
  t.caches.push_back({"depth", top->depth.cache().stats().hits, top->depth.cache().stats().misses,
                      top->depth.cache().stats().writebacks});
  t.caches.push_back({"color", top->rop.cache().stats().hits, top->rop.cache().stats().misses,
                      top->rop.cache().stats().writebacks});
  if (top->aa.stage().active()) {
    const TileCacheStats& ac = top->aa.color_cache_stats();
    const TileCacheStats& az = top->aa.depth_cache_stats();
    t.caches.push_back({"aa_color", ac.hits, ac.misses, ac.writebacks});
    t.caches.push_back({"aa_depth", az.hits, az.misses, az.writebacks});
  }
  t.vertex_cache = {top->vertex.unit_stats().cache_hits, top->vertex.unit_stats().cache_misses};
  const VideoTimings& vt = top->video.timings();
  const VideoStats& vs = top->video.stats();
  t.video = {vt.width, vt.height, vt.htotal, vt.vtotal, vt.pixel_ps ? vt.pixel_clock_hz() / 1e6 : 0.0,
             vt.pixel_ps ? vt.refresh_hz() : 0.0, vs.refreshes, vs.lines, vs.bytes, vs.underruns,
             vs.underrun_positions};
  t.swaps = top->fb.swaps();
  for (FrameTiming& ft : timings)
    if (ft.index >= opt.first_frame && ft.index <= opt.last_frame) t.frames.push_back(ft);
  r.timing = std::move(t);

  if (!opt.timeline_path.empty()) timeline.write(opt.timeline_path);
  if (!opt.scanout_dir.empty()) {
    std::ofstream log(opt.scanout_dir + "/scanlines.csv");
    log << "refresh,line,sent_ns,fifo_bytes,underruns\n";
    for (const ScanLine& s : top->video.scanlines())
      log << fmt::format("{},{},{:.3f},{},{}\n", s.refresh, s.y, static_cast<double>(s.sent_ps) / 1e3, s.fifo_bytes,
                         s.underruns);
  }
  (void)end_time;
  return r;
}

}  // namespace gfx
