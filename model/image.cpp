#include "image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

namespace gfx {
namespace {

// libpng reports errors by longjmp. The functions that call setjmp below
// hold only plain C data, so a longjmp out of libpng skips no destructor;
// the C++ callers turn the failure into an exception.
struct PngMessage {
  char text[256] = "";
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* out = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(out->text, sizeof out->text, "%s", msg);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};

std::runtime_error file_error(const std::string& path, const char* what, const char* detail) {
  return std::runtime_error(path + ": " + what + (detail && *detail ? std::string(": ") + detail : ""));
}

// Returns false with `msg` filled on a libpng error.
bool png_write_rows(FILE* file, const Image& image, PngMessage& msg) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &msg, on_png_error, on_png_warning);
  if (!png) {
    std::snprintf(msg.text, sizeof msg.text, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  // Level 1 with the SUB filter: a frame writes in a few ms and frames of
  // flat-shaded scenes still compress well.
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (uint32_t y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct PngReadState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  png_uint_32 width = 0, height = 0;
  PngMessage msg;
};

// Reads the header and sets up conversion of any colour type and depth to
// RGBA8 (palette and low-bit grey expanded, 16-bit stripped, grey copied to
// RGB, opaque alpha added). No gamma transform: stored values stay as stored.
bool png_read_header(FILE* file, PngReadState& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_init_io(s.png, file);
  png_set_user_limits(s.png, 1u << 16, 1u << 16);
  png_read_info(s.png, s.info);
  int depth = 0, color = 0;
  png_get_IHDR(s.png, s.info, &s.width, &s.height, &depth, &color, nullptr, nullptr, nullptr);
  png_set_expand(s.png);
  png_set_strip_16(s.png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(s.png);
  png_set_add_alpha(s.png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  if (png_get_rowbytes(s.png, s.info) != size_t{s.width} * 4) {
    std::snprintf(s.msg.text, sizeof s.msg.text, "cannot convert this PNG to RGBA8");
    return false;
  }
  return true;
}

bool png_read_pixels(PngReadState& s, png_bytepp rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_read_image(s.png, rows);
  png_read_end(s.png, nullptr);
  return true;
}

void check_buffer(const Image& im, const char* which) {
  if (im.rgba.size() != size_t{im.width} * im.height * 4)
    throw std::invalid_argument(std::string("compare_images: image ") + which + " holds " +
                                std::to_string(im.rgba.size()) + " bytes, not " +
                                std::to_string(im.width) + "x" + std::to_string(im.height) + "x4");
}

void check_same_size(const Image& a, const Image& b) {
  check_buffer(a, "a");
  check_buffer(b, "b");
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("compare_images: sizes differ: " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                std::to_string(b.height));
}

}  // namespace

Image::Image(uint32_t w, uint32_t h, std::array<uint8_t, 4> fill) : width(w), height(h) {
  rgba.resize(size_t{w} * h * 4);
  for (size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], fill.data(), 4);
}

void flip_rows(Image& image) {
  const size_t row = image.row_bytes();
  for (uint32_t top = 0, bottom = image.height; top + 1 < bottom; ++top) {
    --bottom;
    std::swap_ranges(image.rgba.begin() + top * row, image.rgba.begin() + (top + 1) * row,
                     image.rgba.begin() + bottom * row);
  }
}

Image image_from_bottom_up(uint32_t width, uint32_t height, const uint8_t* rgba) {
  Image im;
  im.width = width;
  im.height = height;
  im.rgba.resize(size_t{width} * height * 4);
  const size_t row = im.row_bytes();
  for (uint32_t y = 0; y < height; ++y)
    std::memcpy(im.rgba.data() + y * row, rgba + size_t{height - 1 - y} * row, row);
  return im;
}

void write_png(const std::string& path, const Image& image) {
  if (image.width == 0 || image.height == 0 || image.rgba.size() != size_t{image.width} * image.height * 4)
    throw std::runtime_error(path + ": cannot write a PNG of " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " pixels from " +
                             std::to_string(image.rgba.size()) + " bytes");
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) throw file_error(path, "cannot write", std::strerror(errno));
  PngMessage msg;
  if (!png_write_rows(file.get(), image, msg)) throw file_error(path, "cannot write PNG", msg.text);
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    throw file_error(path, "cannot write", std::strerror(errno));
  if (std::fclose(file.release()) != 0) throw file_error(path, "cannot write", std::strerror(errno));
}

Image read_png(const std::string& path) {
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw file_error(path, "cannot open", std::strerror(errno));
  png_byte signature[8] = {};
  const size_t got = std::fread(signature, 1, sizeof signature, file.get());
  if (got != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0)
    throw file_error(path, "not a PNG file", got == 0 ? "empty or unreadable" : "bad signature");
  std::rewind(file.get());

  PngReadState s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s.msg, on_png_error, on_png_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  struct Destroy {
    PngReadState& s;
    ~Destroy() { png_destroy_read_struct(&s.png, &s.info, nullptr); }
  } destroy{s};
  if (!s.png || !s.info) throw file_error(path, "cannot read PNG", "out of memory");
  if (!png_read_header(file.get(), s)) throw file_error(path, "bad PNG", s.msg.text);

  Image im;
  im.width = s.width;
  im.height = s.height;
  im.rgba.resize(size_t{s.width} * s.height * 4);
  std::vector<png_bytep> rows(s.height);
  for (uint32_t y = 0; y < s.height; ++y) rows[y] = im.pixel(0, y);
  if (!png_read_pixels(s, rows.data())) throw file_error(path, "bad PNG", s.msg.text);
  return im;
}

ImageDiff compare_images(const Image& a, const Image& b) {
  check_same_size(a, b);
  ImageDiff d;
  d.pixels = uint64_t{a.width} * a.height;
  uint64_t sum_sq_rgb = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    bool differs = false, differs_rgb = false;
    for (int c = 0; c < 4; ++c) {
      const int diff = std::abs(int{a.rgba[i + c]} - int{b.rgba[i + c]});
      ++d.histogram[c][diff];
      d.max_abs_diff_channel[c] = std::max(d.max_abs_diff_channel[c], diff);
      if (diff != 0) {
        differs = true;
        if (c < 3) differs_rgb = true;
      }
      if (c < 3) sum_sq_rgb += uint64_t(diff * diff);
    }
    d.differing_pixels += differs;
    d.differing_pixels_rgb += differs_rgb;
  }
  d.max_abs_diff = *std::max_element(d.max_abs_diff_channel.begin(), d.max_abs_diff_channel.end());
  const double samples = 3.0 * double(d.pixels);
  d.rmse = samples > 0 ? std::sqrt(double(sum_sq_rgb) / samples) : 0.0;
  d.psnr_db = d.rmse > 0 ? 20.0 * std::log10(255.0 / d.rmse) : std::numeric_limits<double>::infinity();
  return d;
}

Image diff_visualization(const Image& a, const Image& b) {
  check_same_size(a, b);
  Image out;
  out.width = a.width;
  out.height = a.height;
  out.rgba.resize(a.rgba.size());
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int diff = 0;
    for (int c = 0; c < 4; ++c) diff = std::max(diff, std::abs(int{a.rgba[i + c]} - int{b.rgba[i + c]}));
    uint8_t* o = &out.rgba[i];
    if (diff == 0) {
      const int luma = (77 * a.rgba[i] + 150 * a.rgba[i + 1] + 29 * a.rgba[i + 2]) >> 8;
      o[0] = o[1] = o[2] = uint8_t(luma / 4);
    } else {
      o[0] = 255;
      o[1] = uint8_t(255 - std::min(255, diff * 8));
      o[2] = 0;
    }
    o[3] = 255;
  }
  return out;
}

}  // namespace gfx
