// The nonlocal average of fracture.nonlocal_radius (physics/nonlocal_average.h): the bell
// weight (1 − r²/R²)², normalised at each point, over the particles of the point's own body.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "physics/nonlocal_average.h"

using namespace csph;

namespace {

// A square lattice of nx × ny points of spacing d from (0, 0), one body, volumes d².
struct Lattice {
  std::vector<Vec2> x;
  std::vector<int> body;
  std::vector<double> volume;
  std::vector<unsigned char> take;
  int nx;
  Lattice(int nx_, int ny, double d) : nx(nx_) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) x.emplace_back(i * d, j * d);
    body.assign(x.size(), 0);
    volume.assign(x.size(), d * d);
    take.assign(x.size(), 1);
  }
  std::vector<double> average(const std::vector<double>& a, double R, const std::vector<int>& targets) const {
    CellList cells;
    cells.build(x, 0.3 * R);  // cells smaller than R: the search must widen over them
    std::vector<double> out;
    std::vector<double> radius(2, R);
    nonlocal_average(cells, x, body, volume, take, a, radius, targets, out);
    return out;
  }
  std::vector<int> all() const {
    std::vector<int> t(x.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = int(i);
    return t;
  }
  int at(int i, int j) const { return j * nx + i; }
};

// ∫∫ over the strip |x| < b/2 of the bell (1 − r²/R²)², over its integral over the disc, πR²/3.
// The strip's integral over y at fixed x is (16/15) R (1 − x²/R²)^{5/2}; over x by Simpson's rule.
double bell_strip_fraction(double b, double R) {
  const int n = 2000;
  const double a = -0.5 * b, hstep = b / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = a + k * hstep;
    const double f = (16.0 / 15.0) * R * std::pow(1.0 - x * x / (R * R), 2.5);
    s += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return s * hstep / 3.0 / (M_PI * R * R / 3.0);
}

}  // namespace

TEST_CASE("Nonlocal average: a uniform field is its own average, at free surfaces and corners too", "[unit][damage]") {
  // The local normalisation Σ w V a / Σ w V: exact for a constant whatever the neighbourhood
  // (only round-off: 1e-14).
  Lattice L(40, 20, 1e-4);
  for (std::size_t i = 0; i < L.volume.size(); ++i) L.volume[i] *= 1.0 + 0.5 * std::sin(double(i));  // uneven volumes
  const std::vector<double> a(L.x.size(), 0.37);
  const auto out = L.average(a, 4.5e-4, L.all());
  double worst = 0.0;
  for (double v : out) worst = std::max(worst, std::abs(v - 0.37));
  CHECK(worst < 1e-14);
}

TEST_CASE("Nonlocal average: a linear field is its own average inside the body", "[unit][damage]") {
  // The bell is symmetric, so on a symmetric neighbourhood (a point at least R from every
  // surface of a regular lattice) its first moments vanish: a linear field comes back exact
  // (round-off, 1e-12). Within R of a surface it is biased inwards, as any average is.
  const int nx = 41, ny = 41;
  const double d = 1e-4, R = 5.5e-4;
  Lattice L(nx, ny, d);
  std::vector<double> a(L.x.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = 2.0 + 3e3 * L.x[i][0] - 1e3 * L.x[i][1];
  std::vector<int> t = {L.at(20, 20), L.at(6, 30), L.at(34, 6)};  // all ≥ 6 spacings in
  const auto out = L.average(a, R, t);
  for (std::size_t k = 0; k < t.size(); ++k) CHECK(out[k] == Approx(a[t[k]]).epsilon(1e-12));
}

TEST_CASE("Nonlocal average: a band narrower than R is averaged down by the bell's share of it", "[unit][damage]") {
  // The plastic strain increment of a shear band: 1 in the three columns |x| ≤ d (a strip
  // b = 3d wide), 0 elsewhere. At the band's middle the average is the bell's integral over the
  // strip over its integral over the disc, (16/15) R ∫(1 − x²/R²)^{5/2} dx / (πR²/3): for b ≪ R
  // about (16/(5π)) b/R, so a band half as wide needs twice the strain to gather the same
  // average — the regularisation. On the lattice (R = 10 d) the sum is the integral's midpoint
  // rule: to 1 % (measured 0.2 % at R = 10 d, 0.05 % at 20 d).
  const int nx = 61, ny = 61;
  const double d = 1e-4;
  Lattice L(nx, ny, d);
  std::vector<double> a(L.x.size(), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(L.x[i][0] - 30 * d) < 1.5 * d) a[i] = 1.0;
  for (double R : {10 * d, 20 * d}) {
    const auto out = L.average(a, R, {L.at(30, 30)});
    const double exact = bell_strip_fraction(3 * d, R);
    INFO("R = " << R / d << " spacings: " << out[0] << " against " << exact);
    CHECK(out[0] == Approx(exact).epsilon(0.01));
    // The thin-band limit the docs quote, (16/(5π)) b/R, against the code's average: its next
    // term, −(5/24)(b/R)², is 1.9 % at R = 10 d (measured 1.7 %; 0.4 % at 20 d).
    CHECK(out[0] == Approx(16.0 / (5.0 * M_PI) * 3 * d / R).epsilon(0.025));
  }
}

TEST_CASE("Nonlocal average: only the point's own body and the particles it takes", "[unit][damage]") {
  // Another body's particles (a projectile against the plate) and particles left out (failed
  // ones) do not enter: the average of a body at 1 stays 1 beside a body at 5 and a left-out
  // particle at 100 (exact, and to round-off for the 5).
  const int nx = 30, ny = 10;
  const double d = 1e-4;
  Lattice L(nx, ny, d);
  std::vector<double> a(L.x.size(), 1.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (L.x[i][0] > 14.5 * d) {
      L.body[i] = 1;
      a[i] = 5.0;
    }
  const int left_out = L.at(10, 5);
  a[left_out] = 100.0;
  L.take[left_out] = 0;
  const auto out = L.average(a, 6 * d, {L.at(14, 5), L.at(11, 5), L.at(15, 5)});
  CHECK(out[0] == 1.0);
  CHECK(out[1] == 1.0);
  CHECK(out[2] == Approx(5.0).epsilon(1e-14));
}
