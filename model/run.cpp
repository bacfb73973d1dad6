#include "run.h"

#include <fmt/format.h>

#include <filesystem>

#include "functional_pipeline.h"
#include "image.h"
#include "progress.h"

namespace gfx {
namespace {

FunctionalPipeline::Options pipeline_options(Config& c) {
  FunctionalPipeline::Options o;
  o.fill = c.raster.fill_convention == "top_left" ? FillConvention::TopLeft : FillConvention::BottomLeft;
  o.guard_band = static_cast<float>(c.clip.guard_band);
  o.raster = raster_options(c.raster);
  o.aa = aa_options(c.raster);
  return o;
}

// Thrown by the frame callback to stop reading once the last wanted frame
// is done.
struct StopAfterLastFrame {};

}  // namespace

Image image_of_rows(int width, int height, const uint8_t* rows, size_t pitch) {
  Image img(static_cast<uint32_t>(width), static_cast<uint32_t>(height));
  for (int y = 0; y < height; ++y)
    std::copy_n(rows + static_cast<size_t>(y) * pitch, img.row_bytes(), img.pixel(0, static_cast<uint32_t>(y)));
  return img;
}

RunResult run_functional(const RunOptions& opt, Config& config, Diagnostics& diag) {
  RunResult r;
  r.trace_path = opt.trace_path;
  auto reader = trace::open_trace(opt.trace_path);
  r.format = reader->format();
  r.trace_bytes = reader->file_size();

  const std::string frames_dir = opt.out_dir + "/frames";
  if (opt.write_frames) std::filesystem::create_directories(frames_dir);

  FunctionalPipeline pipeline(pipeline_options(config));
  StatTable at_last_present = stat_table(pipeline.stats());
  pipeline.set_frame_callback([&](const ColorSurface& s, uint64_t index) {
    const StatTable now = stat_table(pipeline.stats());
    FrameRecord f;
    f.index = index;
    f.stats = stat_delta(now, at_last_present);
    at_last_present = now;
    if (index >= opt.first_frame && index <= opt.last_frame) {
      if (opt.write_frames) {
        f.file = fmt::format("frames/frame_{:04}.png", index);
        write_png(opt.out_dir + "/" + f.file, image_of_rows(s.width, s.height, s.data, s.pitch));
      }
      r.frames.push_back(std::move(f));
    }
    if (index >= opt.last_frame) throw StopAfterLastFrame{};
  });

  GlFrontEnd fe(pipeline, diag, opt.trace_path, reader->format());
  Progress progress(!opt.quiet);
  trace::Call call;
  try {
    while (reader->next(call)) {
      if (call.id == trace::CallId::window) report_inferred(*reader, diag);
      fe.execute(call);
      progress.update(pipeline.frames(), reader->bytes_consumed(), r.trace_bytes);
    }
  } catch (const StopAfterLastFrame&) {
  } catch (const trace::TraceError& e) {
    r.error = e.what();
  }
  progress.finish();
  r.width = fe.width();
  r.height = fe.height();
  r.total = stat_table(pipeline.stats());
  for (const RasterCounter& k : pipeline.raster_engine().counters()) r.total[k.key] = {k.value, k.unit, k.description};
  r.front_end = fe.stats();
  return r;
}

}  // namespace gfx
