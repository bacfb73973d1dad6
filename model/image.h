// RGBA8 images as the display shows them (top scanline first), their PNG
// files, and pixel-by-pixel comparison of two images.
//
// The comparison is what the accuracy tests and reports need: how many pixels
// differ, by how much per channel (max and histogram), and RMSE/PSNR. RMSE and
// PSNR are computed over the R, G and B channels only (alpha is not seen on a
// display); counts, maxima and histograms cover all four channels.
// PNG files are written deterministically (IHDR, IDAT, IEND only: no time or
// text chunks) with fast zlib settings; reading accepts any PNG libpng
// decodes and converts it to RGBA8 without gamma correction, so raw stored
// values compare as stored.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gfx {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, row 0 = top scanline

  Image() = default;
  // A width x height image filled with one colour.
  Image(uint32_t w, uint32_t h, std::array<uint8_t, 4> fill = {0, 0, 0, 0});

  size_t row_bytes() const { return size_t{width} * 4; }
  uint8_t* pixel(uint32_t x, uint32_t y) { return rgba.data() + (size_t{y} * width + x) * 4; }
  const uint8_t* pixel(uint32_t x, uint32_t y) const {
    return rgba.data() + (size_t{y} * width + x) * 4;
  }
  bool operator==(const Image& o) const = default;
};

// Reverses the row order in place (bottom-up <-> top-first).
void flip_rows(Image& image);
// Copies a bottom-up buffer (GL's row order: row 0 is the bottom scanline)
// of width * height RGBA8 pixels into a top-first Image.
Image image_from_bottom_up(uint32_t width, uint32_t height, const uint8_t* rgba);

// Throws std::runtime_error naming `path` when the file cannot be written.
void write_png(const std::string& path, const Image& image);
// Throws std::runtime_error naming `path` for a missing, unreadable or
// malformed file.
Image read_png(const std::string& path);

struct ImageDiff {
  uint64_t pixels = 0;             // width * height
  uint64_t differing_pixels = 0;   // pixels with any of R, G, B, A different
  uint64_t differing_pixels_rgb = 0;  // pixels with R, G or B different
  int max_abs_diff = 0;            // over all four channels
  std::array<int, 4> max_abs_diff_channel{};  // R, G, B, A
  // histogram[c][d]: pixels whose channel c differs by exactly d (d = 0: equal).
  std::array<std::array<uint64_t, 256>, 4> histogram{};
  double rmse = 0;     // over R, G, B samples, in 0..255 units
  double psnr_db = 0;  // 20 log10(255 / rmse); +infinity when rmse is 0
  bool identical() const { return differing_pixels == 0; }
};

// Throws std::invalid_argument when the sizes differ or an image's buffer
// does not hold width * height * 4 bytes.
ImageDiff compare_images(const Image& a, const Image& b);

// Same size as the inputs: equal pixels as a dimmed grey copy of `a` (for
// context), differing pixels from yellow (off by 1) to red (off by 32 or
// more, largest channel difference), alpha 255 everywhere.
Image diff_visualization(const Image& a, const Image& b);

}  // namespace gfx
