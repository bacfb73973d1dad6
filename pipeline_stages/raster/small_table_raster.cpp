#include "small_table_raster.h"

#include <map>
#include <mutex>
#include <tuple>

namespace gfx {
namespace {

// Lattice positions of one cell along an axis of `pixels` box pixels.
struct CellRange {
  int64_t lo, hi;
};
CellRange cell_range(int k, int index_bits, int pixels) {
  const int64_t size = kFixedOne >> index_bits;
  return {std::max<int64_t>(k * size, 1), std::min<int64_t>((k + 1) * size - 1, kFixedOne * (pixels + 1) - 1)};
}

// Which box pixels the edge from a vertex in cell (fx, fy) to one in cell
// (tx, ty) keeps for every pair of positions in them. E(P) = (yt - yf)(Px - xf)
// + (xf - xt)(Py - yf) is multilinear in the four coordinates (the xf*yf terms
// cancel), so its extremes over the two boxes are at their corners; for a
// fixed start corner it is linear in the end, whose extremes are per axis.
SmallTable::Entry edge_entry(const CellRange& fx, const CellRange& fy, const CellRange& tx, const CellRange& ty,
                             int w, int h) {
  SmallTable::Entry e;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const int64_t px = kFixedOne * (i + 1), py = kFixedOne * (j + 1);
      int64_t lo = INT64_MAX, hi = INT64_MIN;
      for (const int64_t xf : {fx.lo, fx.hi}) {
        for (const int64_t yf : {fy.lo, fy.hi}) {
          const int64_t u = px - xf, v = py - yf, k = xf * v - yf * u;
          // E = yt * u - xt * v + k
          const int64_t ymin = u >= 0 ? ty.lo * u : ty.hi * u, ymax = u >= 0 ? ty.hi * u : ty.lo * u;
          const int64_t xmin = v >= 0 ? -tx.hi * v : -tx.lo * v, xmax = v >= 0 ? -tx.lo * v : -tx.hi * v;
          lo = std::min(lo, ymin + xmin + k);
          hi = std::max(hi, ymax + xmax + k);
        }
      }
      const uint64_t bit = uint64_t{1} << (j * w + i);
      if (lo >= 1) e.in |= bit;
      if (hi <= -1) e.out |= bit;
    }
  }
  return e;
}

}  // namespace

SmallTable::SmallTable(const SmallTableShape& s)
    : w_(s.w), h_(s.h), index_bits_(s.index_bits), cells_x_((s.w + 1) << s.index_bits),
      cells_y_((s.h + 1) << s.index_bits) {
  const int n = cells();
  edges_.resize(static_cast<size_t>(n) * n);
  std::vector<CellRange> xs, ys;
  for (int k = 0; k < cells_x_; ++k) xs.push_back(cell_range(k, s.index_bits, s.w));
  for (int k = 0; k < cells_y_; ++k) ys.push_back(cell_range(k, s.index_bits, s.h));
  for (int from = 0; from < n; ++from)
    for (int to = 0; to < n; ++to)
      edges_[static_cast<size_t>(from) * n + to] =
          edge_entry(xs[from % cells_x_], ys[from / cells_x_], xs[to % cells_x_], ys[to / cells_x_], s.w, s.h);
}

std::shared_ptr<const SmallTable> SmallTable::shared(const SmallTableShape& s) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int>, std::shared_ptr<const SmallTable>> built;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& table = built[{s.w, s.h, s.index_bits}];
  if (!table) table = std::make_shared<const SmallTable>(s);
  return table;
}

uint64_t SmallTable::entries(bool per_triangle) const {
  const uint64_t n = static_cast<uint64_t>(cells());
  return per_triangle ? n * n * n : n * n;
}

uint64_t SmallTable::entry_bytes() const { return 2 * ((static_cast<uint64_t>(w_ * h_) + 7) / 8); }

uint64_t SmallTable::box_mask() const {
  const int bits = w_ * h_;
  return bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
}

bool triangle_vertices(const SetupTriangle& t, int64_t x[3], int64_t y[3]) {
  if (t.num_edges != 3) return false;
  // Edge k runs from vertex k to k + 1: a = y[k+1] - y[k], b = x[k] - x[k+1],
  // c = -a x[k] - b y[k], less one where the edge does not own its samples.
  // Away from horizontal edges that is a <= 0 whatever the fill convention,
  // so solve at the vertex between two edges that are not horizontal (a
  // triangle has at most one that is).
  int k = 0;
  while (k < 3 && (t.edge[(k + 2) % 3].a == 0 || t.edge[k].a == 0)) ++k;
  if (k == 3) return false;
  const EdgeFunction &p = t.edge[(k + 2) % 3], &q = t.edge[k];
  const __int128 cp = p.c + (p.a > 0 ? 0 : 1), cq = q.c + (q.a > 0 ? 0 : 1);
  const __int128 det = static_cast<__int128>(p.a) * q.b - static_cast<__int128>(q.a) * p.b;
  if (det == 0) return false;
  const __int128 nx = -cp * q.b + cq * p.b, ny = -static_cast<__int128>(p.a) * cq + static_cast<__int128>(q.a) * cp;
  if (nx % det != 0 || ny % det != 0) return false;
  x[k] = static_cast<int64_t>(nx / det);
  y[k] = static_cast<int64_t>(ny / det);
  for (int i = 1; i < 3; ++i) {
    const int from = (k + i - 1) % 3, to = (k + i) % 3;
    x[to] = x[from] - t.edge[from].b;
    y[to] = y[from] + t.edge[from].a;
  }
  return true;
}

bool SmallTableRaster::look_up(const SetupTriangle& t, Lookup& l) {
  int64_t x[3], y[3];
  if (!triangle_vertices(t, x, y)) return false;
  const SmallTableShape& s = shape_;
  const int64_t min_x = std::min({x[0], x[1], x[2]}), max_x = std::max({x[0], x[1], x[2]});
  const int64_t min_y = std::min({y[0], y[1], y[2]}), max_y = std::max({y[0], y[1], y[2]});
  // First and last pixel whose sample lies in the extent.
  const int64_t bx = -floor_div(-min_x, kFixedOne), by = -floor_div(-min_y, kFixedOne);
  if (floor_div(max_x, kFixedOne) - bx + 1 > s.w || floor_div(max_y, kFixedOne) - by + 1 > s.h) return false;
  const int64_t ox = (bx - 1) * kFixedOne, oy = (by - 1) * kFixedOne;
  int cell[3];
  for (int i = 0; i < 3; ++i) cell[i] = table_->cell(x[i] - ox, y[i] - oy);
  uint64_t in = table_->box_mask(), out = 0;
  for (int i = 0; i < 3; ++i) {
    const SmallTable::Entry& e = table_->edge(cell[i], cell[(i + 1) % 3]);
    in &= e.in;
    out |= e.out;
  }
  const uint64_t reads = s.per_triangle ? 1 : 3;
  ++stats_.lookups;
  stats_.reads += reads;
  stats_.bytes_read += reads * table_->entry_bytes();
  l.bx = static_cast<int>(bx);
  l.by = static_cast<int>(by);
  l.in = in;
  l.uncertain = table_->box_mask() & ~(in | out);
  return true;
}

CoverageMask SmallTableRaster::gather(uint64_t box_bits, int bx, int by, int block_x, int block_y) const {
  const int w = shape_.w, h = shape_.h;
  const uint64_t row_mask = (uint64_t{1} << w) - 1;
  const int shift = bx - block_x;  // box column i is block column i + shift
  unsigned m = 0;
  for (int row = 0; row < 4; ++row) {
    const int j = block_y + row - by;
    if (j < 0 || j >= h) continue;
    const uint64_t bits = (box_bits >> (j * w)) & row_mask;
    const uint64_t cols = shift >= 0 ? bits << shift : bits >> -shift;
    m |= static_cast<unsigned>(cols & 0xF) << (row * 4);
  }
  return static_cast<CoverageMask>(m);
}

}  // namespace gfx
