#include "aa/point_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "aa/sample_coverage.h"
#include "common/draw_rects.h"
#include "common/unorm.h"
#include "raster/raster_core.h"

namespace gfx {
namespace {

float eval(const AttribPlane& p, float x, float y) { return p.dady * y + (p.dadx * x + p.a0); }

void shade_at(const SetupTriangle& t, float x, float y, uint8_t* rgba) {
  if (t.flat) {
    std::memcpy(rgba, t.flat_rgba, 4);
    return;
  }
  const float rw = 1.0f / eval(t.inv_w, x, y);
  for (int i = 0; i < 4; ++i) rgba[i] = float_to_unorm8(eval(t.color_over_w[i], x, y) * rw);
}

int align_down4(int v) { return v >= 0 ? v & ~3 : -((-v + 3) & ~3); }

}  // namespace

void PointSampler::configure(const SamplePattern& p, AaFilter f, double scale, FillConvention fill,
                             bool shade_per_sample) {
  pattern_ = p;
  ox_.clear();
  oy_.clear();
  for (const SampleOffset& o : p.at) {
    ox_.push_back(static_cast<float>(o.x) / kSampleUnit);
    oy_.push_back(static_cast<float>(o.y) / kSampleUnit);
  }
  taps_ = resolve_taps(p, f, scale);
  box_ = is_own_pixel_box(taps_, p.count());
  fill_ = fill;
  per_sample_ = shade_per_sample;
  slots_ = 4 * ((p.count() + 3) / 4);
}

uint64_t PointSampler::buffer_bytes(int width, int rows, int samples) {
  return static_cast<uint64_t>(width) * rows * (4 * ((samples + 3) / 4)) * 4;
}

void PointSampler::resize(int width, int rows, int row0, uint8_t* color, uint32_t* depth) {
  width_ = width;
  rows_ = rows;
  row0_ = row0;
  const uint64_t bytes = buffer_bytes(width, rows, pattern_.count());
  if (!color) {
    own_color_.assign(bytes, 0);
    color = own_color_.data();
  } else {
    std::memset(color, 0, bytes);
  }
  if (!depth) {
    own_depth_.assign(bytes / 4, kDepthMax);
    depth = own_depth_.data();
  } else {
    std::fill(depth, depth + bytes / 4, kDepthMax);
  }
  // Each pixel's slots as a 4-wide column of rows: pixel i's sample s is at
  // (s % 4, i * slots / 4 + s / 4).
  const int tall = static_cast<int>(static_cast<uint64_t>(width) * rows * (slots_ / 4));
  color_ = {4, tall, 16, color};
  depth_ = {4, tall, 4, depth};
}

void PointSampler::draw_pixel(const AaPrim& p, const SampleCoverage& cov, int px, int py, bool inside,
                              TouchedBlock& tb) {
  const SetupTriangle& t = p.t;
  const int n = pattern_.count();
  const int base_row = static_cast<int>(pixel_index(px, py)) * (slots_ / 4);
  ++stats_.pixels_visited;
  if (!inside) {
    ++stats_.pixels_partial;
    stats_.samples_tested += static_cast<uint64_t>(n);
  }
  bool shaded_pixel = false;
  uint8_t pixel_rgba[4];
  for (int first = 0; first < n; first += 16) {
    const int count = std::min(16, n - first);
    FragmentBlock b;
    b.x = 0;
    b.y = base_row + first / 4;
    b.mask = inside ? static_cast<CoverageMask>(count >= 16 ? 0xFFFFu : (1u << count) - 1)
                    : cov.mask16(px, py, first, count);
    if (b.mask == 0) continue;
    const int covered = popcount16(b.mask);
    stats_.samples_covered += static_cast<uint64_t>(covered);
    if (p.depth.test_enabled) {
      for (int k = 0; k < count; ++k)
        if (b.mask & (1u << k))
          b.depth[k] = float_to_depth24(eval(t.z, static_cast<float>(px) + ox_[first + k], static_cast<float>(py) + oy_[first + k]));
      depth_core_.test(b, depth_);
      tb.depth_accessed = true;
      stats_.depth_tested += static_cast<uint64_t>(covered);
      const int passed = popcount16(b.mask);
      stats_.depth_passed += static_cast<uint64_t>(passed);
      if (p.depth.write_mask) stats_.depth_writes += static_cast<uint64_t>(passed);
      if (b.mask == 0) continue;
    }
    const int live = popcount16(b.mask);
    if (per_sample_ && !t.flat) {
      b.uniform = false;
      for (int k = 0; k < count; ++k)
        if (b.mask & (1u << k))
          shade_at(t, static_cast<float>(px) + ox_[first + k], static_cast<float>(py) + oy_[first + k], b.rgba[k]);
      stats_.shaded += static_cast<uint64_t>(live);
    } else {
      if (!shaded_pixel) {
        shade_at(t, static_cast<float>(px), static_cast<float>(py), pixel_rgba);
        shaded_pixel = true;
        stats_.shaded += per_sample_ ? 0 : 1;
      }
      if (per_sample_) stats_.shaded += static_cast<uint64_t>(live);  // flat: one colour, still one per sample
      b.uniform = true;
      std::memcpy(b.rgba[0], pixel_rgba, 4);
    }
    rop_.write(b, color_);
    tb.color_written = true;
    stats_.color_writes += static_cast<uint64_t>(live);
    if (p.blend.enabled) stats_.blended += static_cast<uint64_t>(live);
  }
}

void PointSampler::draw(const AaPrim& p) {
  touches_.clear();
  const SetupTriangle& t = p.t;
  PixelRect r = intersect(t.bounds, p.rect);
  r = intersect(r, PixelRect{0, row0_, width_, row0_ + rows_});
  if (r.empty()) return;
  ++stats_.prims;
  depth_core_.set_state(p.depth);
  rop_.set_state(p.blend);
  const SampleCoverage cov(t, pattern_, fill_);
  for (int by = align_down4(r.y0); by < r.y1; by += 4) {
    for (int bx = align_down4(r.x0); bx < r.x1; bx += 4) {
      const int x0 = std::max(bx, r.x0), x1 = std::min(bx + 4, r.x1);
      const int y0 = std::max(by, r.y0), y1 = std::min(by + 4, r.y1);
      const SampleCoverage::Cover bc = cov.classify(x0, y0, x1 - x0, y1 - y0);
      if (bc == SampleCoverage::Cover::Out) continue;
      TouchedBlock tb{bx, by, false, false};
      for (int py = y0; py < y1; ++py)
        for (int px = x0; px < x1; ++px) {
          bool inside = bc == SampleCoverage::Cover::In;
          if (!inside) {
            const SampleCoverage::Cover pc = cov.classify(px, py, 1, 1);
            if (pc == SampleCoverage::Cover::Out) continue;
            inside = pc == SampleCoverage::Cover::In;
          }
          draw_pixel(p, cov, px, py, inside, tb);
        }
      if (record_touches_ && (tb.color_written || tb.depth_accessed)) touches_.push_back(tb);
    }
  }
}

void PointSampler::clear(const AaClear& c) {
  const PixelRect r = intersect(c.rect, PixelRect{0, row0_, width_, row0_ + rows_});
  if (r.empty() || (!c.color && !c.depth)) return;
  const int n = pattern_.count();
  const bool all_channels = c.color_mask[0] && c.color_mask[1] && c.color_mask[2] && c.color_mask[3];
  uint32_t packed;
  std::memcpy(&packed, c.rgba, 4);
  for (int py = r.y0; py < r.y1; ++py)
    for (int px = r.x0; px < r.x1; ++px) {
      const size_t first = static_cast<size_t>(pixel_index(px, py)) * slots_;
      if (c.color) {
        uint8_t* d = color_.data + first * 4;
        for (int s = 0; s < n; ++s, d += 4) {
          if (all_channels) {
            std::memcpy(d, &packed, 4);
          } else {
            for (int i = 0; i < 4; ++i)
              if (c.color_mask[i]) d[i] = c.rgba[i];
          }
        }
      }
      if (c.depth) {
        uint32_t* z = depth_.data + first;
        for (int s = 0; s < n; ++s) z[s] = (z[s] & ~kDepthMax) | c.depth24;
      }
      stats_.samples_cleared += static_cast<uint64_t>(n);
    }
}

void PointSampler::resolve(const ColorSurface& out) {
  const int n = pattern_.count();
  const int y_end = std::min(row0_ + rows_, out.height);
  const int x_end = std::min(width_, out.width);
  for (int py = row0_; py < y_end; ++py) {
    for (int px = 0; px < x_end; ++px) {
      uint8_t* o = out.pixel(px, py);
      ++stats_.pixels_resolved;
      if (box_) {
        const uint8_t* s = color_.data + static_cast<size_t>(pixel_index(px, py)) * slots_ * 4;
        uint32_t sum[4] = {0, 0, 0, 0};
        for (int k = 0; k < n; ++k)
          for (int i = 0; i < 4; ++i) sum[i] += s[4 * k + i];
        for (int i = 0; i < 4; ++i) o[i] = static_cast<uint8_t>((sum[i] + static_cast<uint32_t>(n) / 2) / static_cast<uint32_t>(n));
        stats_.resolve_taps += static_cast<uint64_t>(n);
        continue;
      }
      float acc[4] = {0, 0, 0, 0}, wsum = 0;
      for (const ResolveTap& tap : taps_) {
        const int qx = px + tap.dx, qy = py + tap.dy;
        if (qx < 0 || qx >= width_ || qy < row0_ || qy >= row0_ + rows_) continue;
        const uint8_t* s = color_.data + (static_cast<size_t>(pixel_index(qx, qy)) * slots_ + tap.sample) * 4;
        for (int i = 0; i < 4; ++i) acc[i] += tap.weight * s[i];
        wsum += tap.weight;
        ++stats_.resolve_taps;
      }
      for (int i = 0; i < 4; ++i) {
        const float v = wsum > 0 ? acc[i] / wsum : 0.0f;
        o[i] = static_cast<uint8_t>(std::clamp(std::nearbyint(v), 0.0f, 255.0f));
      }
    }
  }
}

}  // namespace gfx
