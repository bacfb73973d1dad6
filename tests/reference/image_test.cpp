// Image helpers: PNG round trips, the diff statistics on hand-made images
// (RMSE/PSNR computed by hand in the comments), and the error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <png.h>

#include "image.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::temp_directory_path() /
               (std::string("gfx_image_test_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<char> file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A 7x5 image with a different value in every channel of every pixel.
gfx::Image pattern() {
  gfx::Image im(7, 5);
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = uint8_t(x * 37 + y);
      p[1] = uint8_t(y * 51 + 3);
      p[2] = uint8_t(x * y * 13);
      p[3] = uint8_t(255 - x - 10 * y);
    }
  return im;
}

TEST(Image, FlipRowsReversesScanlines) {
  gfx::Image im = pattern();
  gfx::Image flipped = im;
  gfx::flip_rows(flipped);
  for (uint32_t y = 0; y < im.height; ++y)
    EXPECT_EQ(0, std::memcmp(im.pixel(0, y), flipped.pixel(0, im.height - 1 - y), im.row_bytes()));
  gfx::flip_rows(flipped);
  EXPECT_EQ(im, flipped);
}

TEST(Image, FromBottomUpPutsLastRowFirst) {
  // Two rows: bottom row red, top row green, in GL's bottom-up order.
  const uint8_t gl_rows[] = {255, 0, 0, 255, 0, 255, 0, 255};
  const gfx::Image im = gfx::image_from_bottom_up(1, 2, gl_rows);
  EXPECT_EQ(im.pixel(0, 0)[1], 255);  // top scanline: green
  EXPECT_EQ(im.pixel(0, 1)[0], 255);  // bottom scanline: red
}

TEST(Image, PngRoundTripIsExact) {
  const fs::path dir = temp_dir();
  const gfx::Image im = pattern();
  gfx::write_png((dir / "a.png").string(), im);
  EXPECT_EQ(gfx::read_png((dir / "a.png").string()), im);
}

TEST(Image, PngBytesAreDeterministicAndRewriteIdentically) {
  const fs::path dir = temp_dir();
  const gfx::Image im = pattern();
  gfx::write_png((dir / "a.png").string(), im);
  gfx::write_png((dir / "b.png").string(), im);
  const auto a = file_bytes(dir / "a.png");
  EXPECT_EQ(a, file_bytes(dir / "b.png"));
  gfx::write_png((dir / "c.png").string(), gfx::read_png((dir / "a.png").string()));
  EXPECT_EQ(a, file_bytes(dir / "c.png"));
  // No time or text chunk: the only chunks are IHDR, IDAT..., IEND.
  const std::string s(a.begin(), a.end());
  EXPECT_EQ(s.find("tIME"), std::string::npos);
  EXPECT_EQ(s.find("tEXt"), std::string::npos);
  EXPECT_NE(s.find("IHDR"), std::string::npos);
}

// Writes a grey 8-bit PNG with libpng directly, to check conversion on read.
void write_grey_png(const fs::path& p, const std::vector<uint8_t>& values, uint32_t w) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = uint32_t(values.size() / w);
  img.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&img, p.c_str(), 0, values.data(), 0, nullptr)) << img.message;
}

TEST(Image, ReadsGreyAsOpaqueRgba) {
  const fs::path dir = temp_dir();
  write_grey_png(dir / "g.png", {0, 7, 128, 255}, 2);
  const gfx::Image im = gfx::read_png((dir / "g.png").string());
  ASSERT_EQ(im.width, 2u);
  ASSERT_EQ(im.height, 2u);
  EXPECT_EQ(im.rgba, (std::vector<uint8_t>{0, 0, 0, 255, 7, 7, 7, 255, 128, 128, 128, 255, 255, 255, 255, 255}));
}

TEST(Image, ReadErrorsNameTheFile) {
  const fs::path dir = temp_dir();
  const auto expect_error = [](const fs::path& p, const std::string& what) {
    try {
      gfx::read_png(p.string());
      ADD_FAILURE() << "no error for " << p;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(dir / "missing.png", "cannot open");
  std::ofstream(dir / "empty.png").close();
  expect_error(dir / "empty.png", "not a PNG");
  std::ofstream(dir / "text.png") << "hello, this is not a png file";
  expect_error(dir / "text.png", "not a PNG");
  expect_error(dir, "");  // a folder
  gfx::write_png((dir / "whole.png").string(), pattern());
  auto bytes = file_bytes(dir / "whole.png");
  bytes.resize(bytes.size() / 2);
  std::ofstream(dir / "cut.png", std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  expect_error(dir / "cut.png", "bad PNG");
}

TEST(Image, WriteErrorNamesTheFile) {
  const fs::path dir = temp_dir();
  const std::string p = (dir / "no_such_dir" / "x.png").string();
  try {
    gfx::write_png(p, pattern());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_THROW(gfx::write_png((dir / "zero.png").string(), gfx::Image()), std::runtime_error);
}

TEST(ImageDiff, IdenticalImages) {
  const gfx::ImageDiff d = gfx::compare_images(pattern(), pattern());
  EXPECT_TRUE(d.identical());
  EXPECT_EQ(d.pixels, 35u);
  EXPECT_EQ(d.max_abs_diff, 0);
  EXPECT_EQ(d.rmse, 0.0);
  EXPECT_EQ(d.psnr_db, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.histogram[0][0], 35u);
}

TEST(ImageDiff, HandComputedStatistics) {
  // 2x2 black images; b differs in three samples:
  //   pixel 0: R +3, pixel 1: G -4, pixel 3: A +10 (alpha: not in RMSE).
  gfx::Image a(2, 2, {0, 0, 0, 0});
  gfx::Image b = a;
  a.pixel(1, 0)[1] = 4;
  b.pixel(0, 0)[0] = 3;
  b.pixel(1, 1)[3] = 10;
  const gfx::ImageDiff d = gfx::compare_images(a, b);
  EXPECT_EQ(d.differing_pixels, 3u);
  EXPECT_EQ(d.differing_pixels_rgb, 2u);
  EXPECT_EQ(d.max_abs_diff, 10);
  EXPECT_EQ(d.max_abs_diff_channel, (std::array<int, 4>{3, 4, 0, 10}));
  EXPECT_EQ(d.histogram[0][3], 1u);
  EXPECT_EQ(d.histogram[0][0], 3u);
  EXPECT_EQ(d.histogram[1][4], 1u);
  EXPECT_EQ(d.histogram[3][10], 1u);
  // MSE over 12 RGB samples = (9 + 16) / 12; RMSE = sqrt(25/12) = 1.443376;
  // PSNR = 20 log10(255 / 1.443376) = 44.943 dB.
  EXPECT_NEAR(d.rmse, 1.4433757, 1e-6);
  EXPECT_NEAR(d.psnr_db, 44.9434, 1e-3);
}

TEST(ImageDiff, FullScaleDifferenceIsZeroDb) {
  const gfx::ImageDiff d = gfx::compare_images(gfx::Image(3, 1, {0, 0, 0, 255}), gfx::Image(3, 1, {255, 255, 255, 255}));
  EXPECT_DOUBLE_EQ(d.rmse, 255.0);
  EXPECT_DOUBLE_EQ(d.psnr_db, 0.0);
  EXPECT_EQ(d.histogram[2][255], 3u);
}

TEST(ImageDiff, SizeMismatchIsAnError) {
  try {
    gfx::compare_images(gfx::Image(2, 2), gfx::Image(2, 3));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2x2 vs 2x3"), std::string::npos) << e.what();
  }
  gfx::Image broken(2, 2);
  broken.rgba.pop_back();
  EXPECT_THROW(gfx::compare_images(broken, gfx::Image(2, 2)), std::invalid_argument);
  EXPECT_THROW(gfx::diff_visualization(gfx::Image(1, 1), gfx::Image(2, 1)), std::invalid_argument);
}

TEST(ImageDiff, VisualizationMarksDifferences) {
  gfx::Image a(2, 1, {200, 200, 200, 255});
  gfx::Image b = a;
  b.pixel(1, 0)[2] = 201;  // off by one: yellow
  const gfx::Image v = gfx::diff_visualization(a, b);
  EXPECT_EQ(v.pixel(1, 0)[0], 255);
  EXPECT_EQ(v.pixel(1, 0)[1], 247);
  EXPECT_EQ(v.pixel(1, 0)[2], 0);
  EXPECT_EQ(v.pixel(0, 0)[0], v.pixel(0, 0)[1]);  // equal: grey
  EXPECT_LT(v.pixel(0, 0)[0], 64);
  b.pixel(0, 0)[0] = 0;  // off by 200: red
  EXPECT_EQ(gfx::diff_visualization(a, b).pixel(0, 0)[1], 0);
}

}  // namespace
