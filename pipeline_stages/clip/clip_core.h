// Clip stage core: homogeneous clipping, perspective divide, viewport
// transform and the snap to fixed point.
//
// Fidelity note (as Mesa 22.3's draw module feeding llvmpipe, measured in
// pipeline_stages/MESA_RULES.md sections 1 and 4): a vertex is tested
// against -w <= x, y, z <= w with unordered compares (NaN is outside); a
// triangle entirely outside one plane is dropped, one entirely inside all
// planes passes untouched, any other is clipped Sutherland-Hodgman style,
// plane by plane in Mesa's order, interpolating every attribute linearly in
// clip space from the vertex nearer the plane, and fanned out as
// (v[i-1], v[i], v[0]). A triangle with a NaN or infinite plane distance
// is dropped. Where Mesa would go wrong (an intersection parameter that
// underflows and leaves a vertex behind the eye), the triangle is clipped
// again in double precision instead. Window coordinates are computed in gallium's y-down space
// (fused multiply-add for original vertices, as llvmpipe's JIT on an FMA
// CPU, separate roundings for clipper-made ones) and snapped with
// round-to-nearest-even; so every snapped position is the one llvmpipe
// rasterizes.
//
// What-if: `guard_band` > 1 clips x and y only beyond guard_band * w, as
// hardware with a guard band does; the rasterizer's scissor then removes
// what lies outside the viewport. Window coordinates must stay within
// +-kGuardBandPixels, which keeps the setup's 64-bit edge functions exact
// (see setup_core.h); the guard band is narrowed to respect it.
#pragma once

#include <cstdint>

#include "common/cpu.h"
#include "common/render_state.h"
#include "common/vertex.h"

namespace gfx {

// Largest |window coordinate| a vertex may have after clipping, in pixels.
inline constexpr float kGuardBandPixels = 1 << 21;
// Largest viewport and window, as Mesa's MAX_VIEWPORT_WIDTH/HEIGHT.
inline constexpr int kMaxViewportSize = 16384;

struct ClipStats {
  uint64_t trivially_accepted = 0;
  uint64_t trivially_rejected = 0;
  uint64_t clipped = 0;            // needed at least one plane
  uint64_t dropped_nonfinite = 0;  // NaN or Inf coordinates
  uint64_t dropped_degenerate = 0; // nothing left after clipping
};

// A clipped polygon: up to 3 + 6 vertices (one per plane).
struct ClipPolygon {
  static constexpr int kMax = 9;
  ClipVertex v[kMax];
  int count = 0;
};

class ClipCore {
 public:
  // guard_band: 1 clips x, y exactly (Mesa); > 1 widens the x/y planes.
  void set_viewport(const ViewportState& vp, int surface_height, float guard_band = 1.0f);
  // Use fused multiply-add for the viewport transform of original vertices
  // (llvmpipe does on a CPU with FMA). Default: whatever this CPU has.
  void set_fused_viewport(bool fused) { fused_ = fused; }

  // Clips a triangle; the result is a convex polygon (0 or >= 3 vertices).
  // Triangulate it with (v[i-1], v[i], v[0]) for i = 2 .. count-1.
  void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     ClipPolygon& out);
  // Clips a line; false when nothing is left.
  bool clip_line(const ClipVertex& a, const ClipVertex& b, ClipVertex& oa, ClipVertex& ob);
  // A point survives only inside the view volume.
  bool point_visible(const ClipVertex& a);

  WindowVertex to_window(const ClipVertex& v) const;
  // Whether a vertex lies outside some clip plane.
  bool needs_clipping(const ClipVertex& v) const { return outcode(v.clip) != 0; }

  ClipStats& stats() { return stats_; }
  const ClipStats& stats() const { return stats_; }

 private:
  uint32_t outcode(const Vec4& p) const;
  // Sutherland-Hodgman over the planes in `any`; false when dropped.
  bool clip_planes(uint32_t any, ClipPolygon& poly, bool precise);
  float plane_distance(int plane, const Vec4& p) const;

  float scale_[3], translate_[3];
  int surface_height_ = 0;
  float guard_x_ = 1.0f, guard_y_ = 1.0f;
  bool fused_ = cpu_has_fma();
  ClipStats stats_;
};

}  // namespace gfx
