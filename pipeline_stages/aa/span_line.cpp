#include "aa/span_line.h"

#include <algorithm>
#include <cmath>

#include "aa/blend_float.h"
#include "depth/depth_core.h"

namespace gfx {
namespace {

constexpr double kDepthEps = 1.0 / (1 << 26);

// The depth test on d = new - old, continuous with a tolerance for equality.
bool depth_passes(GLenum func, double d) {
  const int sign = d < -kDepthEps ? -1 : d > kDepthEps ? 1 : 0;
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return sign < 0;
    case GL_EQUAL: return sign == 0;
    case GL_LEQUAL: return sign <= 0;
    case GL_GREATER: return sign > 0;
    case GL_NOTEQUAL: return sign != 0;
    case GL_GEQUAL: return sign >= 0;
    default: return true;
  }
}

float crossing_weight(const LineCrossing& c, const Span& s) {
  const double gu = c.gu - s.gu, gv = c.gv - s.gv;
  const double n = gu * gu + gv * gv;
  return n > 0 ? static_cast<float>(gu * gu / n) : 1.0f;
}

}  // namespace

void LineColor::at(double u, float* rgba) const {
  const double den = c + d * u;
  const double inv = den != 0 ? 1.0 / den : 0.0;
  for (int i = 0; i < 4; ++i) rgba[i] = static_cast<float>((a[i] + b[i] * u) * inv);
}

LineColor LineColor::constant(const float* rgba) {
  LineColor l;
  for (int i = 0; i < 4; ++i) l.a[i] = rgba[i];
  return l;
}

LineColor LineColor::linear(double u0, const float* v0, double u1, const float* v1) {
  LineColor l;
  const double du = u1 - u0;
  for (int i = 0; i < 4; ++i) {
    const double slope = du > 0 ? (v1[i] - v0[i]) / du : 0.0;
    l.a[i] = static_cast<float>(v0[i] - slope * u0);
    l.b[i] = static_cast<float>(slope);
  }
  return l;
}

void SpanLine::reset(double begin, double end) {
  begin_ = begin;
  end_ = end;
  spans_.clear();
  Span s{};
  s.u0 = begin;
  s.color_id = s.depth_id = 0;
  s.w = 1;
  s.z0 = 1;
  s.dz = 0;
  s.gu = s.gv = 0;
  spans_.push_back(s);
}

void SpanLine::emit(const LineCrossing& c, const Span& old, double q0, double q1, bool pass, float w,
                    uint32_t& next_id) {
  if (!(q1 > q0)) return;
  Span p = old;
  p.u0 = q0;
  p.w = w;
  if (pass) {
    if (c.writes_depth) {
      p.z0 = c.z0;
      p.dz = c.dz;
      p.gu = c.gu;
      p.gv = c.gv;
      p.depth_id = c.content;
    }
    if (c.writes_color && !c.combine) {
      p.color = c.color;
      p.color_id = c.content;
    } else if (c.writes_color) {
      float n0[4], n1[4], o0[4], o1[4];
      c.color.at(q0, n0);
      c.color.at(q1, n1);
      old.color.at(q0, o0);
      old.color.at(q1, o1);
      blend_float(c.blend, n0, o0);
      blend_float(c.blend, n1, o1);
      p.color = LineColor::linear(q0, o0, q1, o1);
      p.color_id = next_id++;
    }
  }
  if (!pieces_.empty() && pieces_.back().color_id == p.color_id && pieces_.back().depth_id == p.depth_id) return;
  pieces_.push_back(p);
}

void SpanLine::insert(const LineCrossing& c, uint32_t& next_id, AaStats& stats) {
  const double lo = std::max(c.lo, begin_), hi = std::min(c.hi, end_);
  if (!(lo < hi)) return;
  ++stats.span_inserts;
  // The last span starting at or before lo.
  size_t i = static_cast<size_t>(
                 std::upper_bound(spans_.begin(), spans_.end(), lo, [](double u, const Span& s) { return u < s.u0; }) -
                 spans_.begin()) - 1;
  pieces_.clear();
  if (spans_[i].u0 < lo) pieces_.push_back(spans_[i]);
  bool last_pass = false;
  size_t k = i;
  for (; k < spans_.size() && spans_[k].u0 < hi; ++k) {
    const Span& s = spans_[k];
    const double p0 = std::max(lo, s.u0), p1 = std::min(hi, span_end(k));
    ++stats.span_pieces;
    double split = p1;
    bool pass_a = true, pass_b = true;
    if (c.depth_test) {
      const double d0 = (c.z0 - s.z0) + (c.dz - s.dz) * p0, d1 = (c.z0 - s.z0) + (c.dz - s.dz) * p1;
      if ((d0 < -kDepthEps && d1 > kDepthEps) || (d0 > kDepthEps && d1 < -kDepthEps)) {
        split = p0 + (p1 - p0) * d0 / (d0 - d1);
        if (!(split > p0 && split < p1)) split = p1;
      }
      const auto mid = [&](double a, double b) { return (c.z0 - s.z0) + (c.dz - s.dz) * (0.5 * (a + b)); };
      pass_a = depth_passes(c.depth_func, mid(p0, split));
      pass_b = depth_passes(c.depth_func, mid(split, p1));
    }
    emit(c, s, p0, split, pass_a, (p0 == lo && pass_a) ? c.w_lo : s.w, next_id);
    last_pass = pass_a;
    if (split < p1) {
      emit(c, s, split, p1, pass_b, crossing_weight(c, s), next_id);
      last_pass = pass_b;
    }
  }
  const Span& last = spans_[k - 1];
  if (span_end(k - 1) > hi) {
    Span after = last;
    after.u0 = hi;
    after.w = last_pass ? c.w_hi : last.w;
    if (pieces_.empty() || pieces_.back().color_id != after.color_id || pieces_.back().depth_id != after.depth_id)
      pieces_.push_back(after);
  } else if (k < spans_.size() && last_pass) {
    spans_[k].w = c.w_hi;
  }
  spans_.erase(spans_.begin() + static_cast<std::ptrdiff_t>(i), spans_.begin() + static_cast<std::ptrdiff_t>(k));
  spans_.insert(spans_.begin() + static_cast<std::ptrdiff_t>(i), pieces_.begin(), pieces_.end());
}

}  // namespace gfx
