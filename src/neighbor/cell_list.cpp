// Cell-list neighbour search (see cell_list.h).
#include "neighbor/cell_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace csph {

namespace {

// Sizes the list's index to `count` entries. Growing it by resize would double its capacity
// (libstdc++): a list rebuilt with a few more pairs than the last then held twice the memory it
// needs (the ball-plate's, 277 bytes a particle instead of 154). Reallocated with 1/16
// headroom instead, so that small growth does not reallocate at every rebuild.
void size_index(NeighborList& out, std::size_t count) {
  if (count > out.index.capacity()) {
    std::vector<int>().swap(out.index);  // the old entries are overwritten anyway: no copy
    out.index.reserve(count + count / 16);
  }
  out.index.resize(count);
}

}  // namespace

void CellList::build(const std::vector<Vec2>& x, double radius) {
  const int n = int(x.size());
  radius_ = radius;
  drift_ = 0.0;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (int i = 0; i < n; ++i) {
    xmin = std::min(xmin, x[i][0]);
    xmax = std::max(xmax, x[i][0]);
    ymin = std::min(ymin, x[i][1]);
    ymax = std::max(ymax, x[i][1]);
  }
  if (n == 0) xmin = xmax = ymin = ymax = 0.0;
  if (!std::isfinite(xmin + xmax + ymin + ymax))
    throw std::runtime_error("neighbour search: a particle position is not finite");
  // Cells of at least the search radius; coarser if the domain would need far more cells than
  // there are particles (a body flying away must not make the grid explode).
  // The cell a hair wider than the radius (1e-9), so that a search at the radius itself reaches
  // one cell each way with a plain ceil, far from round-off, and a search a hair wider reaches two
  // (for_each_row_near): no fudge in the reach, no pair missed.
  double cell = radius * (1.0 + 1e-9);
  const double area = (xmax - xmin + cell) * (ymax - ymin + cell);
  const double max_cells = 4.0 * n + 1024.0;
  if (area / (cell * cell) > max_cells) cell = std::sqrt(area / max_cells);
  inv_cell_ = 1.0 / cell;
  x0_ = xmin;
  y0_ = ymin;
  ncx_ = int((xmax - xmin) * inv_cell_) + 1;
  ncy_ = int((ymax - ymin) * inv_cell_) + 1;
  const int ncell = ncx_ * ncy_;
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int cx = std::min(ncx_ - 1, int((x[i][0] - x0_) * inv_cell_));
    const int cy = std::min(ncy_ - 1, int((x[i][1] - y0_) * inv_cell_));
    cell_of_[i] = cy * ncx_ + cx;
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = i;
}

template <class Accept>
void CellList::for_each_candidate(const std::vector<Vec2>& x, int i, double radius2,
                                  Accept&& acc) const {
  const Vec2 xi = x[i];
  for_each_row_near(i, std::sqrt(radius2), [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const int j = sorted_[k];
      if ((xi - x[j]).squaredNorm() < radius2) acc(j);
    }
  });
}

void CellList::neighbors(const std::vector<Vec2>& x, const std::vector<int>& body,
                         NeighborFilter f, NeighborList& out) const {
  const int n = int(x.size());
  const double r2 = radius_ * radius_;
  out.offset.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    for_each_candidate(x, i, r2, [&](int j) {
      if (j == i ? f.include_self : (!f.same_body_only || body[j] == body[i])) ++count;
    });
    out.offset[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  size_index(out, std::size_t(out.offset[n]));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int k = out.offset[i];
    for_each_candidate(x, i, r2, [&](int j) {
      if (j == i ? f.include_self : (!f.same_body_only || body[j] == body[i])) out.index[k++] = j;
    });
    // Ascending neighbour index: the same order whatever the cell layout, and kinder to caches.
    std::sort(out.index.begin() + out.offset[i], out.index.begin() + out.offset[i + 1]);
  }
}

void CellList::cross_body_neighbors(const std::vector<Vec2>& x, const std::vector<int>& body,
                                    const std::vector<unsigned char>& active, double radius,
                                    NeighborList& out) const {
  const int n = int(x.size());
  const double r2 = radius * radius;
  out.offset.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    if (active[i])
      for_each_candidate(x, i, r2, [&](int j) {
        if (active[j] && body[j] != body[i]) ++count;
      });
    out.offset[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  size_index(out, std::size_t(out.offset[n]));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    int k = out.offset[i];
    for_each_candidate(x, i, r2, [&](int j) {
      if (active[j] && body[j] != body[i]) out.index[k++] = j;
    });
    std::sort(out.index.begin() + out.offset[i], out.index.begin() + out.offset[i + 1]);
  }
}

}  // namespace csph
