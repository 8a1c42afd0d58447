// The regularised Coulomb law (src/physics/friction.h) against its definition: the tangential
// force opposes the slip, is bounded by μF_n (slide), and below the bound is the stick dashpot
// c·|v_t|; the impulse form stops the slip when μ·Δv_n can, else takes μ·Δv_n off it. Exact
// arithmetic identities, so every tolerance is round-off (1e-12 relative).
#include <catch2/catch.hpp>
#include <cmath>

#include "physics/friction.h"

using namespace csph;

TEST_CASE("Coulomb force: sliding at the bound mu F_n, opposing the slip", "[unit][friction]") {
  const Vec2 n = Vec2(1.0, 2.0).normalized();
  const Vec2 t(n[1], -n[0]);
  // A fast slip (c|v_t| = 1e6 ≫ μF_n = 30): the bound; the normal part of the velocity ignored.
  const Vec2 v = 5.0 * t + 7.0 * n;
  const Vec2 f = coulomb_tangential(0.3, 100.0, n, v, 2e5);
  CHECK(f.norm() == Approx(30.0).epsilon(1e-12));
  CHECK(f.dot(n) == Approx(0.0).margin(1e-12));   // purely tangential
  CHECK(f.dot(t) == Approx(-30.0).epsilon(1e-12));  // opposing the slip
  // The direction follows the slip's sign.
  CHECK(coulomb_tangential(0.3, 100.0, n, -5.0 * t, 2e5).dot(t) == Approx(30.0).epsilon(1e-12));
  // The bound scales with μ and with F_n.
  CHECK(coulomb_tangential(0.6, 100.0, n, v, 2e5).norm() == Approx(60.0).epsilon(1e-12));
  CHECK(coulomb_tangential(0.3, 200.0, n, v, 2e5).norm() == Approx(60.0).epsilon(1e-12));
}

TEST_CASE("Coulomb force: below the bound the stick dashpot c |v_t|", "[unit][friction]") {
  const Vec2 n(0.0, 1.0);
  // c|v_t| = 10 × 0.5 = 5 < μF_n = 30: the dashpot, −c v_t.
  const Vec2 f = coulomb_tangential(0.3, 100.0, n, Vec2(0.5, -3.0), 10.0);
  CHECK(f[0] == Approx(-5.0).epsilon(1e-12));
  CHECK(f[1] == 0.0);
  // The switch-over is continuous: at |v_t| = μF_n/c both branches give μF_n.
  const double vs = 0.3 * 100.0 / 10.0;
  CHECK(coulomb_tangential(0.3, 100.0, n, Vec2(vs * (1 - 1e-9), 0), 10.0).norm() == Approx(30.0).epsilon(1e-8));
  CHECK(coulomb_tangential(0.3, 100.0, n, Vec2(vs * (1 + 1e-9), 0), 10.0).norm() == Approx(30.0).epsilon(1e-12));
}

TEST_CASE("Coulomb force: none without friction, compression or slip", "[unit][friction]") {
  const Vec2 n(0.0, 1.0), v(2.0, -1.0);
  CHECK(coulomb_tangential(0.0, 100.0, n, v, 10.0).norm() == 0.0);   // μ = 0: frictionless
  CHECK(coulomb_tangential(0.3, 0.0, n, v, 10.0).norm() == 0.0);     // not pressed
  CHECK(coulomb_tangential(0.3, -50.0, n, v, 10.0).norm() == 0.0);   // pulling: no friction
  CHECK(coulomb_tangential(0.3, 100.0, n, Vec2(0.0, -4.0), 10.0).norm() == 0.0);  // no slip
  CHECK(coulomb_tangential(0.3, 100.0, n, v, 0.0).norm() == 0.0);    // no stick dashpot
  // Dissipative: the force never does positive work on the slip.
  for (double a = 0.0; a < 6.3; a += 0.37) {
    const Vec2 w(std::cos(a), std::sin(a));
    CHECK(coulomb_tangential(0.5, 10.0, n, 3.0 * w, 4.0).dot(w) <= 0.0);
  }
}

TEST_CASE("Coulomb impulse: stick when mu dv_n can stop the slip, else slide by mu dv_n", "[unit][friction]") {
  const Vec2 vt(3.0, 4.0);  // |v_t| = 5
  // μ·Δv_n = 0.5 × 20 = 10 ≥ 5: the slip stops.
  const Vec2 stick = coulomb_velocity_change(0.5, 20.0, vt);
  CHECK((vt + stick).norm() == Approx(0.0).margin(1e-12));
  // μ·Δv_n = 0.1 × 20 = 2 < 5: reduced by 2 along itself.
  const Vec2 slide = coulomb_velocity_change(0.1, 20.0, vt);
  CHECK(slide.norm() == Approx(2.0).epsilon(1e-12));
  CHECK((vt + slide).norm() == Approx(3.0).epsilon(1e-12));
  CHECK(slide.dot(vt) == Approx(-2.0 * 5.0).epsilon(1e-12));
  // Nothing without friction, without a normal change, or without slip.
  CHECK(coulomb_velocity_change(0.0, 20.0, vt).norm() == 0.0);
  CHECK(coulomb_velocity_change(0.5, 0.0, vt).norm() == 0.0);
  CHECK(coulomb_velocity_change(0.5, 20.0, Vec2(0, 0)).norm() == 0.0);
  CHECK(tangential_part(Vec2(2.0, 5.0), Vec2(0.0, 1.0))[1] == 0.0);
}
