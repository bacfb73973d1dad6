// Clip stage core: homogeneous clipping, perspective divide and viewport
// transform.
//
// Fidelity note: triangles and lines are clipped against the near and far
// planes always, and against a guard band in x and y, so that only the rare
// primitive whose window coordinates would leave the rasterizer's exact
// fixed-point range is cut; the rasterizer then scissors to the viewport.
// The guard band keeps every window coordinate within +-kGuardBandPixels,
// which keeps the setup's 64-bit edge functions exact (see setup_core.h).
// New vertices interpolate all attributes linearly in clip space (which is
// perspective-correct). Points are kept only when inside the view volume
// (GL 1.5 section 2.12). A primitive with any non-finite clip coordinate
// is dropped and counted, never rasterized.
#pragma once

#include <cstdint>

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
  uint64_t dropped_degenerate = 0; // nothing left after clipping (w <= 0)
};

// A clipped polygon: up to 3 + 6 vertices (one per plane).
struct ClipPolygon {
  static constexpr int kMax = 9;
  ClipVertex v[kMax];
  int count = 0;
};

class ClipCore {
 public:
  void set_viewport(const ViewportState& vp);

  // Clips a triangle; the result is a convex polygon (0 or >= 3 vertices),
  // in the input's winding.
  void clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     ClipPolygon& out);
  // Clips a line; false when nothing is left.
  bool clip_line(const ClipVertex& a, const ClipVertex& b, ClipVertex& oa, ClipVertex& ob);
  // A point survives only inside the view volume.
  bool point_visible(const ClipVertex& a);

  WindowVertex to_window(const ClipVertex& v) const;

  ClipStats& stats() { return stats_; }
  const ClipStats& stats() const { return stats_; }

 private:
  uint32_t outcode(const Vec4& p) const;
  float plane_distance(int plane, const Vec4& p) const;

  ViewportState vp_;
  float scale_[3], translate_[3];
  // Guard band planes in NDC: x in [gx_min, gx_max], y in [gy_min, gy_max].
  float gx_min_, gx_max_, gy_min_, gy_max_;
  ClipStats stats_;
};

}  // namespace gfx
