// O(N) neighbour search: a uniform cell list (cell size = search radius) and a full neighbour
// list in compressed-row form, each pair stored from both sides. Built in parallel and in a
// fixed order (cells, then particle index), so the sums over neighbours are the same whatever
// the thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/particles.h"

namespace csph {

struct NeighborList {
  std::vector<int> offset;  // size n + 1; neighbours of i are index[offset[i] .. offset[i+1])
  std::vector<int> index;
  std::size_t pairs() const { return index.size(); }
  std::size_t capacity_bytes() const { return csph::capacity_bytes(offset) + csph::capacity_bytes(index); }
};

struct NeighborFilter {
  bool same_body_only = false;  // CSPH: kernel sums within a body only
  bool include_self = false;    // the ring kernel's self term (other points of the own ring)
};

class CellList {
 public:
  // Sorts the points into cells of size `radius`.
  void build(const std::vector<Vec2>& x, double radius);
  // How far points may have moved since `build`, each (a Verlet skin): searches widen their
  // reach over the cells by twice this, distance tests use the current positions.
  void set_drift(double d) { drift_ = d; }
  std::size_t capacity_bytes() const {
    return csph::capacity_bytes(cell_start_) + csph::capacity_bytes(sorted_) + csph::capacity_bytes(cell_of_);
  }
  // Every j with |x_i − x_j| < radius (and the filter), for every i.
  void neighbors(const std::vector<Vec2>& x, const std::vector<int>& body, NeighborFilter f,
                 NeighborList& out) const;
  // As above, restricted to the subset `active` (flags), across bodies only, for contact.
  void cross_body_neighbors(const std::vector<Vec2>& x, const std::vector<int>& body,
                            const std::vector<unsigned char>& active, double radius,
                            NeighborList& out) const;
  // The points in cell order (row by row of cells, then particle index), and for point i the
  // ranges [k0, k1) of that order covering the cells within `radius` (plus twice the drift) of
  // its own, one range per row of cells: the candidates of every search here, and of loops that
  // keep a copy of their fields in cell order and read it sequentially. `radius` may exceed the
  // cells' size: the reach widens.
  const std::vector<int>& order() const { return sorted_; }
  template <class Range>
  void for_each_row_near(int i, double radius, Range&& f) const {
    const int c = cell_of_[i];
    const int cx = c % ncx_, cy = c / ncx_;
    const int reach = std::max(1, int(std::ceil((radius + 2.0 * drift_) * inv_cell_)));
    const int gx0 = std::max(0, cx - reach), gx1 = std::min(ncx_ - 1, cx + reach);
    for (int gy = std::max(0, cy - reach); gy <= std::min(ncy_ - 1, cy + reach); ++gy)
      f(cell_start_[gy * ncx_ + gx0], cell_start_[gy * ncx_ + gx1 + 1]);
  }

 private:
  template <class Accept>
  void for_each_candidate(const std::vector<Vec2>& x, int i, double radius2, Accept&& acc) const;

  double drift_ = 0.0;
  double radius_ = 0.0, x0_ = 0.0, y0_ = 0.0, inv_cell_ = 0.0;
  int ncx_ = 0, ncy_ = 0;
  std::vector<int> cell_start_;  // size ncells + 1
  std::vector<int> sorted_;      // particle indices ordered by cell
  std::vector<int> cell_of_;
};

}  // namespace csph
