#include "aa/line_sampler.h"

#include <algorithm>
#include <cmath>

#include "aa/sample_coverage.h"
#include "common/draw_rects.h"
#include "common/unorm.h"

namespace gfx {
namespace {

float quantise8(float v) { return std::nearbyint(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; }

// A plane along a line: value(u) = a + b u.
void along(const AttribPlane& p, bool horizontal, int v, float& a, float& b) {
  const float fv = static_cast<float>(v);
  a = horizontal ? p.dady * fv + p.a0 : p.dadx * fv + p.a0;
  b = horizontal ? p.dadx : p.dady;
}

}  // namespace

void LineSampler::configure(const AaOptions& o) {
  options_ = o;
  table_ = LineFilterTable(o.filter, o.filter_scale);
}

void LineSampler::resize(int width, int height) {
  width_ = width;
  height_ = height;
  h_.assign(static_cast<size_t>(width) * height, PassResult{});
  v_.assign(static_cast<size_t>(width) * height, PassResult{});
}

bool LineSampler::cross(const AaPrim& p, FillConvention fill, bool horizontal, int v, uint32_t content,
                        LineCrossing& out) {
  const SetupTriangle& t = p.t;
  const PixelRect r = intersect(t.bounds, p.rect);
  if (v < (horizontal ? r.y0 : r.x0) || v >= (horizontal ? r.y1 : r.x1)) return false;
  double lo = (horizontal ? p.rect.x0 : p.rect.y0) - 0.5, hi = (horizontal ? p.rect.x1 : p.rect.y1) - 0.5;
  float w_lo = 1, w_hi = 1;
  for (int k = 0; k < t.num_edges; ++k) {
    const EdgeFunction& e = t.edge[k];
    const int64_t A = horizontal ? e.a : e.b, B = horizontal ? e.b : e.a;
    const int64_t cv = B * (int64_t{v} << kSubpixelBits) + e.c;  // biased: inside when >= 0 on the pixel grid
    if (A == 0) {
      if (cv < 0) return false;
      continue;
    }
    const double raw = static_cast<double>(cv + 1 - (edge_owned(e, fill) ? 1 : 0));
    const double u = -raw / (static_cast<double>(A) * kFixedOne);
    const double a2 = static_cast<double>(A) * A, b2 = static_cast<double>(B) * B;
    const float w = static_cast<float>(a2 / (a2 + b2));
    if (A > 0 && u > lo) {
      lo = u;
      w_lo = w;
    } else if (A < 0 && u < hi) {
      hi = u;
      w_hi = w;
    }
  }
  if (!(lo < hi)) return false;
  out.lo = lo;
  out.hi = hi;
  out.w_lo = w_lo;
  out.w_hi = w_hi;
  out.content = content;
  if (t.flat) {
    const float c[4] = {t.flat_rgba[0] / 255.0f, t.flat_rgba[1] / 255.0f, t.flat_rgba[2] / 255.0f, t.flat_rgba[3] / 255.0f};
    out.color = LineColor::constant(c);
  } else {
    for (int i = 0; i < 4; ++i) along(t.color_over_w[i], horizontal, v, out.color.a[i], out.color.b[i]);
    along(t.inv_w, horizontal, v, out.color.c, out.color.d);
  }
  float za, zb;
  along(t.z, horizontal, v, za, zb);
  out.z0 = za;
  out.dz = zb;
  out.gu = horizontal ? t.z.dadx : t.z.dady;
  out.gv = horizontal ? t.z.dady : t.z.dadx;
  out.depth_test = p.depth.test_enabled;
  out.depth_func = p.depth.func;
  out.writes_depth = p.depth.test_enabled && p.depth.write_mask;
  const auto& m = p.blend.color_mask;
  out.writes_color = m[0] || m[1] || m[2] || m[3];
  out.combine = p.blend.enabled || !(m[0] && m[1] && m[2] && m[3]);
  out.blend = p.blend;
  return true;
}

bool LineSampler::cross(const AaClear& c, bool horizontal, int v, uint32_t content, LineCrossing& out) {
  const PixelRect& r = c.rect;
  if (r.empty() || v < (horizontal ? r.y0 : r.x0) || v >= (horizontal ? r.y1 : r.x1)) return false;
  out.lo = (horizontal ? r.x0 : r.y0) - 0.5;
  out.hi = (horizontal ? r.x1 : r.y1) - 0.5;
  out.w_lo = out.w_hi = 1;
  out.content = content;
  const float rgba[4] = {c.rgba[0] / 255.0f, c.rgba[1] / 255.0f, c.rgba[2] / 255.0f, c.rgba[3] / 255.0f};
  out.color = LineColor::constant(rgba);
  out.z0 = static_cast<double>(c.depth24) / kDepthMax;
  out.dz = 0;
  out.gu = out.gv = 0;
  out.depth_test = false;
  out.writes_depth = c.depth;
  out.writes_color = c.color;
  out.combine = !(c.color_mask[0] && c.color_mask[1] && c.color_mask[2] && c.color_mask[3]);
  out.blend = BlendState{};
  for (int i = 0; i < 4; ++i) out.blend.color_mask[i] = c.color_mask[i];
  return true;
}

void LineSampler::filter_line(const SpanLine& line, int count, PassResult* out, size_t stride, AaStats& stats) const {
  const double r = table_.radius();
  const std::vector<Span>& sp = line.spans();
  size_t first = 0;
  for (int i = 0; i < count; ++i) {
    const double f0 = std::max(i - r, line.begin()), f1 = std::min(i + r, line.end());
    while (first + 1 < sp.size() && sp[first + 1].u0 <= f0) ++first;
    double acc[4] = {0, 0, 0, 0}, weight = 0;
    for (size_t k = first; k < sp.size() && sp[k].u0 < f1; ++k) {
      const double p0 = std::max(sp[k].u0, f0), p1 = std::min(line.span_end(k), f1);
      if (!(p1 > p0)) continue;
      float c0[4], c1[4];
      sp[k].color.at(p0, c0);
      sp[k].color.at(p1, c1);
      const double t0 = p0 - i, t1 = p1 - i;
      const double m0 = table_.s0(t1) - table_.s0(t0), m1 = table_.s1(t1) - table_.s1(t0);
      for (int ch = 0; ch < 4; ++ch) {
        const double slope = (c1[ch] - c0[ch]) / (p1 - p0);
        acc[ch] += c0[ch] * m0 + slope * (m1 - t0 * m0);
      }
      ++stats.segments_filtered;
      if (k > 0 && sp[k].u0 > f0) {
        double delta = 1;
        if (options_.line_color_weight) {
          float before[4];
          sp[k - 1].color.at(sp[k].u0, before);
          delta = (std::fabs(before[0] - c0[0]) + std::fabs(before[1] - c0[1]) + std::fabs(before[2] - c0[2])) / 3.0;
        }
        weight += sp[k].w * table_.relative(sp[k].u0 - i) * delta;
        ++stats.crossings_weighed;
      }
    }
    const double norm = table_.s0(f1 - i) - table_.s0(f0 - i);
    PassResult& o = out[static_cast<size_t>(i) * stride];
    for (int ch = 0; ch < 4; ++ch) o.rgba[ch] = static_cast<float>(norm > 0 ? acc[ch] / norm : 0.0);
    o.weight = static_cast<float>(weight);
  }
  stats.line_pixels += static_cast<uint64_t>(count);
}

void LineSampler::pass(const AaFrame& frame, bool horizontal, std::vector<PassResult>& result, AaStats& stats) {
  const auto& cmds = frame.commands();
  const int lines = horizontal ? height_ : width_, along_count = horizontal ? width_ : height_;
  // Commands by the first line they cross; an active list in draw order.
  struct Item {
    int first, last;
    uint32_t index;
  };
  std::vector<Item> items;
  items.reserve(cmds.size());
  for (uint32_t i = 0; i < cmds.size(); ++i) {
    PixelRect r;
    if (const AaPrim* p = std::get_if<AaPrim>(&cmds[i])) r = intersect(p->t.bounds, p->rect);
    else r = std::get<AaClear>(cmds[i]).rect;
    if (r.empty()) continue;
    items.push_back({horizontal ? r.y0 : r.x0, (horizontal ? r.y1 : r.x1) - 1, i});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.first < b.first; });
  std::vector<Item> active;
  size_t next = 0;
  for (int v = 0; v < lines; ++v) {
    active.erase(std::remove_if(active.begin(), active.end(), [&](const Item& it) { return it.last < v; }), active.end());
    bool added = false;
    for (; next < items.size() && items[next].first <= v; ++next) {
      if (items[next].last >= v) {
        active.push_back(items[next]);
        added = true;
      }
    }
    if (added) std::sort(active.begin(), active.end(), [](const Item& a, const Item& b) { return a.index < b.index; });
    line_.reset(-0.5, along_count - 0.5);
    uint32_t next_id = static_cast<uint32_t>(cmds.size()) + 1;
    for (const Item& it : active) {
      LineCrossing lc;
      const auto& cmd = cmds[it.index];
      const bool crosses = std::holds_alternative<AaPrim>(cmd)
                               ? cross(std::get<AaPrim>(cmd), options_.fill, horizontal, v, it.index + 1, lc)
                               : cross(std::get<AaClear>(cmd), horizontal, v, it.index + 1, lc);
      if (crosses) line_.insert(lc, next_id, stats);
    }
    PassResult* row = horizontal ? &result[static_cast<size_t>(v) * width_] : &result[static_cast<size_t>(v)];
    filter_line(line_, along_count, row, horizontal ? 1 : static_cast<size_t>(width_), stats);
  }
}

float LineSampler::blend_share(float t) const {
  switch (options_.line_blend) {
    case LineBlend::Step: return t > 0.5f ? 1.0f : t < 0.5f ? 0.0f : 0.5f;
    case LineBlend::Linear: return t;
    default: {
      const float x = std::clamp((t - 0.5f) / static_cast<float>(options_.line_blend_width) + 0.5f, 0.0f, 1.0f);
      return x * x * (3 - 2 * x);
    }
  }
}

void LineSampler::render(const AaFrame& frame, const ColorSurface& out, AaStats& stats) {
  h_stats_ = v_stats_ = AaStats{};
  pass(frame, true, h_, h_stats_);
  // The horizontal pass's colours as the intermediate buffer stores them.
  for (PassResult& p : h_)
    for (float& c : p.rgba) c = quantise8(c);
  pass(frame, false, v_, v_stats_);
  for (const AaStats* p : {&h_stats_, &v_stats_}) {
    stats.span_inserts += p->span_inserts;
    stats.span_pieces += p->span_pieces;
    stats.segments_filtered += p->segments_filtered;
    stats.crossings_weighed += p->crossings_weighed;
    stats.line_pixels += p->line_pixels;
  }
  const int w = std::min(width_, out.width), h = std::min(height_, out.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PassResult& a = h_[static_cast<size_t>(y) * width_ + x];
      const PassResult& b = v_[static_cast<size_t>(y) * width_ + x];
      const float sum = a.weight + b.weight;
      const float s = blend_share(sum > 0 ? a.weight / sum : 0.5f);
      uint8_t* o = out.pixel(x, y);
      for (int i = 0; i < 4; ++i) o[i] = float_to_unorm8(std::max(0.0f, s * a.rgba[i] + (1 - s) * b.rgba[i]));
      ++stats.pixels_resolved;
    }
}

}  // namespace gfx
