#include "dda_raster.h"

namespace gfx {
namespace {

__int128 floor_div128(__int128 n, __int128 d) {  // d > 0
  const __int128 q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
__int128 ceil_div128(__int128 n, __int128 d) { return -floor_div128(-n, d); }

// The constant of edge e without the fill bias: setup subtracts one where
// the edge does not own the samples exactly on it (make_edge in
// setup_core.cpp: a horizontal edge, a = 0, with b = x_from - x_to, is owned
// under bottom_left when it runs towards larger x, b < 0).
__int128 raw_c(const EdgeFunction& e, FillConvention fill) {
  const bool owned = e.a > 0 || (e.a == 0 && (fill == FillConvention::BottomLeft ? e.b < 0 : e.b > 0));
  return static_cast<__int128>(e.c) + (owned ? 0 : 1);
}

// Where edges p and q meet, if they do at a lattice point.
bool meet(const EdgeFunction& p, const EdgeFunction& q, FillConvention fill, int64_t& x, int64_t& y) {
  const __int128 cp = raw_c(p, fill), cq = raw_c(q, fill);
  const __int128 det = static_cast<__int128>(p.a) * q.b - static_cast<__int128>(q.a) * p.b;
  if (det == 0) return false;
  const __int128 nx = -cp * q.b + cq * p.b, ny = -static_cast<__int128>(p.a) * cq + static_cast<__int128>(q.a) * cp;
  if (nx % det != 0 || ny % det != 0) return false;
  x = static_cast<int64_t>(nx / det);
  y = static_cast<int64_t>(ny / det);
  return true;
}

}  // namespace

bool line_ends(const SetupTriangle& t, FillConvention fill, LineEnds& out) {
  // Corners q0..q3, edge k from q[k] to q[k+1] (setup_core.cpp setup_line):
  // x-major: (X1, Y1 - h), (X2, Y2 - h), (X2, Y2 + h), (X1, Y1 + h);
  // y-major: (X1 - h, Y1), (X2 - h, Y2), (X2 + h, Y2), (X1 + h, Y1).
  int64_t qx[4], qy[4];
  for (int k = 0; k < 4; ++k)
    if (!meet(t.edge[(k + 3) % 4], t.edge[k], fill, qx[k], qy[k])) return false;
  out.x_major = qx[3] == qx[0];
  if (out.x_major) {
    out.x1 = qx[0];
    out.x2 = qx[1];
    out.y1 = (qy[0] + qy[3]) / 2;
    out.y2 = (qy[1] + qy[2]) / 2;
    out.width = static_cast<int>((qy[3] - qy[0]) / kFixedOne);
  } else {
    out.y1 = qy[0];
    out.y2 = qy[1];
    out.x1 = (qx[0] + qx[3]) / 2;
    out.x2 = (qx[1] + qx[2]) / 2;
    out.width = static_cast<int>((qx[3] - qx[0]) / kFixedOne);
  }
  return out.width >= 1;
}

void DdaLineRaster::walk(const LineEnds& e, const PixelRect& bounds) {
  // Along the major axis u, across it v; pixels are (u, v) or (v, u).
  int64_t u1 = e.x_major ? e.x1 : e.y1, v1 = e.x_major ? e.y1 : e.x1;
  int64_t u2 = e.x_major ? e.x2 : e.y2, v2 = e.x_major ? e.y2 : e.x2;
  if (u1 > u2) {
    std::swap(u1, u2);
    std::swap(v1, v2);
  }
  const int64_t du = u2 - u1, dv = v2 - v1;
  // The columns of the lecture's loop, within the bounding box.
  const int64_t first = std::max<int64_t>(-floor_div(-u1, kFixedOne), e.x_major ? bounds.x0 : bounds.y0);
  const int64_t last = std::min<int64_t>(floor_div(u2, kFixedOne), (e.x_major ? bounds.x1 : bounds.y1) - 1);
  const int64_t half_width = static_cast<int64_t>(kFixedOne / 2) * e.width;
  for (int64_t u = first; u <= last; ++u) {
    // Line at the pixel centre: v1 + (256 u - u1) dv / du; the w pixels
    // whose centres are in [v - w/2, v + w/2).
    __int128 start;
    if (du == 0) {
      start = ceil_div128(static_cast<__int128>(v1) - half_width, kFixedOne);
    } else {
      const __int128 n = static_cast<__int128>(v1) * du + static_cast<__int128>(u * kFixedOne - u1) * dv;
      start = ceil_div128(n - static_cast<__int128>(half_width) * du, static_cast<__int128>(kFixedOne) * du);
    }
    for (int i = 0; i < e.width; ++i) {
      const int64_t v = static_cast<int64_t>(start) + i;
      const int64_t px = e.x_major ? u : v, py = e.x_major ? v : u;
      ++stats_.pixels;
      if (px < bounds.x0 || px >= bounds.x1 || py < bounds.y0 || py >= bounds.y1) continue;
      const int x = static_cast<int>(px), y = static_cast<int>(py);
      const int bx = floor4(x), by = floor4(y);
      pixels_.push_back({bx, by, static_cast<CoverageMask>(1u << ((y - by) * 4 + (x - bx)))});
    }
  }
}

}  // namespace gfx
