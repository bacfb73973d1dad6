// Golden tests on real recordings: every committed apitrace trace in
// traces/recorded/ replays, through gfxsim's own apitrace reader and
// functional pipeline, to the frames Mesa llvmpipe made of it
// (traces/recorded/NAME/frame_NNNN.png, made by apitrace dump-images).
// Frame 0 of every reference is a glretrace artifact (README there), so
// the comparison starts at frame 1. Flat-shaded and unlit recordings must
// match pixel for pixel; lit ones within the functional pipeline's
// tolerance (no channel off by more than 2, PSNR >= 45 dB). piglit's
// recording draws its own reference with glDrawPixels, which gfxsim does
// not model: there only the red channel (llvmpipe's rasterization) counts.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/cpu.h"
#include "diagnostics.h"
#include "functional_pipeline.h"
#include "gl_frontend.h"
#include "image.h"
#include "trace_io.h"

namespace gfx {
namespace {

namespace fs = std::filesystem;

std::vector<Image> replay(const std::string& path) {
  auto reader = trace::open_trace(path);
  FunctionalPipeline pipeline;
  std::vector<Image> frames;
  pipeline.set_frame_callback([&](const ColorSurface& s, uint64_t) {
    Image img(static_cast<uint32_t>(s.width), static_cast<uint32_t>(s.height));
    for (int y = 0; y < s.height; ++y)
      std::copy_n(s.data + static_cast<size_t>(y) * s.pitch, img.row_bytes(), img.pixel(0, static_cast<uint32_t>(y)));
    frames.push_back(std::move(img));
  });
  Diagnostics diag;
  GlFrontEnd fe(pipeline, diag, path, reader->format());
  trace::Call call;
  while (reader->next(call)) fe.execute(call);
  return frames;
}

// The reference PNGs are RGB: compare colour only.
Image rgb_only(Image img) {
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

Image red_only(Image img) {
  for (size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i + 1] = img.rgba[i + 2] = 0, img.rgba[i + 3] = 255;
  return img;
}

enum class Claim { Exact, Lit, RedExact };

void check(const std::string& name, Claim claim) {
  if (!cpu_has_fma()) GTEST_SKIP() << "llvmpipe rounds differently on a CPU without FMA";
  const std::string dir = std::string(GFXSIM_SOURCE_DIR) + "/traces/recorded/";
  const auto frames = replay(dir + name + ".trace");
  size_t refs = 0;
  while (fs::exists(dir + name + "/frame_" + std::string(4 - std::to_string(refs).size(), '0') + std::to_string(refs) + ".png"))
    ++refs;
  ASSERT_GT(refs, 1u);
  ASSERT_EQ(frames.size(), refs) << "frames presented vs reference frames";
  for (size_t f = 1; f < refs; ++f) {
    char file[32];
    std::snprintf(file, sizeof file, "/frame_%04zu.png", f);
    Image ref = rgb_only(read_png(dir + name + file));
    Image got = rgb_only(frames[f]);
    if (claim == Claim::RedExact) {
      ref = red_only(ref);
      got = red_only(got);
    }
    const ImageDiff d = compare_images(got, ref);
    ::testing::Test::RecordProperty(name + "_frame" + std::to_string(f) + "_differing", static_cast<int>(d.differing_pixels));
    if (claim == Claim::Lit) {
      EXPECT_LE(d.max_abs_diff, 2) << name << " frame " << f;
      EXPECT_GE(d.psnr_db, 45.0) << name << " frame " << f;
    } else {
      EXPECT_EQ(d.differing_pixels, 0u) << name << " frame " << f << ": max diff " << d.max_abs_diff;
    }
  }
}

TEST(RecordedGolden, GlxgearsLitFlatShadedDisplayListsPixelExact) { check("gears", Claim::Exact); }
TEST(RecordedGolden, GlxdemoRectsPixelExact) { check("demo", Claim::Exact); }
TEST(RecordedGolden, BunnyLitSmoothWithinTolerance) { check("bunny", Claim::Lit); }
TEST(RecordedGolden, PiglitTriangleRasterizationCoverageExact) { check("piglit_tri", Claim::RedExact); }

}  // namespace
}  // namespace gfx
