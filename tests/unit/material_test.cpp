// Material laws against independent evaluations: the Mie–Grüneisen EOS on its Hugoniot, the
// Jaumann rate under rigid rotation, and the von Mises radial return on strain paths.
#include <catch2/catch.hpp>
#include <cmath>

#include "material/damage.h"
#include "material/eos_mie_gruneisen.h"
#include "material/strength.h"

using namespace csph;

TEST_CASE("Mie–Grüneisen returns the Hugoniot pressure on its Hugoniot", "[unit][material]") {
  // validation.md: on the Hugoniot P = ρ0·Us·up, ρ = ρ0·Us/(Us − up), e = up²/2, Us = C0 + S·up;
  // the EOS of docs/method.md, "Equation of state", evaluated there returns P to round-off. Steel
  // at up = 100 m/s: Us = 3790 m/s, P = 2.975 GPa; iron: 3766 m/s, 2.956 GPa.
  struct Case { double rho0, c0, s, g0; };
  for (const Case m : {Case{7850, 3600, 1.9, 1.7}, Case{7850, 3574, 1.92, 1.69}}) {
    const MieGruneisen eos{m.rho0, m.c0, m.s, m.g0};
    for (double up : {10.0, 100.0, 500.0, 1000.0}) {
      const double us = m.c0 + m.s * up;
      const double p = m.rho0 * us * up;
      const double rho = m.rho0 * us / (us - up);
      const auto r = eos.eval(rho, 0.5 * up * up);
      INFO("up = " << up << ": P = " << r.p << ", Hugoniot " << p);
      CHECK(r.p == Approx(p).epsilon(1e-12));
      CHECK(r.valid);
    }
  }
  const MieGruneisen steel{7850, 3600, 1.9, 1.7};
  const double us = 3600 + 1.9 * 100;
  CHECK(steel.eval(7850 * us / (us - 100), 5000).p == Approx(2.975e9).epsilon(1e-3));
}

TEST_CASE("Mie–Grüneisen sound speed is the derivative of its pressure", "[unit][material]") {
  // c² = (∂P/∂ρ)_e + (P/ρ²)(∂P/∂e)_ρ, checked by central differences; at ρ0, e = 0: c = C0.
  const MieGruneisen eos{7850, 3600, 1.9, 1.7};
  CHECK(std::sqrt(eos.eval(7850, 0).c2) == Approx(3600).epsilon(1e-12));
  for (double rho : {7000.0, 7850.0, 8200.0, 9500.0}) {
    const double e = 2e4, dr = 1e-3, de = 1e-2;
    const auto r = eos.eval(rho, e);
    const double dpdr = (eos.eval(rho + dr, e).p - eos.eval(rho - dr, e).p) / (2 * dr);
    const double dpde = (eos.eval(rho, e + de).p - eos.eval(rho, e - de).p) / (2 * de);
    CHECK(r.c2 == Approx(dpdr + r.p / (rho * rho) * dpde).epsilon(1e-6));
  }
}

TEST_CASE("Jaumann rate: a rigid rotation turns the stress without changing its invariants",
          "[unit][material]") {
  // Rotation rate ω in the (r, z) plane: v_r = −ω z, v_z = ω r, so Ω_rz = (L_rz − L_zr)/2 = −ω
  // and D = 0. Integrating dS/dt = ΩS − SΩ over an angle θ must give S' = Q S Qᵀ.
  const double omega = 1e4, G = 80e9;
  Sym4 S{300e6, -100e6, 50e6, -200e6};
  const Sym4 S0 = S;
  const int n = 20000;
  const double theta = 0.3, dt = theta / omega / n;
  for (int k = 0; k < n; ++k) {  // midpoint rule, second order
    const Sym4 k1 = jaumann_rate(S, Sym4{}, -omega, G);
    const Sym4 mid = S + (0.5 * dt) * k1;
    S = S + dt * jaumann_rate(mid, Sym4{}, -omega, G);
  }
  const double c = std::cos(theta), s = std::sin(theta);
  // Q = [[c, −s], [s, c]] rotates (r, z) counter-clockwise by θ.
  const double rr = c * c * S0.rr - 2 * c * s * S0.rz + s * s * S0.zz;
  const double zz = s * s * S0.rr + 2 * c * s * S0.rz + c * c * S0.zz;
  const double rz = c * s * (S0.rr - S0.zz) + (c * c - s * s) * S0.rz;
  CHECK(S.rr == Approx(rr).epsilon(1e-8));
  CHECK(S.zz == Approx(zz).epsilon(1e-8));
  CHECK(S.rz == Approx(rz).epsilon(1e-8));
  CHECK(S.tt == Approx(S0.tt).epsilon(1e-12));
  CHECK(von_mises(S) == Approx(von_mises(S0)).epsilon(1e-8));
}

namespace {
// Deviatoric stress of a trial elastic step from a strain increment (no rotation).
Sym4 elastic_step(const Sym4& S, const Sym4& de, double G) {
  return S + 1.0 * jaumann_rate(S, de, 0.0, G);  // de plays D·dt with dt = 1
}
}  // namespace

TEST_CASE("radial return lands on the yield surface along strain paths", "[unit][material]") {
  // Independent evaluation: after every return σ_eq = Y0 + A ε̄pⁿ (Table 4 steel: Y0 600 MPa,
  // A 275 MPa, n 0.36, G 77 GPa); no return below yield; ε̄p grows by (σ_eq* − σ_y)/(3G) to
  // first order; stable at ε̄p = 0 where the hardening slope is infinite.
  const double G = 77e9;
  const PowerLawHardening hl{600e6, 275e6, 0.36};
  for (int path = 0; path < 2; ++path) {
    Sym4 S{};
    double ep = 0.0;
    // uniaxial strain along z (deviatoric part) or pure shear in (r, z)
    const Sym4 step = path == 0 ? Sym4{0.0, 2e-5, 0.0, 0.0} : Sym4{0.0, 0.0, 1e-5, 0.0};
    bool yielded_once = false;
    int worst_evaluations = 0, returns = 0;
    double evaluations = 0.0;
    for (int k = 0; k < 2000; ++k) {
      S = elastic_step(S, step, G);
      const double trial = von_mises(S);
      const double ep_before = ep;
      const ReturnResult r = radial_return(S, ep, G, hl);
      if (!r.yielded) {
        CHECK(trial <= hl.yield(ep) * (1 + 1e-12));
        CHECK(ep == ep_before);
        continue;
      }
      yielded_once = true;
      if (ep_before > 0.0) {  // the cost of a return (at ε̄p = 0 the slope is infinite: bisection)
        worst_evaluations = std::max(worst_evaluations, r.evaluations);
        evaluations += r.evaluations;
        ++returns;
      }
      CHECK(std::isfinite(ep));
      CHECK(von_mises(S) == Approx(hl.yield(ep)).epsilon(1e-10));
      CHECK(trial - 3 * G * (ep - ep_before) == Approx(hl.yield(ep)).epsilon(1e-9));
    }
    CHECK(yielded_once);
    INFO("path " << path << ": final ε̄p " << ep << "; evaluations of the curve a return: mean "
                 << evaluations / std::max(returns, 1) << ", worst " << worst_evaluations);
    CHECK(ep > 0.01);
    // Newton from the linearised return converges quadratically from close by: at these steps
    // the mean is 2.0 evaluations a return (measured on both paths; from the bracket's
    // midpoint, the start before, 4.1, each evaluation then two powers instead of one).
    CHECK(evaluations / std::max(returns, 1) < 2.5);
  }
  // Perfect plasticity (A = 0) and linear hardening (n = 1).
  for (const PowerLawHardening law : {PowerLawHardening{600e6, 0, 0.36}, PowerLawHardening{600e6, 2e9, 1.0}}) {
    Sym4 S{0.0, 2e9, 0.0, -1e9};
    double ep = 0.0;
    radial_return(S, ep, G, law);
    CHECK(von_mises(S) == Approx(law.yield(ep)).epsilon(1e-10));
  }
}

TEST_CASE("Johnson-Cook yield stress against hand-computed values", "[unit][material][johnson_cook]") {
  // OFHC copper, Johnson & Cook 1983: A 90 MPa, B 292 MPa, n 0.31, C 0.025, m 1.09,
  // ε̇0 = 1/s, T_room 294 K, T_melt 1356 K. σ_y = (A + B εⁿ)(1 + C ln ε̇*)(1 − T*ᵐ), computed by
  // hand (each factor to 6 digits):
  //  ε 0.5, ε̇ 1e3/s, T 500 K: (90 + 292·0.806642)(1 + 0.025·6.907755)(1 − 0.193974^1.09)
  //                          = 325.539 · 1.172694 · 0.832645 = 317.869 MPa
  //  ε 0, ε̇ 1/s, T_room: A = 90 MPa (no hardening, reference rate, room temperature)
  //  ε 1, ε̇ 0.01/s (below ε̇0: no softening, the rate factor is floored at 1), T_room: A + B = 382 MPa
  //  ε 0.2, ε̇ 1e4/s, T 1000 K: (90 + 292·0.607183)(1.230259)(1 − 0.664783^1.09)
//                          = 267.297 · 1.230259 · 0.359202 = 118.122 MPa
  //  T 1400 K ≥ T_melt: 0 (melted)
  //  T 250 K below room: the thermal factor is 1 (T* clamped at 0): ε 2, ε̇ 1e5/s → 582.089 MPa
  const JohnsonCook jc{90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 294.0, 1356.0};
  CHECK(jc.yield(0.5, 1e3, 500.0) == Approx(317.869e6).epsilon(1e-5));
  CHECK(jc.yield(0.0, 1.0, 294.0) == Approx(90e6).epsilon(1e-12));
  CHECK(jc.yield(1.0, 0.01, 294.0) == Approx(382e6).epsilon(1e-12));
  CHECK(jc.yield(0.2, 1e4, 1000.0) == Approx(118.122e6).epsilon(1e-5));
  CHECK(jc.yield(0.3, 10.0, 1400.0) == 0.0);
  CHECK(jc.yield(2.0, 1e5, 250.0) == Approx(582.089e6).epsilon(1e-5));
  // The curve the radial return uses at fixed rate and temperature is the same law.
  const PowerLawHardening hl = jc.at(1e3, 500.0);
  for (double ep : {0.0, 0.01, 0.5, 3.0}) CHECK(hl.yield(ep) == Approx(jc.yield(ep, 1e3, 500.0)).epsilon(1e-14));
}

TEST_CASE("Johnson-Cook radial return lands on the rate- and temperature-scaled surface", "[unit][material][johnson_cook]") {
  // A trial stress far above yield is returned so that σ_eq = σ_y(ε̄p + Δε) with
  // 3GΔε = σ_eq* − σ_y (the consistency condition of the radial return, docs/method.md,
  // "Deviatoric stress").
  const JohnsonCook jc{90e6, 292e6, 0.31, 0.025, 1.09, 1.0, 294.0, 1356.0};
  const double G = 46e9;
  for (double T : {294.0, 800.0}) {
    Sym4 S{-400e6, 800e6, 100e6, -400e6};
    double ep = 0.1;
    const double seq = von_mises(S);
    const PowerLawHardening hl = jc.at(5e3, T);
    const ReturnResult r = radial_return(S, ep, G, hl);
    REQUIRE(r.yielded);
    CHECK(von_mises(S) == Approx(jc.yield(ep, 5e3, T)).epsilon(1e-10));
    CHECK(seq - 3.0 * G * r.dep == Approx(von_mises(S)).epsilon(1e-10));
  }
  // Melted (T ≥ T_melt): no strength left, the deviator is returned to zero.
  Sym4 S{-400e6, 800e6, 100e6, -400e6};
  double ep = 0.1;
  radial_return(S, ep, G, jc.at(1.0, 1400.0));
  CHECK(von_mises(S) == 0.0);
}

TEST_CASE("equivalent strain rate of a uniaxial and a shear strain rate", "[unit][material]") {
  // sqrt(2/3 D':D'): an isochoric uniaxial D = diag(ε̇, −ε̇/2, −ε̇/2) gives ε̇; a pure shear D_rz = γ̇/2
  // gives γ̇/√3.
  CHECK(equivalent_strain_rate(Sym4{-0.5e3, 1e3, 0.0, -0.5e3}) == Approx(1e3).epsilon(1e-14));
  CHECK(equivalent_strain_rate(Sym4{0.0, 0.0, 0.5e3, 0.0}) == Approx(1e3 / std::sqrt(3.0)).epsilon(1e-14));
  CHECK(equivalent_strain_rate(Sym4{1e3, 1e3, 0.0, 1e3}) == Approx(0.0).margin(1e-12));  // volumetric only
}

TEST_CASE("Johnson-Cook failure strain against hand-computed values", "[unit][material][damage]") {
  // ε_f = (D1 + D2 exp(D3 σ*))(1 + D4 ln ε̇*)(1 + D5 T*), evaluated by hand (a calculator, not
  // this code) for 4340 steel's constants (Johnson & Cook 1985, Eng. Fract. Mech. 21, Table 2:
  // D1..D5 = 0.05, 3.44, −2.12, 0.002, 0.61) at chosen σ*, ε̇* and T*:
  const JohnsonCookDamage s4340{0.05, 3.44, -2.12, 0.002, 0.61, 1.0, false, 0.0};
  // σ* = 1/3, ε̇* = 1000, T* = 0.2: (0.05 + 3.44 e^{−0.70667})(1 + 0.002·6.9078)(1.122) = 1.98710
  CHECK(s4340.failure_strain(1.0 / 3.0, 1000.0, 0.2) == Approx(1.987103875).epsilon(1e-9));
  // pure shear σ* = 0 at the reference rate: D1 + D2 = 3.49
  CHECK(s4340.failure_strain(0.0, 1.0, 0.0) == Approx(3.49).epsilon(1e-12));
  // compression σ* = −1/3 below the reference rate (ε̇* floored at 1 in the log form): 7.02365
  CHECK(s4340.failure_strain(-1.0 / 3.0, 0.5, 0.0) == Approx(7.023645659).epsilon(1e-9));
  // σ* = 1, ε̇* = 1e4, T* = 0.5: 0.61522
  CHECK(s4340.failure_strain(1.0, 1e4, 0.5) == Approx(0.6152238460).epsilon(1e-9));
  // The reference rate divides the rate: ε̇ = 1e6 1/s with ε̇0 = 1e3 is ε̇* = 1000.
  const JohnsonCookDamage scaled{0.05, 3.44, -2.12, 0.002, 0.61, 1e3, false, 0.0};
  CHECK(scaled.failure_strain(1.0 / 3.0, 1e6, 0.2) == Approx(1.987103875).epsilon(1e-9));

  // Weldox 460 E in the power form of Børvik et al. (2001): D1..D4 = 0.0705, 1.732, −0.54,
  // −0.015, ε̇0 = 5e-4 1/s. At σ* = 1/3 and ε̇ = 1e4 1/s: (0.0705 + 1.732 e^{−0.18})(1 + 2e7)^{−0.015}
  // = 1.17903; at rest the rate term is 1: D1 + D2 = 1.8025.
  const JohnsonCookDamage weldox{0.0705, 1.732, -0.54, -0.015, 0.0, 5e-4, true, 0.0};
  CHECK(weldox.failure_strain(1.0 / 3.0, 1e4, 0.0) == Approx(1.179027543).epsilon(1e-9));
  CHECK(weldox.failure_strain(0.0, 0.0, 0.0) == Approx(1.8025).epsilon(1e-12));

  // The cap of σ*: above it ε_f stays at its value there.
  JohnsonCookDamage capped = s4340;
  capped.max_triaxiality = 1.0;
  CHECK(capped.failure_strain(3.0, 1e4, 0.5) == Approx(0.6152238460).epsilon(1e-9));
  CHECK(s4340.failure_strain(3.0, 1e4, 0.5) < 0.2);  // uncapped: D1 plus a little

  // The floor: min_failure_strain, and a positive ε_f where D1 + D2 exp(D3 σ*) < 0.
  const JohnsonCookDamage floored{-0.5, 0.2, 1.0, 0.0, 0.0, 1.0, false, 0.05};
  CHECK(floored.failure_strain(0.0, 1.0, 0.0) == 0.05);
  const JohnsonCookDamage negative{-0.5, 0.2, 1.0, 0.0, 0.0, 1.0, false, 0.0};
  CHECK(negative.failure_strain(0.0, 1.0, 0.0) > 0.0);
}

TEST_CASE("stress triaxiality of uniaxial tension, shear and compression", "[unit][material][damage]") {
  // σ* = σ_m/σ_eq (tension-positive mean stress): uniaxial tension σ along z is P = −σ/3 with
  // S = diag(−σ/3, 2σ/3, −σ/3) (rr, zz, tt): σ* = 1/3; compression −1/3; pure shear 0;
  // equibiaxial tension in rr and tt: 2/3.
  const double s = 400e6;
  CHECK(triaxiality(-s / 3.0, Sym4{-s / 3.0, 2.0 * s / 3.0, 0.0, -s / 3.0}) == Approx(1.0 / 3.0).epsilon(1e-12));
  CHECK(triaxiality(s / 3.0, Sym4{s / 3.0, -2.0 * s / 3.0, 0.0, s / 3.0}) == Approx(-1.0 / 3.0).epsilon(1e-12));
  CHECK(triaxiality(0.0, Sym4{0.0, 0.0, s, 0.0}) == Approx(0.0).margin(1e-15));
  CHECK(triaxiality(-2.0 * s / 3.0, Sym4{s / 3.0, -2.0 * s / 3.0, 0.0, s / 3.0}) == Approx(2.0 / 3.0).epsilon(1e-12));
  CHECK(triaxiality(1e9, Sym4{}) == 0.0);  // no deviatoric stress: no flow, no damage
}

TEST_CASE("Johnson-Cook strength in Børvik's power form", "[unit][material][johnson_cook]") {
  // σ_y = (A + B εⁿ)(1 + ε̇*)^C (1 − T*ᵐ), Weldox 460 E (A 490 MPa, B 807 MPa, n 0.73,
  // C 0.0114, m 0.94, ε̇0 5e-4, T_melt 1800 K): at ε = 0.1, ε̇ = 1e3 1/s, 293 K, by hand
  // (490 + 807·0.1^0.73)·(1 + 2e6)^0.0114 = (490 + 150.27)·1.17986 = 755.43 MPa.
  JohnsonCook jc{490e6, 807e6, 0.73, 0.0114, 0.94, 5e-4, 293.0, 1800.0};
  jc.power_rate = true;
  const double by_hand = (490e6 + 807e6 * std::pow(0.1, 0.73)) * std::pow(1.0 + 2e6, 0.0114);
  CHECK(by_hand == Approx(755.43e6).epsilon(2e-5));
  CHECK(jc.yield(0.1, 1e3, 293.0) == Approx(by_hand).epsilon(1e-12));
  CHECK(jc.rate_factor(0.0) == 1.0);  // at rest: no rate hardening, no floor needed
}
