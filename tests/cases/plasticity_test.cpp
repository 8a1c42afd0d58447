// Elasto-plastic strength and P_min fracture in whole scenes (issue 5; docs/method.md, "Deviatoric
// stress" and "Fracture and failed particles").
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cases/plate_support.h"
#include "cases/scene_support.h"
#include "material/eos_mie_gruneisen.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;

namespace {

// Table 4 steel, perfectly plastic.
constexpr double kRho0 = 7850, kC0 = 3600, kS = 1.9, kG0 = 1.7, kG = 77e9, kY0 = 600e6;

json steel_plastic(double hardening = 0.0, double pmin = 0.0) {
  json m = {{"density", kRho0}, {"shear_modulus", kG}, {"youngs_modulus", 200e9},
            {"eos", {{"type", "mie_gruneisen"}, {"c0", kC0}, {"s", kS}, {"gamma0", kG0}}},
            {"strength", {{"type", "von_mises_power_law"}, {"yield_stress", kY0},
                          {"hardening_modulus", hardening}, {"hardening_exponent", 0.36}}}};
  if (pmin < 0) m["fracture"] = {{"type", "pmin"}, {"pmin", pmin}};
  return m;
}

struct WaveState { double rho, u, sigma, e; };

// Elastic precursor in uniaxial strain, from the jump conditions with the EOS: yield at
// ε = Y0/(2G); σ = P(ρ0/(1−ε), e) + 2Y0/3; U = sqrt(σ/(ρ0 ε)), u = U ε, e = u²/2.
WaveState precursor(const MieGruneisen& eos) {
  const double eps = kY0 / (2 * kG);
  const double rho = kRho0 / (1 - eps);
  WaveState s{rho, 0, 0, 0};
  for (int it = 0; it < 50; ++it) {
    s.sigma = eos.eval(rho, s.e).p + 2 * kY0 / 3;
    const double U = std::sqrt(s.sigma / (kRho0 * eps));
    s.u = U * eps;
    s.e = 0.5 * s.u * s.u;
  }
  return s;
}

// Plastic shock from the precursor state to particle velocity up: mass, momentum and energy
// jump conditions with σ = P(ρ, e) + 2Y0/3 behind it, solved for the shock speed by bisection.
double plastic_plateau(const MieGruneisen& eos, const WaveState& a, double up, double* shock_speed = nullptr) {
  auto state = [&](double U, double& sigma_eos) {
    const double rho = a.rho * (U - a.u) / (U - up);
    const double sigma = a.sigma + a.rho * (U - a.u) * (up - a.u);
    const double e = a.e + 0.5 * (sigma + a.sigma) * (1 / a.rho - 1 / rho);
    sigma_eos = eos.eval(rho, e).p + 2 * kY0 / 3;
    return sigma;
  };
  double lo = up + 500, hi = 20000;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    double se;
    const double sj = state(mid, se);
    // A faster shock compresses less (smaller EOS stress) but carries more momentum stress.
    if (sj - se > 0) hi = mid; else lo = mid;
  }
  double se;
  if (shock_speed) *shock_speed = 0.5 * (lo + hi);
  return state(0.5 * (lo + hi), se);
}

}  // namespace

namespace {

struct FlyerResult { double precursor, plateau; };

// Two plates of Table 4's steel, perfectly plastic, ±100 m/s, 3 mm thick, 5 mm radius; probe
// 2 mm from the impact face at radius `probe_r`. The elastic release from the back face reaches
// the probe at 0.78 µs, the lateral release from r = 5 mm later.
FlyerResult flyer_plate(double probe_r, double cutoff, const char* axis_correction = "none") {
  const test::ProbeTrace probe =
      test::run_plate_impact({steel_plastic(), 100.0, 5e-3, 3e-3, 5e-5, 1.5, cutoff, 0.76e-6, axis_correction},
                             {Vec2(probe_r, -2e-3)})[0];
  // The precursor amplitude is read where the stress rises slowest between the elastic arrival
  // d/c_L and the plastic wave's d/U (U from the jump solution): the knee between the two
  // waves. The plateau is read between the plastic wave and the back-face release.
  const MieGruneisen eos{kRho0, kC0, kS, kG0};
  double U = 0;
  plastic_plateau(eos, precursor(eos), 100.0, &U);
  const double cl = std::sqrt((kRho0 * kC0 * kC0 + 4 * kG / 3) / kRho0);
  const double t_el = 2e-3 / cl, t_pl = 2e-3 / U;
  std::vector<std::pair<double, double>> rise;
  for (std::size_t k = 0; k < probe.t.size(); ++k)
    if (probe.t[k] > t_el && probe.t[k] < t_pl) rise.emplace_back(probe.t[k], probe.axial[k]);
  const double plateau = probe.mean(probe.axial, 0.64e-6, 0.75e-6);
  double hel_sum = 0, slowest = 1e300;
  int hel_n = 1;
  const std::size_t w = 4;  // slope over 4 steps (≈ 0.01 µs)
  for (std::size_t k = w; k + w < rise.size(); ++k) {
    if (rise[k].second < 0.25 * precursor(eos).sigma) continue;
    const double slope = (rise[k + w].second - rise[k - w].second) / (rise[k + w].first - rise[k - w].first);
    if (slope < slowest) { slowest = slope; hel_sum = rise[k].second; }
  }
  return {hel_sum / hel_n, plateau};
}

void check_flyer(const FlyerResult& r) {
  const MieGruneisen eos{kRho0, kC0, kS, kG0};
  const WaveState hel = precursor(eos);
  const double plateau = plastic_plateau(eos, hel, 100.0);
  INFO("references: HEL " << hel.sigma / 1e9 << " GPa at u = " << hel.u << " m/s; plateau " << plateau / 1e9
                          << " GPa; simulated: precursor " << r.precursor / 1e9 << " GPa, plateau " << r.plateau / 1e9 << " GPa");
  CHECK(r.precursor == Approx(hel.sigma).epsilon(0.10));
  CHECK(r.plateau == Approx(plateau).epsilon(0.05));
}

}  // namespace

TEST_CASE("flyer-plate references from the jump conditions", "[unit][plasticity]") {
  // validation.md: HEL (ρ0C0² + 4G/3)·Y0/(2G) ≈ 0.80 GPa (0.804 with the nonlinear EOS); the
  // two-wave plateau ≈ 3.20 GPa (the hydrodynamic ρ0·Us·up alone would be 2.975 GPa).
  const MieGruneisen eos{kRho0, kC0, kS, kG0};
  const WaveState hel = precursor(eos);
  CHECK(hel.sigma == Approx((kRho0 * kC0 * kC0 + 4 * kG / 3) * kY0 / (2 * kG)).epsilon(0.01));
  CHECK(hel.u == Approx(20.0).epsilon(0.02));
  CHECK(plastic_plateau(eos, hel, 100.0) == Approx(3.20e9).epsilon(0.01));
}

TEST_CASE("flyer-plate impact in uniaxial strain, probe on the axis (issue 5)",
          "[long][known_gap][plasticity][!mayfail]") {
  // Known gap, measured with the paper's 2h cut-off: precursor and plateau far low on the axis
  // (plateau ≈ 1.7 GPa; 2.6 GPa with a 3h cut-off). The ring sums of the first rows do not balance
  // a uniform stress (tests/unit/operators_test.cpp: 3 % of P/(ρ d0)), so the axis rows gain a
  // spurious radial velocity whose hoop strain rate U_r/r yields them.
  check_flyer(flyer_plate(0.0, 2.0));
}

TEST_CASE("flyer-plate impact in uniaxial strain, probe on the axis, with the axis correction",
          "[long][known_gap][plasticity][!mayfail]") {
  // kernel.axis_correction = "uniform_stress" (the remedy docs/accuracy.md planned for the gap
  // above): the axis rows balance a uniform stress, so the uniaxial state should hold on the
  // axis as it does 1 mm off it. Measured (3h cut-off): precursor 0.785 GPa (−2.4 %), plateau
  // 3.02 GPa (−5.7 %, just outside the ±5 %), against 1.65 GPa (−49 %) with the paper's 2h
  // sums and 2.6 GPa (−19 %) with 3h, both uncorrected.
  check_flyer(flyer_plate(0.0, 3.0, "uniform_stress"));
}

TEST_CASE("flyer-plate impact in uniaxial strain, probe 1 mm off the axis, 3h cut-off",
          "[case][plasticity]") {
  // Away from the axis rows the uniaxial-strain state is reproduced: measured precursor and
  // plateau within the issue's ±10 % and ±5 %.
  check_flyer(flyer_plate(1e-3, 3.0));
}

TEST_CASE("P_min fracture: a particle driven below Pmin fails and carries no tension after",
          "[case][fracture]") {
  // A 1 mm flyer strikes a 2 mm target at 200 m/s (plane strain, wide). The compressive pulses
  // reflect from the free faces as tension of about ρ0·c·u/2 ≈ 4 GPa, far below Pmin = −0.5 GPa
  // (a low cut-off chosen so that this small scene spalls; the paper's −13 GPa is not reached by
  // wave reflection, validation.md). Failed particles must never show a negative pressure again.
  const json target = {{"type", "box"}, {"min", {-4e-3, -2e-3}}, {"max", {4e-3, 0.0}}};
  const json flyer = {{"type", "box"}, {"min", {-4e-3, 0.0}}, {"max", {4e-3, 1e-3}}};
  json sc = test::base_scene("plane_strain", json::array({test::body("target", target), test::body("flyer", flyer, 0, -200)}),
                             "csph", 1.2e-6);
  sc["materials"] = {{"steel", steel_plastic(275e6, -0.5e9)}};
  sc["time"] = {{"end_s", 1.2e-6}, {"cfl", 0.3}};
  Simulation sim(test::scene(sc));
  const auto& mods = sim.modules();
  CHECK(std::find(mods.begin(), mods.end(), "fracture_pmin") != mods.end());
  const auto& ps = sim.particles();
  int failed_max = 0;
  bool tension_after_failure = false;
  while (sim.time() < 1.2e-6) {
    sim.advance();
    REQUIRE(!sim.check());
    int failed = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.failed[i]) {
        ++failed;
        if (ps.p[i] < 0) tension_after_failure = true;
        if (ps.S[i].ddot(ps.S[i]) != 0) tension_after_failure = true;  // no deviatoric stress either
      }
    failed_max = std::max(failed_max, failed);
  }
  INFO("failed particles: " << failed_max);
  CHECK(failed_max > 0);
  CHECK_FALSE(tension_after_failure);
}

TEST_CASE("a scene without a fracture model or plasticity builds neither module", "[case][fracture]") {
  const json shape = {{"type", "box"}, {"min", {0.0, 0.0}}, {"max", {1e-3, 1e-3}}};
  Simulation sim(test::scene(test::base_scene("axisymmetric", json::array({test::body("b", shape)}))));
  const auto& m = sim.modules();
  CHECK(std::find(m.begin(), m.end(), "fracture_pmin") == m.end());
  CHECK(std::find(m.begin(), m.end(), "plasticity_von_mises") == m.end());
  CHECK(std::find(m.begin(), m.end(), "contact_csph") == m.end());  // one body: no contact
}
