#include "golden_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "call_recorder.h"
#include "diagnostics.h"
#include "gl_frontend.h"

namespace gfx::golden {

std::vector<trace::Call> record_scene(const gen::GenOptions& opts) {
  gen::CallRecorder rec;
  gen::generate(opts, rec);
  return std::move(rec.calls);
}

namespace {

Image to_image(const ColorSurface& s) {
  Image img(static_cast<uint32_t>(s.width), static_cast<uint32_t>(s.height));
  for (int y = 0; y < s.height; ++y)
    std::copy_n(s.data + static_cast<size_t>(y) * s.pitch, img.row_bytes(), img.pixel(0, static_cast<uint32_t>(y)));
  return img;
}

void list_entries(const std::map<std::string, Diagnostics::Entry>& m, const char* kind,
                  std::vector<std::string>& out) {
  for (const auto& [what, e] : m) out.push_back(fmt::format("{}: {} ({}x, first at {})", kind, what, e.count, e.first_at));
}

}  // namespace

GfxsimRun render_gfxsim(const std::vector<trace::Call>& calls, const std::string& name) {
  GfxsimRun run;
  FunctionalPipeline pipeline;
  pipeline.set_frame_callback([&](const ColorSurface& s, uint64_t) { run.frames.push_back(to_image(s)); });
  Diagnostics diag;
  GlFrontEnd fe(pipeline, diag, name, trace::TraceFormat::Text);
  for (const auto& c : calls) fe.execute(c);
  run.stats = pipeline.stats();
  list_entries(diag.gl_errors(), "GL error", run.diagnostics);
  list_entries(diag.unmodelled(), "unmodelled", run.diagnostics);
  return run;
}

std::vector<Image> render_reference(ref::ReferenceRenderer& renderer, const std::vector<trace::Call>& calls) {
  std::vector<Image> frames;
  for (const auto& c : calls)
    if (renderer.execute(c, /*borrow_data=*/true)) frames.push_back(renderer.frame());
  return frames;
}

void SceneDiff::add(const SceneDiff& o) {
  if (!has_first && o.has_first) {
    has_first = true;
    first_frame = frames + o.first_frame;
    first_x = o.first_x;
    first_y = o.first_y;
    std::copy_n(o.expected, 4, expected);
    std::copy_n(o.got, 4, got);
  }
  min_psnr_db = frames == 0 ? o.min_psnr_db : std::min(min_psnr_db, o.min_psnr_db);
  frames += o.frames;
  pixels += o.pixels;
  differing_pixels += o.differing_pixels;
  max_abs_diff = std::max(max_abs_diff, o.max_abs_diff);
  max_rmse = std::max(max_rmse, o.max_rmse);
}

std::string SceneDiff::describe() const {
  std::string s = fmt::format("{} frames, {} pixels, {} differ ({:.4f}%), max channel diff {}, min PSNR {:.2f} dB",
                              frames, pixels, differing_pixels, 100 * differing_fraction(), max_abs_diff, min_psnr_db);
  if (has_first)
    s += fmt::format("; first at frame {} pixel ({}, {}) top-down: llvmpipe {},{},{},{} gfxsim {},{},{},{}", first_frame,
                     first_x, first_y, expected[0], expected[1], expected[2], expected[3], got[0], got[1], got[2],
                     got[3]);
  return s;
}

SceneDiff compare_frames(const std::vector<Image>& reference, const std::vector<Image>& gfxsim) {
  if (reference.size() != gfxsim.size())
    throw std::runtime_error(fmt::format("llvmpipe presented {} frames, gfxsim {}", reference.size(), gfxsim.size()));
  SceneDiff total;
  for (size_t f = 0; f < reference.size(); ++f) {
    const Image &a = reference[f], &b = gfxsim[f];
    const ImageDiff d = compare_images(a, b);  // throws on a size mismatch
    SceneDiff one;
    one.frames = 1;
    one.pixels = d.pixels;
    one.differing_pixels = d.differing_pixels;
    one.max_abs_diff = d.max_abs_diff;
    one.max_rmse = d.rmse;
    one.min_psnr_db = d.psnr_db;
    for (uint32_t y = 0; y < a.height && !one.has_first && d.differing_pixels; ++y)
      for (uint32_t x = 0; x < a.width; ++x)
        if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 4) != 0) {
          one.has_first = true;
          one.first_x = x;
          one.first_y = y;
          std::copy_n(a.pixel(x, y), 4, one.expected);
          std::copy_n(b.pixel(x, y), 4, one.got);
          break;
        }
    total.add(one);  // offsets the first differing frame by the frames before it
  }
  return total;
}

SceneResult compare_scene(ref::ReferenceRenderer& renderer, const std::vector<trace::Call>& calls,
                          const std::string& name) {
  GfxsimRun run = render_gfxsim(calls, name);
  const std::vector<Image> expected = render_reference(renderer, calls);
  return {compare_frames(expected, run.frames), run.stats, std::move(run.diagnostics)};
}

}  // namespace gfx::golden
