// The cell list (neighbor/cell_list.h) against brute force (issue 34, item 7): for random points
// (fixed seeds) in a box, with points on the cells' borders, the neighbour pairs it finds within
// a radius are exactly the O(N²) set {(i, j): |x_i − x_j| < R} (the list's own strict "<",
// cell_list.cpp for_each_candidate), for the list's own radius and for wider and narrower
// searches, with and without the body filters, after the points have drifted, and on a grid
// coarsened for a sparse domain.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "neighbor/cell_list.h"

using namespace csph;

namespace {

using Pairs = std::set<std::pair<int, int>>;  // ordered (i, j), i's neighbour j

// `n` points uniform in [0, w] × [0, hgt], then `border` more on the lines of the cell lattice of
// size `cell` from the origin (x or y, or both, a whole multiple of the cell), some with a
// neighbour exactly `cell` away, some a rounding step either side of a line. A point at the
// origin makes the grid (cell_list.cpp build: its corner the smallest coordinates) start there,
// to a rounding step.
std::vector<Vec2> points(int n, int border, double w, double hgt, double cell, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, hgt);
  std::vector<Vec2> x{Vec2(0.0, 0.0)};
  for (int k = 0; k < n; ++k) x.emplace_back(ux(rng), uy(rng));
  const int mx = int(w / cell), my = int(hgt / cell);
  std::uniform_int_distribution<int> ix(0, mx), iy(0, my), kind(0, 5);
  for (int k = 0; k < border; ++k) {
    const double bx = ix(rng) * cell, by = iy(rng) * cell;
    switch (kind(rng)) {
      case 0: x.emplace_back(bx, uy(rng)); break;           // on a vertical border
      case 1: x.emplace_back(ux(rng), by); break;           // on a horizontal border
      case 2: x.emplace_back(bx, by); break;                // on a corner
      case 3:  // a pair exactly one cell apart across a border, and one just inside it
        x.emplace_back(bx, by);
        x.emplace_back(bx + cell, by);
        x.emplace_back(std::nextafter(bx + cell, 0.0), by);
        break;
      case 4:  // the same, vertically and diagonally
        x.emplace_back(bx, by);
        x.emplace_back(bx, by + cell);
        x.emplace_back(bx + cell / std::sqrt(2.0), by + cell / std::sqrt(2.0));
        break;
      default:  // just either side of a border
        x.emplace_back(std::nextafter(bx, -1.0), uy(rng));
        x.emplace_back(std::nextafter(bx, 1e9), uy(rng));
        break;
    }
  }
  return x;
}

Pairs brute(const std::vector<Vec2>& x, const std::vector<int>& body, double radius, bool same_only, bool cross_only,
            bool self) {
  Pairs p;
  const double r2 = radius * radius;
  for (int i = 0; i < int(x.size()); ++i)
    for (int j = 0; j < int(x.size()); ++j) {
      if (i == j) {
        if (self) p.insert({i, j});
        continue;
      }
      if (same_only && body[i] != body[j]) continue;
      if (cross_only && body[i] == body[j]) continue;
      if ((x[i] - x[j]).squaredNorm() < r2) p.insert({i, j});
    }
  return p;
}

Pairs listed(const NeighborList& nl, std::size_t n, bool& sorted) {
  Pairs p;
  sorted = nl.offset.size() == n + 1;
  for (std::size_t i = 0; i + 1 < nl.offset.size(); ++i)
    for (int q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
      p.insert({int(i), nl.index[q]});
      if (q > nl.offset[i] && nl.index[q - 1] >= nl.index[q]) sorted = false;  // ascending, no repeats
    }
  return p;
}

// The pairs of `a` not in `b`, as text (for the failure message).
std::string missing(const Pairs& a, const Pairs& b, const std::vector<Vec2>& x) {
  std::string s;
  int shown = 0;
  for (const auto& [i, j] : a)
    if (!b.count({i, j}) && shown++ < 5)
      s += " (" + std::to_string(i) + ", " + std::to_string(j) + ") at distance " +
           std::to_string((x[i] - x[j]).norm());
  return s;
}

}  // namespace

TEST_CASE("cell list: the neighbour pairs are exactly the brute-force set", "[unit][neighbor]") {
  // Radii with and without an exact binary representation; boxes a few cells to many cells wide.
  for (double radius : {0.1, 0.125, 0.37, 1.0 / 3.0}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const double w = 2.0 + 0.3 * seed, hgt = 1.5;
      std::vector<Vec2> x = points(400, 150, w, hgt, radius, seed);
      const std::size_t n = x.size();
      std::vector<int> body(n);
      std::mt19937 rng(seed + 100);
      for (auto& b : body) b = int(rng() % 3);
      CellList cells;
      cells.build(x, radius);
      bool sorted = false;
      NeighborList nl;
      // Every j within the radius, without and with i itself; same body only.
      for (int mode = 0; mode < 3; ++mode) {
        const NeighborFilter filter{mode == 2, mode == 1};
        cells.neighbors(x, body, filter, nl);
        const Pairs want = brute(x, body, radius, mode == 2, false, mode == 1), got = listed(nl, n, sorted);
        INFO("R = " << radius << ", seed " << seed << ", " << n << " points, filter mode " << mode << ": " << got.size()
                    << " pairs listed, " << want.size() << " by brute force; missing:" << missing(want, got, x)
                    << "; extra:" << missing(got, want, x));
        CHECK(got == want);
        CHECK(sorted);
      }
      // The contact's search: across bodies, among the active points, at radii narrower than the
      // cells and up to 2.6 times wider (the reach widens over more cells: for_each_row_near).
      std::vector<unsigned char> active(n);
      for (auto& a : active) a = (rng() % 4) != 0;
      for (double f : {0.5, 1.0, 1.5, 2.6}) {
        cells.cross_body_neighbors(x, body, active, f * radius, nl);
        Pairs want = brute(x, body, f * radius, false, true, false);
        for (auto it = want.begin(); it != want.end();)
          it = active[it->first] && active[it->second] ? std::next(it) : want.erase(it);
        const Pairs got = listed(nl, n, sorted);
        INFO("cross-body, R = " << radius << " × " << f << ", seed " << seed << ": " << got.size() << " listed, "
                                << want.size() << " by brute force; missing:" << missing(want, got, x));
        CHECK(got == want);
        CHECK(sorted);
      }
      // Drift: each point moved by `drift` in a random direction after the build, the searches
      // widened by set_drift (the Verlet skin: twice the drift, for two points moving towards each
      // other), distances tested at the moved positions.
      for (double df : {0.3, 0.6}) {
        const double drift = df * radius;
        std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
        std::vector<Vec2> moved = x;
        for (auto& p : moved) {
          const double a = angle(rng);
          p += drift * Vec2(std::cos(a), std::sin(a));
        }
        cells.set_drift(drift);
        cells.neighbors(moved, body, NeighborFilter{false, false}, nl);
        const Pairs want = brute(moved, body, radius, false, false, false), got = listed(nl, n, sorted);
        INFO("drifted by " << drift << ", R = " << radius << ", seed " << seed << ": missing:"
                           << missing(want, got, moved) << "; extra:" << missing(got, want, moved));
        CHECK(got == want);
        cells.set_drift(0.0);
      }
    }
  }
}

TEST_CASE("cell list: a sparse domain's coarsened grid still finds every pair", "[unit][neighbor]") {
  // Two clusters far apart: the domain would need far more cells than 4 n + 1024, so the cells
  // are widened (cell_list.cpp build) and each search spans a cell of more than the radius.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int k = 0; k < 300; ++k) x.emplace_back(u(rng), u(rng));
  for (int k = 0; k < 300; ++k) x.emplace_back(1e3 + u(rng), 500.0 + u(rng));
  const std::vector<int> body(x.size(), 0);
  const double radius = 0.08;
  CellList cells;
  cells.build(x, radius);
  NeighborList nl;
  cells.neighbors(x, body, NeighborFilter{false, false}, nl);
  bool sorted = false;
  const Pairs want = brute(x, body, radius, false, false, false), got = listed(nl, x.size(), sorted);
  INFO(got.size() << " pairs listed, " << want.size() << " by brute force; missing:" << missing(want, got, x));
  REQUIRE(want.size() > 300);  // the clusters are dense enough for the test to mean something
  CHECK(got == want);
  CHECK(sorted);
}

TEST_CASE("cell list: a search a hair wider than the cells still reaches two cells", "[unit][neighbor]") {
  // Found in review: the reach was ceil(R/cell − 1e-12), so a search up to 1e-12 wider than the
  // cell missed pairs two cells apart. The cells are now a hair (1e-9) wider than the build's
  // radius and the reach a plain ceil (cell_list.cpp build, cell_list.h for_each_row_near). Pairs
  // straddling two cell borders at distances just under each search radius: one point just below
  // a border k·c, the other just above (k + m)·c, c = R (1 + 1e-9) the cell.
  const double R = 0.1, c = R * (1.0 + 1e-9);
  for (double f : {1.0, 1.0 + 5e-13, 1.0 + 1e-9, (1.0 + 1e-9) * (1.0 + 5e-13), 2.0 * (1.0 + 1e-9) * (1.0 + 5e-13)}) {
    const double Rs = R * f;
    std::vector<Vec2> x{Vec2(0.0, 0.0), Vec2(0.0, 1.0)};  // the grid's corner at the origin
    std::vector<int> body{0, 1};
    for (int k = 1; k < 8; ++k) {
      const double a = k * c - 1e-15;  // just inside cell k − 1
      for (double d : {Rs * (1.0 - 1e-14), Rs * (1.0 - 1e-13), std::nextafter(Rs, 0.0)}) {
        x.emplace_back(a, 0.3 + 0.1 * k);
        body.push_back(0);
        x.emplace_back(a + d, 0.3 + 0.1 * k);
        body.push_back(1);
      }
    }
    CellList cells;
    cells.build(x, R);
    NeighborList nl;
    const std::vector<unsigned char> active(x.size(), 1);
    cells.cross_body_neighbors(x, body, active, Rs, nl);
    bool sorted = false;
    const Pairs want = brute(x, body, Rs, false, true, false), got = listed(nl, x.size(), sorted);
    INFO("search " << f << " × the build radius: " << got.size() << " listed, " << want.size()
                   << " by brute force; missing:" << missing(want, got, x));
    REQUIRE(want.size() >= 21 * 2);  // each straddling pair, both ways
    CHECK(got == want);
  }
}
