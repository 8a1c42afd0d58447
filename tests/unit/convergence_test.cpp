// The grid convergence index of three runs (src/run/convergence.h: Celik et al., J. Fluids Eng.
// 130 (2008) 078001).
//
// Exact power laws f = f0 + C h^p give back p and f0: the general-ratio formula is exact for
// them (with f = f0 + C h^p, e32/e21 = r21^p (r32^p − 1)/(r21^p − 1), so p ln r21 = ln(e32/e21) +
// q(p) holds at the true p), so the bounds are round-off and the iteration's 1e-14 stop.
//
// Celik et al.'s Table 1, the sample calculation of the fine-grid convergence index: a 2D case on
// N1, N2, N3 = 18,000, 8,000, 4,500 cells (h = N^(-1/2): r21 = 1.5, r32 = 1.333) with phi =
// 6.063, 5.972, 5.863 gives p = 1.53, phi_ext21 = 6.1685 and GCI_fine21 = 2.2 %; its third column,
// N = 18,000, 4,500, 980 with phi = 6.0042, 5.9624, 6.0909, is oscillatory. The paper itself was
// not at hand: these are the inputs and results of that table as reproduced by an independent
// implementation of the same procedure (github.com/oscar-monsalve/GCI: README and
// tests/test_2d_p_value_monotonic.py, p = 1.5340 (1.53396896 in its test), phi_ext 6.1685,
// GCI_fine21 2.1750 %), which agree with the table's printed figures as we recall them. The test
// holds our figures to that implementation's printed digits.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "run/convergence.h"

using namespace csph;

namespace {

std::array<GridValue, 3> law(double h1, double h2, double h3, double f0, double c, double p) {
  return {GridValue{h1, f0 + c * std::pow(h1, p)}, GridValue{h2, f0 + c * std::pow(h2, p)},
          GridValue{h3, f0 + c * std::pow(h3, p)}};
}

}  // namespace

TEST_CASE("grid convergence: an exact second-order law on a constant ratio", "[unit][convergence]") {
  const GridConvergence c = grid_convergence(law(4, 2, 1, 1.0, 0.3, 2.0));  // f = 1 + 0.3 h²: 5.8, 2.2, 1.3
  INFO(c.verdict);
  REQUIRE(c.converged);
  CHECK(c.verdict == "converged");
  CHECK(c.h1 == 1.0);  // sorted: 1 the finest
  CHECK(c.h3 == 4.0);
  CHECK(c.f1 == Approx(1.3).epsilon(1e-15));
  CHECK(c.r21 == 2.0);
  CHECK(c.r32 == 2.0);
  CHECK(std::abs(c.observed_order - 2.0) < 1e-9);
  CHECK(std::abs(c.extrapolated - 1.0) < 1e-9);
  // GCI_fine = 1.25 |(f1 − f2)/f1| / (r^p − 1) = 1.25 (0.9/1.3)/3.
  CHECK(c.gci_fine == Approx(1.25 * (0.9 / 1.3) / 3.0).epsilon(1e-9));
}

TEST_CASE("grid convergence: a non-uniform refinement ratio needs the iteration", "[unit][convergence]") {
  // f = 5 − 2 h^1.5 on h = 3, 2, 1.2: r32 = 1.5, r21 = 1.667. The constant-ratio guess
  // ln(e32/e21)/ln r21 is 1.15; the fixed point is the true 1.5.
  const GridConvergence c = grid_convergence(law(3, 2, 1.2, 5.0, -2.0, 1.5));
  INFO(c.verdict << ", " << c.iterations << " iterations");
  REQUIRE(c.converged);
  CHECK(std::abs(c.observed_order - 1.5) < 1e-6);
  CHECK(std::abs(c.extrapolated - 5.0) < 1e-6);
  CHECK(c.iterations > 1);
  CHECK(c.iterations < 100);
  CHECK(c.gci_fine > 0.0);
  // The order of the arguments does not matter.
  const auto pts = law(3, 2, 1.2, 5.0, -2.0, 1.5);
  const GridConvergence d = grid_convergence({pts[1], pts[2], pts[0]});
  CHECK(d.observed_order == c.observed_order);
  CHECK(d.extrapolated == c.extrapolated);
}

TEST_CASE("grid convergence: Celik et al. 2008, Table 1", "[unit][convergence]") {
  const double h1 = 1 / std::sqrt(18000.0), h2 = 1 / std::sqrt(8000.0), h3 = 1 / std::sqrt(4500.0);
  const GridConvergence c = grid_convergence({GridValue{h1, 6.063}, GridValue{h2, 5.972}, GridValue{h3, 5.863}});
  INFO(c.verdict << ": p " << c.observed_order << ", ext " << c.extrapolated << ", GCI " << c.gci_fine);
  REQUIRE(c.converged);
  CHECK(c.r21 == Approx(1.5).epsilon(1e-12));
  CHECK(c.r32 == Approx(4.0 / 3.0).epsilon(1e-12));
  CHECK(std::abs(c.observed_order - 1.5340) < 5e-5);  // Table 1: 1.53
  CHECK(std::abs(c.extrapolated - 6.1685) < 5e-5);    // Table 1: 6.1685
  CHECK(std::abs(c.gci_fine - 0.021750) < 5e-7);      // Table 1: 2.2 %
  // Its oscillatory column: no order, no GCI.
  const GridConvergence o = grid_convergence({GridValue{1 / std::sqrt(18000.0), 6.0042},
                                              GridValue{1 / std::sqrt(4500.0), 5.9624},
                                              GridValue{1 / std::sqrt(980.0), 6.0909}});
  CHECK_FALSE(o.converged);
  CHECK_THAT(o.verdict, Catch::StartsWith("not converged: oscillatory"));
}

TEST_CASE("grid convergence: what is not converged", "[unit][convergence]") {
  SECTION("oscillatory: the differences change sign") {
    const GridConvergence c = grid_convergence({GridValue{1, 1.0}, GridValue{2, 1.1}, GridValue{4, 1.05}});
    CHECK_FALSE(c.converged);
    CHECK_THAT(c.verdict, Catch::StartsWith("not converged: oscillatory"));
    CHECK(std::isnan(c.observed_order));
    CHECK(std::isnan(c.extrapolated));
    CHECK(std::isnan(c.gci_fine));
  }
  SECTION("equal values: the order cannot be measured, so not converged (documented choice)") {
    const GridConvergence c = grid_convergence({GridValue{1, 2.5}, GridValue{2, 2.5}, GridValue{4, 2.5}});
    CHECK_FALSE(c.converged);
    CHECK_THAT(c.verdict, Catch::StartsWith("not converged: no difference"));
    CHECK(std::isnan(c.observed_order));
    // All zero too, and differences at round-off (1e-16 relative) count as none.
    CHECK_FALSE(grid_convergence({GridValue{1, 0.0}, GridValue{2, 0.0}, GridValue{4, 0.0}}).converged);
    CHECK_THAT(grid_convergence({GridValue{1, 1.0}, GridValue{2, 1.0 + 2e-16}, GridValue{4, 1.0 + 4e-16}}).verdict,
               Catch::StartsWith("not converged: no difference"));
  }
  SECTION("one pair equal") {
    const GridConvergence c = grid_convergence({GridValue{1, 2.0}, GridValue{2, 2.0}, GridValue{4, 3.0}});
    CHECK_FALSE(c.converged);
    CHECK_THAT(c.verdict, Catch::Contains("finer pair"));
  }
  SECTION("the order outside [0.5, 8]: measured, reported, not taken") {
    const GridConvergence low = grid_convergence(law(4, 2, 1, 1.0, 1.0, 0.2));
    CHECK_FALSE(low.converged);
    CHECK(low.observed_order == Approx(0.2).epsilon(1e-9));
    CHECK_THAT(low.verdict, Catch::Contains("outside [0.5, 8]"));
    CHECK(std::isnan(low.extrapolated));
    CHECK(std::isnan(low.gci_fine));
    const GridConvergence high = grid_convergence(law(4, 2, 1, 1.0, 1e-3, 9.0));
    CHECK_FALSE(high.converged);
    CHECK(high.observed_order == Approx(9.0).epsilon(1e-9));
    // The bounds themselves are inside.
    CHECK(grid_convergence(law(4, 2, 1, 1.0, 1.0, kMinObservedOrder + 1e-6)).converged);
    CHECK(grid_convergence(law(4, 2, 1, 1.0, 1.0, kMaxObservedOrder - 1e-6)).converged);
  }
  SECTION("f1 = 0: converged, no relative GCI") {
    const GridConvergence c = grid_convergence({GridValue{1, 0.0}, GridValue{2, 3.0}, GridValue{4, 15.0}});
    CHECK(c.converged);
    CHECK(c.observed_order == Approx(2.0).epsilon(1e-12));
    CHECK(std::isnan(c.gci_fine));
    CHECK_THAT(c.verdict, Catch::Contains("no relative GCI"));
  }
}

TEST_CASE("grid convergence: bad input is refused", "[unit][convergence]") {
  CHECK_THROWS_AS(grid_convergence({GridValue{1, 1.0}, GridValue{1, 2.0}, GridValue{4, 3.0}}), std::invalid_argument);
  CHECK_THROWS_AS(grid_convergence({GridValue{0, 1.0}, GridValue{2, 2.0}, GridValue{4, 3.0}}), std::invalid_argument);
  CHECK_THROWS_AS(grid_convergence({GridValue{-1, 1.0}, GridValue{2, 2.0}, GridValue{4, 3.0}}), std::invalid_argument);
  CHECK_THROWS_AS(grid_convergence({GridValue{1, NAN}, GridValue{2, 2.0}, GridValue{4, 3.0}}), std::invalid_argument);
  CHECK_THROWS_AS(grid_convergence({GridValue{INFINITY, 1.0}, GridValue{2, 2.0}, GridValue{4, 3.0}}),
                  std::invalid_argument);
}
