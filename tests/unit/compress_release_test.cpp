// What the energy equation uses where the velocity gradient is normalized
// (kernel.gradient_correction "normalized", ContinuumParams::correct_gradient), tried on an
// elastic compress–release cycle of a thin plate.
//
// The continuity equation and the strain rate take the corrected gradient (exact for a linear
// velocity field, at free surfaces too); the energy equation keeps the plain, mass-weighted sums
// -Σ_j m_j (σ_i/ρ_i² + Π_ij/2)·(v_i − v_j)⊗∇W, the dual of the momentum sums, so that the
// bodies' total energy is conserved exactly. Where the kernel is truncated (a free surface, or
// the ring kernel's 2h cut-off everywhere) those plain sums are short of the true gradient by the
// kernel's moment matrix M: a particle's e rises as σ:(M·D)/ρ, not σ:D/ρ, so mid-cycle its e is
// not the thermodynamic ∫σ:dε/ρ0 — reported below (a surface row of the plate takes roughly
// half). Nothing is lost over a cycle: ρ, M and the elastic σ are functions of the
// configuration only (no rotation in uniaxial strain, so the Jaumann rate adds nothing), and the
// integral of a function of the state over a path that returns to where it began is zero. So
// the surface rows must come back to ρ0 and e = 0 up to the time integration's error. The
// tolerance: the Heun (trapezoidal) steps used here make an error of order (ω dt)²/12 of the
// cycle's amplitude, ω dt = 2π/N; with N = 400, 2.1e-5. Bound: 1e-4 of the peak (ρ: of the peak
// strain ε; e: of the peak thermodynamic e), five times that. The viscosity is off: it is
// irreversible by design (heats in compression, nothing back on release) and tested on its own
// (failed_viscosity_test.cpp). The motion is prescribed, v = (0, −ε̇(t) z) with
// ε̇ = ε π/T sin(2π t/T) (the plate compressed through its thickness to strain ε and back), so
// the test sees the rates alone and no wave.
#include <catch2/catch.hpp>
#include <cmath>

#include "physics/continuum.h"
#include "support.h"

using namespace csph;

namespace {

Sym4 deviator(const Sym4& d) {
  const double m = d.trace() / 3.0;
  return {d.rr - m, d.zz - m, d.rz, d.tt - m};
}

struct CycleResult {
  double surface_rho = 0, surface_e = 0;    // worst |ρ/ρ0 − 1| / ε and |e| / e_peak at the end
  double interior_rho = 0, interior_e = 0;  // the same for the interior rows
  double surface_peak = 0, interior_peak = 0;  // mean e / e_thermodynamic at peak compression
};

CycleResult compress_release(Geometry g, KernelType kernel, bool corrected) {
  ContinuumParams prm;
  prm.geometry = g;
  prm.kernel = kernel;
  prm.cutoff = 2.0;
  prm.correct_gradient = corrected;
  // 1.6 particles an h: no lattice distance sits within 1 % of the cut-off (3.2 d0; the nearest
  // are √10 and √13 d0), so no pair crosses it during the 0.1 % strain and the rates are smooth.
  test::LatticeBlock b = test::lattice_block(prm, 60, 12, 1.6);
  const double rho0 = 7850.0, K = 160e9, G = 80e9;  // a steel's bulk and shear moduli
  const double eps = 1e-3, T = 1e-6;
  const int N = 400;
  const double dt = T / N;
  const std::size_t n = b.ps.size();
  const double zmax = 5.5 * b.d0, reach = kernel_support(b.prm);
  std::vector<int> kind(n, 0);  // 1: a surface row (top or bottom), 2: an interior row
  for (std::size_t i = 0; i < n; ++i) {
    const double r = b.ps.x[i][0];
    const bool middle = r > std::max(reach + b.d0, g == Geometry::axisymmetric ? 20.0 * b.d0 : 0.0) &&
                        r < 60.0 * b.d0 - reach - b.d0;
    if (!middle) continue;
    const double z = std::abs(b.ps.x[i][1]);
    if (z > zmax - 0.5 * b.d0) kind[i] = 1;
    else if (z < zmax - reach) kind[i] = 2;
  }
  const auto rate = [&](double t) { return eps * M_PI / T * std::sin(2.0 * M_PI * t / T); };
  // Linear elastic stress of the state: P = K(ρ/ρ0 − 1); the deviator from the strain rates.
  const auto set_velocity_and_stress = [&](ParticleSet& ps, double t) {
    for (std::size_t i = 0; i < n; ++i) {
      ps.v[i] = Vec2(0.0, -rate(t) * ps.x[i][1]);
      ps.p[i] = K * (ps.rho[i] / rho0 - 1.0);
    }
  };
  const double e_thermo_peak = 0.5 * (K + 4.0 * G / 3.0) * eps * eps / rho0;  // uniaxial strain
  ParticleSet& ps = b.ps;
  double peak_s = 0, peak_i = 0;
  int ns = 0, ni = 0;
  for (int step = 0; step < N; ++step) {
    const double t = step * dt;
    // Heun: rates at the start, a full trial step, rates there, the mean of the two.
    set_velocity_and_stress(ps, t);
    continuum_rates(ps, b.nl, b.prm);
    const ParticleSet start = ps;
    const std::vector<double> drho0 = ps.drho, de0 = ps.de;
    const std::vector<Sym4> D0 = ps.D;
    const std::vector<Vec2> v0 = ps.v;
    for (std::size_t i = 0; i < n; ++i) {
      ps.x[i] += dt * v0[i];
      ps.rho[i] += dt * drho0[i];
      ps.e[i] += dt * de0[i];
    }
    b.nl = test::neighbors(ps, b.prm);
    set_velocity_and_stress(ps, t + dt);
    for (std::size_t i = 0; i < n; ++i) ps.S[i] = start.S[i] + dt * 2.0 * G * deviator(D0[i]);
    continuum_rates(ps, b.nl, b.prm);
    for (std::size_t i = 0; i < n; ++i) {
      ps.x[i] = start.x[i] + 0.5 * dt * (v0[i] + ps.v[i]);
      ps.rho[i] = start.rho[i] + 0.5 * dt * (drho0[i] + ps.drho[i]);
      ps.e[i] = start.e[i] + 0.5 * dt * (de0[i] + ps.de[i]);
      ps.S[i] = start.S[i] + dt * G * (deviator(D0[i]) + deviator(ps.D[i]));
    }
    b.nl = test::neighbors(ps, b.prm);
    if (step + 1 == N / 2)  // peak compression
      for (std::size_t i = 0; i < n; ++i) {
        if (kind[i] == 1) peak_s += ps.e[i] / e_thermo_peak, ++ns;
        if (kind[i] == 2) peak_i += ps.e[i] / e_thermo_peak, ++ni;
      }
  }
  REQUIRE(ns > 20);
  REQUIRE(ni > 20);
  CycleResult r;
  r.surface_peak = peak_s / ns;
  r.interior_peak = peak_i / ni;
  for (std::size_t i = 0; i < n; ++i) {
    const double drho = std::abs(ps.rho[i] / rho0 - 1.0) / eps, de = std::abs(ps.e[i]) / e_thermo_peak;
    if (kind[i] == 1) r.surface_rho = std::max(r.surface_rho, drho), r.surface_e = std::max(r.surface_e, de);
    if (kind[i] == 2) r.interior_rho = std::max(r.interior_rho, drho), r.interior_e = std::max(r.interior_e, de);
  }
  return r;
}

void check_cycle(const CycleResult& r, const char* what) {
  INFO(what << ": at the end, surface rows |ρ/ρ0 − 1|/ε " << r.surface_rho << ", |e|/e_peak " << r.surface_e
            << "; interior " << r.interior_rho << ", " << r.interior_e << ". At peak compression e/e_thermodynamic: "
            << "surface rows " << r.surface_peak << ", interior " << r.interior_peak);
  CHECK(r.surface_rho < 1e-4);
  CHECK(r.surface_e < 1e-4);
  CHECK(r.interior_rho < 1e-4);
  CHECK(r.interior_e < 1e-4);
  // The statement above, measured: mid-cycle the surface rows' e is short of the thermodynamic
  // value (their plain sums see about half a kernel), yet not zero or reversed.
  CHECK(r.surface_peak > 0.2);
  CHECK(r.surface_peak < 0.9);
}

}  // namespace

TEST_CASE("normalized gradient: a thin plate's surface rows return to rho0 and e = 0 after an elastic cycle",
          "[unit][energy]") {
  SECTION("plane strain, cubic spline") {
    const CycleResult r = compress_release(Geometry::plane_strain, KernelType::cubic_spline, true);
    check_cycle(r, "plane strain cubic spline");
    // The compact kernel's interior sums are complete: the interior's e is the thermodynamic one
    // to the lattice's second-moment error (1e-3 for the cubic spline at 1.6 particles an h).
    // Measured: interior 0.993, surface rows 0.496; at the end 4e-10 (ρ) and 8e-7 (e) of the
    // peaks (the trapezoidal errors of the compression and the release cancel on a symmetric cycle).
    CHECK(r.interior_peak == Approx(1.0).epsilon(0.01));
  }
  SECTION("axisymmetric, ring kernel cut at 2h (the robust preset's)") {
    const CycleResult r = compress_release(Geometry::axisymmetric, KernelType::gaussian_ring, true);
    check_cycle(r, "axisymmetric ring kernel 2h");
    // The 2h cut-off drops 6.7 % of the Gaussian's gradient moment (operators_test.cpp): the
    // plain energy sums take 93 % of the thermodynamic e in the interior too, while ρ (the
    // corrected gradient) is exact; the momentum sums are as short, so total energy balances.
    // Measured: interior 0.946, surface rows 0.473.
    CHECK(r.interior_peak == Approx(0.933).epsilon(0.02));
  }
}
