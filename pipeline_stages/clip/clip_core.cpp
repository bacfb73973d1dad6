#include "clip_core.h"

#include <cmath>

namespace gfx {
namespace {

enum Plane { kNear, kFar, kLeft, kRight, kBottom, kTop, kNumPlanes };

bool finite4(const Vec4& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

Vec4 lerp(const Vec4& a, const Vec4& b, float t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t};
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  return {lerp(a.clip, b.clip, t), lerp(a.front_color, b.front_color, t),
          lerp(a.back_color, b.back_color, t), lerp(a.texcoord, b.texcoord, t)};
}

}  // namespace

void ClipCore::set_viewport(const ViewportState& vp) {
  vp_ = vp;
  scale_[0] = vp.width * 0.5f;
  scale_[1] = vp.height * 0.5f;
  scale_[2] = static_cast<float>((vp.far_val - vp.near_val) * 0.5);
  translate_[0] = vp.x + vp.width * 0.5f;
  translate_[1] = vp.y + vp.height * 0.5f;
  translate_[2] = static_cast<float>((vp.far_val + vp.near_val) * 0.5);
  // window = ndc * scale + translate must stay within +-kGuardBandPixels.
  const auto band = [](float s, float t, float& lo, float& hi) {
    if (s <= 0.0f) {  // empty viewport: anything but the centre is out
      lo = -1.0f;
      hi = 1.0f;
      return;
    }
    lo = (-kGuardBandPixels - t) / s;
    hi = (kGuardBandPixels - t) / s;
  };
  band(scale_[0], translate_[0], gx_min_, gx_max_);
  band(scale_[1], translate_[1], gy_min_, gy_max_);
}

float ClipCore::plane_distance(int plane, const Vec4& p) const {
  switch (plane) {
    case kNear: return p.z + p.w;
    case kFar: return p.w - p.z;
    case kLeft: return p.x - gx_min_ * p.w;
    case kRight: return gx_max_ * p.w - p.x;
    case kBottom: return p.y - gy_min_ * p.w;
    default: return gy_max_ * p.w - p.y;
  }
}

uint32_t ClipCore::outcode(const Vec4& p) const {
  uint32_t code = 0;
  for (int k = 0; k < kNumPlanes; ++k)
    if (plane_distance(k, p) < 0.0f) code |= 1u << k;
  return code;
}

void ClipCore::clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                             ClipPolygon& out) {
  out.count = 0;
  if (!finite4(a.clip) || !finite4(b.clip) || !finite4(c.clip)) {
    ++stats_.dropped_nonfinite;
    return;
  }
  const uint32_t ca = outcode(a.clip), cb = outcode(b.clip), cc = outcode(c.clip);
  if (ca & cb & cc) {
    ++stats_.trivially_rejected;
    return;
  }
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  out.count = 3;
  const uint32_t any = ca | cb | cc;
  if (any == 0) {
    ++stats_.trivially_accepted;
    return;
  }
  ++stats_.clipped;
  ClipPolygon tmp;
  ClipPolygon* src = &out;
  ClipPolygon* dst = &tmp;
  for (int k = 0; k < kNumPlanes; ++k) {
    if (!(any & (1u << k))) continue;
    dst->count = 0;
    for (int i = 0; i < src->count; ++i) {
      const ClipVertex& p = src->v[i];
      const ClipVertex& q = src->v[(i + 1) % src->count];
      const float dp = plane_distance(k, p.clip), dq = plane_distance(k, q.clip);
      if (dp >= 0.0f) dst->v[dst->count++] = p;
      if ((dp >= 0.0f) != (dq >= 0.0f)) {
        // Interpolate from the inside vertex so that an edge shared by two
        // triangles gets the same new vertex whichever way it is walked.
        const bool p_in = dp >= 0.0f;
        const ClipVertex& in = p_in ? p : q;
        const ClipVertex& outv = p_in ? q : p;
        const float din = p_in ? dp : dq, dout = p_in ? dq : dp;
        dst->v[dst->count++] = lerp(in, outv, din / (din - dout));
      }
    }
    std::swap(src, dst);
    if (src->count < 3) {
      out.count = 0;
      ++stats_.dropped_degenerate;
      return;
    }
  }
  if (src != &out) out = *src;
  for (int i = 0; i < out.count; ++i) {
    if (!(out.v[i].clip.w > 0.0f)) {
      out.count = 0;
      ++stats_.dropped_degenerate;
      return;
    }
  }
}

bool ClipCore::clip_line(const ClipVertex& a, const ClipVertex& b, ClipVertex& oa, ClipVertex& ob) {
  if (!finite4(a.clip) || !finite4(b.clip)) {
    ++stats_.dropped_nonfinite;
    return false;
  }
  const uint32_t ca = outcode(a.clip), cb = outcode(b.clip);
  if (ca & cb) {
    ++stats_.trivially_rejected;
    return false;
  }
  if ((ca | cb) == 0) {
    ++stats_.trivially_accepted;
    oa = a;
    ob = b;
    return true;
  }
  ++stats_.clipped;
  float t0 = 0.0f, t1 = 1.0f;
  for (int k = 0; k < kNumPlanes; ++k) {
    const float da = plane_distance(k, a.clip), db = plane_distance(k, b.clip);
    if (da < 0.0f && db < 0.0f) return false;
    if (da < 0.0f) t0 = std::max(t0, da / (da - db));
    if (db < 0.0f) t1 = std::min(t1, da / (da - db));
  }
  if (t0 > t1) {
    ++stats_.dropped_degenerate;
    return false;
  }
  oa = t0 > 0.0f ? lerp(a, b, t0) : a;
  ob = t1 < 1.0f ? lerp(a, b, t1) : b;
  if (!(oa.clip.w > 0.0f) || !(ob.clip.w > 0.0f)) {
    ++stats_.dropped_degenerate;
    return false;
  }
  return true;
}

bool ClipCore::point_visible(const ClipVertex& a) {
  const Vec4& p = a.clip;
  if (!finite4(p)) {
    ++stats_.dropped_nonfinite;
    return false;
  }
  const bool inside = p.w > 0.0f && -p.w <= p.x && p.x <= p.w && -p.w <= p.y && p.y <= p.w &&
                      -p.w <= p.z && p.z <= p.w;
  if (!inside) ++stats_.trivially_rejected;
  return inside;
}

WindowVertex ClipCore::to_window(const ClipVertex& v) const {
  const float inv_w = 1.0f / v.clip.w;
  WindowVertex w;
  w.x = v.clip.x * inv_w * scale_[0] + translate_[0];
  w.y = v.clip.y * inv_w * scale_[1] + translate_[1];
  w.z = v.clip.z * inv_w * scale_[2] + translate_[2];
  w.inv_w = inv_w;
  w.front_color = v.front_color;
  w.back_color = v.back_color;
  w.texcoord = v.texcoord;
  return w;
}

}  // namespace gfx
