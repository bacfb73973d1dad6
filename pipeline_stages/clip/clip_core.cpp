#include "clip_core.h"

#include <algorithm>
#include <cmath>

namespace gfx {
namespace {

enum Plane { kRight, kLeft, kTop, kBottom, kNear, kFar, kNumPlanes };

bool finite4(const Vec4& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

Vec4 lerp(const Vec4& out, const Vec4& in, float t) {
  return {out.x + t * (in.x - out.x), out.y + t * (in.y - out.y), out.z + t * (in.z - out.z),
          out.w + t * (in.w - out.w)};
}

// The new vertex `out + t * (in - out)`, every attribute alike.
ClipVertex lerp(const ClipVertex& out, const ClipVertex& in, float t) {
  ClipVertex v{lerp(out.clip, in.clip, t), lerp(out.front_color, in.front_color, t),
               lerp(out.back_color, in.back_color, t), lerp(out.texcoord, in.texcoord, t)};
  v.generated = true;
  return v;
}

// The same in double, for the rare triangle whose float intersection
// underflows (see clip_triangle).
float lerp_d(float out, float in, double t) {
  return static_cast<float>(static_cast<double>(out) + t * (static_cast<double>(in) - out));
}
Vec4 lerp_d(const Vec4& o, const Vec4& i, double t) {
  return {lerp_d(o.x, i.x, t), lerp_d(o.y, i.y, t), lerp_d(o.z, i.z, t), lerp_d(o.w, i.w, t)};
}
ClipVertex lerp_d(const ClipVertex& out, const ClipVertex& in, double t) {
  ClipVertex v{lerp_d(out.clip, in.clip, t), lerp_d(out.front_color, in.front_color, t),
               lerp_d(out.back_color, in.back_color, t), lerp_d(out.texcoord, in.texcoord, t)};
  v.generated = true;
  return v;
}

// Round to nearest, ties to even (cvtps2dq), saturating instead of UB.
// A NaN (w = 0 at the origin: 0 * 1/0) has no integer; it snaps to 0, and
// the vertex is marked non-finite so that its primitive is dropped.
int64_t snap_fixed(float window_coord) {
  const float v = std::nearbyint((window_coord - 0.5f) * 256.0f);
  if (std::isnan(v)) return 0;
  return static_cast<int64_t>(std::clamp(v, -2.0e9f, 2.0e9f));
}

}  // namespace

void ClipCore::set_viewport(const ViewportState& vp, int surface_height, float guard_band) {
  surface_height_ = surface_height;
  // Mesa's _mesa_get_viewport_xform, then the y inversion for a window
  // system buffer (st_atom_viewport.c), all in float.
  const float half_w = vp.width / 2.0f, half_h = vp.height / 2.0f;
  scale_[0] = half_w;
  translate_[0] = half_w + static_cast<float>(vp.x);
  scale_[1] = -half_h;
  translate_[1] = static_cast<float>(surface_height) - (half_h + static_cast<float>(vp.y));
  const float n = static_cast<float>(vp.near_val), f = static_cast<float>(vp.far_val);
  scale_[2] = (f - n) / 2.0f;
  translate_[2] = n + scale_[2];
  // The guard band may not let window coordinates leave +-kGuardBandPixels.
  const auto limit = [&](float half, float centre) {
    if (half <= 0.0f) return 1.0f;
    const float room = (kGuardBandPixels - std::fabs(centre)) / half;
    return std::max(1.0f, std::min(guard_band, room));
  };
  guard_x_ = limit(std::fabs(scale_[0]), translate_[0]);
  guard_y_ = limit(std::fabs(scale_[1]), translate_[1]);
}

// Mesa's dot4 of the position with the plane, left to right, so that NaN
// and infinity propagate as there (0 * Inf is NaN).
float ClipCore::plane_distance(int plane, const Vec4& p) const {
  float px = 0, py = 0, pz = 0, pw = 1;
  switch (plane) {
    case kRight: px = -1; pw = guard_x_; break;
    case kLeft: px = 1; pw = guard_x_; break;
    case kTop: py = -1; pw = guard_y_; break;
    case kBottom: py = 1; pw = guard_y_; break;
    case kNear: pz = 1; break;
    default: pz = -1; break;
  }
  return ((p.x * px + p.y * py) + p.z * pz) + p.w * pw;
}

uint32_t ClipCore::outcode(const Vec4& p) const {
  // Unordered compares: a NaN coordinate is outside.
  uint32_t code = 0;
  if (!(p.x <= guard_x_ * p.w)) code |= 1u << kRight;
  if (!(0.0f <= p.x + guard_x_ * p.w)) code |= 1u << kLeft;
  if (!(p.y <= guard_y_ * p.w)) code |= 1u << kTop;
  if (!(0.0f <= p.y + guard_y_ * p.w)) code |= 1u << kBottom;
  if (!(0.0f <= p.z + p.w)) code |= 1u << kNear;
  if (!(p.z <= p.w)) code |= 1u << kFar;
  return code;
}

void ClipCore::clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                             ClipPolygon& out) {
  out.count = 0;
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
  if (!clip_planes(any, out, false)) return;
  // A plane distance so far below the other that t underflowed (FTZ) leaves
  // a vertex behind the eye, whose window position would be mirrored (Mesa
  // draws that garbage). Such a triangle is clipped again in double, and
  // dropped if that does not help either.
  const auto behind_eye = [&] {
    for (int i = 0; i < out.count; ++i)
      if (!(out.v[i].clip.w > 0.0f)) return true;
    return false;
  };
  if (!behind_eye()) return;
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  out.count = 3;
  if (!clip_planes(any, out, true)) return;
  if (behind_eye()) {
    out.count = 0;
    ++stats_.dropped_degenerate;
  }
}

bool ClipCore::clip_planes(uint32_t any, ClipPolygon& out, bool precise) {
  ClipPolygon tmp;
  ClipPolygon* src = &out;
  ClipPolygon* dst = &tmp;
  for (int k = 0; k < kNumPlanes; ++k) {
    if (!(any & (1u << k))) continue;
    dst->count = 0;
    const ClipVertex* prev = &src->v[0];
    float dp_prev = plane_distance(k, prev->clip);
    for (int i = 1; i <= src->count; ++i) {
      const ClipVertex* cur = &src->v[i % src->count];
      const float dp = plane_distance(k, cur->clip);
      if (!std::isfinite(dp) || !std::isfinite(dp_prev)) {
        out.count = 0;
        ++stats_.dropped_nonfinite;
        return false;
      }
      bool crossing;
      if (dp_prev >= 0.0f) {
        dst->v[dst->count++] = *prev;
        crossing = dp < 0.0f;
      } else {
        crossing = !(dp < 0.0f);
      }
      if (crossing) {
        // Interpolate from the vertex nearer the plane, as Mesa does.
        const bool cur_near = dp < 0.0f ? -dp < dp_prev : !(-dp_prev < dp);
        const ClipVertex& o = cur_near ? *cur : *prev;
        const ClipVertex& in = cur_near ? *prev : *cur;
        if (precise) {
          const double denom = static_cast<double>(dp) - dp_prev;
          dst->v[dst->count++] = lerp_d(o, in, cur_near ? dp / denom : -dp_prev / denom);
        } else {
          const float denom = dp - dp_prev;
          dst->v[dst->count++] = lerp(o, in, cur_near ? dp / denom : -dp_prev / denom);
        }
      }
      prev = cur;
      dp_prev = dp;
    }
    std::swap(src, dst);
    if (src->count < 3) {
      out.count = 0;
      ++stats_.dropped_degenerate;
      return false;
    }
  }
  if (src != &out) out = *src;
  return true;
}

bool ClipCore::clip_line(const ClipVertex& a, const ClipVertex& b, ClipVertex& oa, ClipVertex& ob) {
  const uint32_t ca = outcode(a.clip), cb = outcode(b.clip);
  if (ca & cb) {
    ++stats_.trivially_rejected;
    return false;
  }
  oa = a;
  ob = b;
  if ((ca | cb) == 0) {
    ++stats_.trivially_accepted;
    return true;
  }
  ++stats_.clipped;
  float t0 = 0.0f, t1 = 0.0f;
  for (int k = 0; k < kNumPlanes; ++k) {
    if (!((ca | cb) & (1u << k))) continue;
    const float d0 = plane_distance(k, a.clip), d1 = plane_distance(k, b.clip);
    if (!std::isfinite(d0) || !std::isfinite(d1)) {
      ++stats_.dropped_nonfinite;
      return false;
    }
    if (d0 < 0.0f && d1 < 0.0f) {
      ++stats_.dropped_degenerate;
      return false;
    }
    if (d1 < 0.0f) t1 = std::max(t1, d1 / (d1 - d0));
    if (d0 < 0.0f) t0 = std::max(t0, d0 / (d0 - d1));
  }
  if (t0 + t1 >= 1.0f) {
    ++stats_.dropped_degenerate;
    return false;
  }
  if (ca) oa = lerp(a, b, t0);
  if (cb) ob = lerp(b, a, t1);
  if (!(oa.clip.w > 0.0f) || !(ob.clip.w > 0.0f)) {  // see clip_triangle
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
  const bool inside = -p.w <= p.x && p.x <= p.w && -p.w <= p.y && p.y <= p.w && -p.w <= p.z && p.z <= p.w;
  if (!inside) ++stats_.trivially_rejected;
  return inside;
}

WindowVertex ClipCore::to_window(const ClipVertex& v) const {
  const float oow = 1.0f / v.clip.w;
  float xg, yg, z;
  if (fused_ && !v.generated) {
    xg = std::fma(v.clip.x * oow, scale_[0], translate_[0]);
    yg = std::fma(v.clip.y * oow, scale_[1], translate_[1]);
    z = std::fma(v.clip.z * oow, scale_[2], translate_[2]);
  } else {
    xg = (v.clip.x * oow) * scale_[0] + translate_[0];
    yg = (v.clip.y * oow) * scale_[1] + translate_[1];
    z = (v.clip.z * oow) * scale_[2] + translate_[2];
  }
  WindowVertex w;
  w.finite = std::isfinite(xg) && std::isfinite(yg) && std::fabs(xg) <= kGuardBandPixels &&
             std::fabs(yg) <= kGuardBandPixels;
  w.fx = snap_fixed(xg);
  w.fy = snap_fixed(yg);
  w.x = xg;
  w.y = yg;
  w.z = z;
  w.inv_w = oow;
  w.front_color = v.front_color;
  w.back_color = v.back_color;
  w.texcoord = v.texcoord;
  return w;
}

}  // namespace gfx
