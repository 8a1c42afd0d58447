// The area-weighted axisymmetric formulation (compact kernels, continuum_area.cpp): operators on
// linear and quadratic fields away from and next to the axis, a uniform stress, the energy
// equation's sign, summation density, exact axial momentum and the momentum–energy duality.
//
// Reference figures of the ring kernel on the same lattice (tests/unit/operators_test.cpp,
// NPH 1.65, converged 4h cut-off): L_rr of U^r = λr 2.5 % off in the first five rows, L_zz of
// U^z = λz 3.5 % on the first row, a uniform pressure leaves |a| = 3.2 % of P/(ρ d0) there.
// Every bound below is a measured figure rounded up (the measured value is in the comment).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support.h"

using namespace csph;

namespace {

using Block = test::LatticeBlock;

Block make_block(KernelType k, bool correct = false, int nr = 30, int nz = 30, double nph = 1.65,
                 double r0 = 0.0) {
  ContinuumParams prm;
  prm.geometry = Geometry::axisymmetric;
  prm.kernel = k;
  prm.correct_gradient = correct;
  return test::lattice_block(prm, nr, nz, nph, r0);
}

bool interior(const Block& b, std::size_t i) { return test::lattice_interior(b, i); }
bool near_axis(const Block& b, std::size_t i) { return b.ps.x[i][0] < 5.0 * b.d0; }

// Worst errors near the axis (first five rows) and beyond, of one measured quantity.
struct Errors {
  double near = 0, far = 0;
  void add(bool is_near, double e) { (is_near ? near : far) = std::max(is_near ? near : far, std::abs(e)); }
};

const char* name(KernelType k) { return to_string(k); }

}  // namespace

TEST_CASE("area-weighted: velocity gradient of U^r = λr and U^z = λz, every row", "[unit][area]") {
  // Linear fields smooth through the axis: the images make the first rows as good as the
  // interior, so the error is the lattice's second-moment sum Σ A g d_r² − 1, the same on every
  // row. Measured (NPH 1.65): cubic spline 8.6e-3, Wendland C2 5.7e-3, near and far alike. The
  // ring kernel (converged 4h cut-off): 2.5 % near the axis, 1e-4 beyond; with the paper's 2h
  // cut-off 6.7 % everywhere.
  const double lambda = 100.0;
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    Block b = make_block(k);
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.0);
    continuum_rates(b.ps, b.nl, b.prm);
    Errors rr, tt, zz;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      rr.add(near_axis(b, i), b.ps.D[i].rr / lambda - 1.0);
      tt.add(near_axis(b, i), b.ps.D[i].tt / lambda - 1.0);
      zz.add(near_axis(b, i), b.ps.D[i].zz / lambda);
    }
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, lambda * b.ps.x[i][1]);
    continuum_rates(b.ps, b.nl, b.prm);
    Errors lzz;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      if (interior(b, i)) lzz.add(near_axis(b, i), b.ps.D[i].zz / lambda - 1.0);
    INFO(name(k) << ": U^r = λr: L_rr near " << rr.near << ", far " << rr.far << "; L_tt near " << tt.near
                 << ", far " << tt.far << "; |L_zz| " << std::max(zz.near, zz.far) << "; U^z = λz: L_zz near "
                 << lzz.near << ", far " << lzz.far);
    const double bound = k == KernelType::cubic_spline ? 1e-2 : 7e-3;
    CHECK(std::max({rr.near, rr.far, tt.near, tt.far, lzz.near, lzz.far}) < bound);
    CHECK(std::max(zz.near, zz.far) < 1e-9);
  }
}

TEST_CASE("area-weighted: normalized gradient makes linear fields exact on every row", "[unit][area]") {
  const double lambda = 100.0;
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    Block b = make_block(k, true);
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.5 * lambda * b.ps.x[i][1]);
    continuum_rates(b.ps, b.nl, b.prm);
    double worst = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      worst = std::max({worst, std::abs(b.ps.D[i].rr / lambda - 1.0), std::abs(b.ps.D[i].tt / lambda - 1.0),
                        std::abs(b.ps.D[i].zz / lambda - 0.5), std::abs(b.ps.D[i].rz / lambda)});
    }
    INFO(name(k) << ": worst error " << worst);
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("area-weighted: velocity gradient of a quadratic field", "[unit][area]") {
  // U = (λ r z, κ (r² + z²)) is smooth through the axis (U^r odd, U^z even in r):
  // L_rr = λz, L_rz = λr, L_zr = 2κr, L_zz = 2κz, L_θθ = λz. Errors relative to the local
  // gradient scale λ(r + |z| + h). The plain sums carry the lattice's moment-sum error (as for
  // linear fields); the normalized gradient removes it and leaves the second-order truncation.
  // Measured, cubic spline, NPH 1.65: plain 8.6e-3 on every row; normalized: round-off (measured 4e-15: the symmetric lattice
  // cancels the second-order term, and the correction the moment error).
  const double lambda = 1e6, kappa = 5e5, h = 1e-4;
  for (bool correct : {false, true}) {
    Block b = make_block(KernelType::cubic_spline, correct);
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      const double r = b.ps.x[i][0], z = b.ps.x[i][1];
      b.ps.v[i] = Vec2(lambda * r * z, kappa * (r * r + z * z));
    }
    continuum_rates(b.ps, b.nl, b.prm);
    Errors e;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      const double r = b.ps.x[i][0], z = b.ps.x[i][1];
      const double Lrz = lambda * r, Lzr = 2 * kappa * r;
      const double err = std::max({std::abs(b.ps.D[i].rr - lambda * z), std::abs(b.ps.D[i].tt - lambda * z),
                                   std::abs(b.ps.D[i].zz - 2 * kappa * z),
                                   std::abs(b.ps.D[i].rz - 0.5 * (Lrz + Lzr)),
                                   std::abs(b.ps.spin[i] - 0.5 * (Lrz - Lzr))});
      e.add(near_axis(b, i), err / (lambda * (r + std::abs(z) + h)));
    }
    INFO((correct ? "normalized" : "plain") << ": worst relative error near the axis " << e.near << ", beyond "
                                             << e.far);
    CHECK(std::max(e.near, e.far) < (correct ? 1e-12 : 1e-2));
  }
}

TEST_CASE("area-weighted: hoop rate of a uniform radial velocity", "[unit][area]") {
  // U^r = const: L_θθ = U/r exactly, L_rr = 0 (the odd image makes U^r a step through the
  // axis, so the first rows see it). Measured beyond the tenth row: L_tt 8.6e-3 (the moment
  // sum, as above), |L_rr|·r/U below 1e-15 (lattice symmetry). The ring kernel: 1 % and 1.3 %.
  Block b = make_block(KernelType::cubic_spline, false, 50, 24);
  const test::HoopRateErrors e = test::uniform_radial_velocity(b, 3.0);
  INFO("L_tt error " << e.tt << ", |L_rr|/(U/r) " << e.rr);
  CHECK(e.tt < 1e-2);
  CHECK(e.rr < 1e-9);
}

TEST_CASE("area-weighted: a uniform stress exerts no force, on the axis included", "[unit][area]") {
  // σ_rr = σ_θθ = P − s, σ_zz = P + 2s, σ_rz = 0 is a uniform 3D stress (equilibrium). The hoop
  // force σθθ·G/(ρη) cancels the i-terms' ∂η/∂r exactly and the j-terms vanish by the
  // symmetry of the lattice with its images, so the acceleration is round-off on every row
  // (the ring kernel: 3.2 % of P/(ρ d0) near the axis).
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    for (bool correct : {false, true}) {
      Block b = make_block(k, correct);
      const double P = 1e8, s = 3e7;
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        b.ps.p[i] = P;
        b.ps.S[i] = Sym4{s, -2 * s, 0.0, s};
      }
      continuum_rates(b.ps, b.nl, b.prm);
      const double scale = P / (7850.0 * b.d0);
      Errors a;
      for (std::size_t i = 0; i < b.ps.size(); ++i)
        if (interior(b, i)) a.add(near_axis(b, i), b.ps.dv[i].norm() / scale);
      INFO(name(k) << (correct ? ", normalized" : "") << ": |a|/(P/ρd0) near the axis " << a.near << ", beyond "
                   << a.far);
      CHECK(a.near < 1e-10);
      CHECK(a.far < 1e-10);
    }
  }
}

namespace {

// Accelerations of P = P0 + k z (dv_z/dt = −k/ρ) and of P = P0 + k r²/h (even in r, smooth
// through the axis: dv_r/dt = −2kr/(hρ)); worst errors relative to k/ρ and to 2k(r + h)/(hρ)
// (the radial gradient's size one smoothing length out), near the axis and beyond.
struct GradientErrors {
  Errors axial, radial;
};
GradientErrors pressure_gradients(Block b) {
  const double k = 1e12, P0 = 1e8, h = b.prm.h, rho = 7850.0;
  GradientErrors e;
  for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.p[i] = P0 + k * b.ps.x[i][1];
  continuum_rates(b.ps, b.nl, b.prm);
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if (interior(b, i)) e.axial.add(near_axis(b, i), b.ps.dv[i][1] / (-k / rho) - 1.0);
  for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.p[i] = P0 + k * b.ps.x[i][0] * b.ps.x[i][0] / h;
  continuum_rates(b.ps, b.nl, b.prm);
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i)) continue;
    const double r = b.ps.x[i][0];
    e.radial.add(near_axis(b, i), (b.ps.dv[i][0] + 2.0 * k * r / (h * rho)) / (2.0 * k * (r + h) / (h * rho)));
  }
  return e;
}

}  // namespace

TEST_CASE("area-weighted: pressure gradients beyond 2h of the axis", "[unit][area]") {
  // The lattice's moment sum, as for the velocity gradient: measured 8.6e-3 axial, 2.5e-2 radial
  // (the quadratic field's O(h²) smoothing term at r ≈ 2h; the ring kernel: 5e-6).
  const GradientErrors a = pressure_gradients(make_block(KernelType::cubic_spline));
  INFO("axial " << a.axial.far << ", radial " << a.radial.far);
  CHECK(a.axial.far < 1e-2);
  CHECK(a.radial.far < 3e-2);
}

TEST_CASE("area-weighted: pressure gradients within 2h of the axis, to the ring kernel's 5 %",
          "[long][known_gap][area][!mayfail]") {
  // Known gap, measured on the first five rows: axial 38 %, radial 116 % of the gradient one h
  // out. The ring kernel on the same lattice (converged 4h cut-off): 3.0 % and 1.9 %.
  // Axial: the axial momentum takes no images (they would break its pairwise antisymmetry), so
  // the first rows see a cut kernel. Radial: the sums smooth ∇(η s) and divide by η ∝ r, so
  // their O(h²) smoothing error grows like h²/r² on the first rows. A difference-form radial
  // equation (measured: 0.6 % here) ran unstable in the rod impact, and scaling each pair's axial
  // force by the symmetric 2/(R_i + R_j), R the real-to-imaged zz moment ratio (measured: axial
  // 10 % here), raised the rod's energy error to 1.25 % without improving its contact, so
  // neither is used. A uniform
  // stress and linear velocity fields are exact there (tests above), and the flyer plate's axis
  // plateau matches the off-axis one (tests/cases/area_weighted_flyer_test.cpp).
  ContinuumParams ring;
  ring.cutoff = 4.0;
  const GradientErrors a = pressure_gradients(make_block(KernelType::cubic_spline));
  const GradientErrors g = pressure_gradients(test::lattice_block(ring, 30, 30, 1.65));
  INFO("area-weighted: axial " << a.axial.near << ", radial " << a.radial.near << "; ring kernel: axial "
                               << g.axial.near << ", radial " << g.radial.near);
  CHECK(a.axial.near < 0.05);
  CHECK(a.radial.near < 0.05);
}

TEST_CASE("area-weighted: energy equation, uniform radial expansion under pressure", "[unit][area]") {
  // div U = 2λ, so de/dt = −2λP/ρ; to the moment-sum error (measured 8.6e-3), axis included.
  Block b = make_block(KernelType::cubic_spline);
  const double worst = test::expansion_heating_error(b, 50.0, 1e8, true);
  INFO("worst relative error of de/dt " << worst);
  CHECK(worst < 1e-2);
}

TEST_CASE("area-weighted: summation density of a uniform lattice, axis included", "[unit][area]") {
  // η = Σ ±m_j W smooths the odd-extended 2πρr, exact for a linear function up to the
  // lattice's zeroth-moment sum. Measured: cubic spline 2.3e-3, Wendland C2 3.6e-3, the same on
  // every row (the ring kernel: +3 % on the first row, 1e-3 beyond the third).
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    Block b = make_block(k);
    std::vector<double> rho;
    summation_density(b.ps, b.nl, b.prm, rho);
    Errors e;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      if (interior(b, i)) e.add(near_axis(b, i), rho[i] / 7850.0 - 1.0);
    INFO(name(k) << ": density error near the axis " << e.near << ", beyond " << e.far);
    CHECK(std::max(e.near, e.far) < (k == KernelType::cubic_spline ? 3e-3 : 5e-3));
  }
}

namespace {

// A jittered lattice with random velocities, pressures and deviatoric stresses.
Block random_block(KernelType k, double r0, double alpha, bool correct = false) {
  Block b = make_block(k, correct, 16, 16, 1.65, r0);
  b.prm.alpha = b.prm.beta = alpha;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    b.ps.x[i] += 0.2 * b.d0 * Vec2(u(rng), u(rng));
    b.ps.x[i][0] = std::abs(b.ps.x[i][0]);
    b.ps.v[i] = Vec2(20 * u(rng), 20 * u(rng));
    b.ps.rho[i] = 7850.0 * (1 + 0.01 * u(rng));
    b.ps.p[i] = 1e8 * u(rng);
    const double srr = 3e7 * u(rng), szz = 3e7 * u(rng);
    b.ps.S[i] = Sym4{srr, szz, 2e7 * u(rng), -srr - szz};
  }
  b.nl = test::neighbors(b.ps, b.prm);
  return b;
}

}  // namespace

TEST_CASE("area-weighted: axial momentum exact, energy dual away from the axis", "[unit][area]") {
  // The z-components of the pair forces are antisymmetric: Σ m dv_z = 0 to round-off, whatever
  // the fields, next to the axis too (images carry no axial force). Away from the axis
  // (r > 2h everywhere), momentum and energy use the same pair brackets and the hoop force is
  // dual to the hoop work: Σ m (v·dv + de) = 0 to round-off, viscosity included. Next to the
  // axis the images' radial stress terms are not dual to their gradient terms: the mismatch is
  // measured: 2.6e-4 of the power scale Σ m |v·dv| with these random fields (a rod's energy
  // balance is tested in tests/cases/area_weighted_rod_test.cpp). The same holds with the
  // normalized gradient: de/dt takes the raw sums, dual to the forces, and the corrected
  // gradient drives only the stress and density. (Before, de/dt took the corrected one:
  // Σ m (v·dv + de) was 3.6e-3 to 4.8e-3 of the power scale on these fields, away from the
  // axis too.)
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    for (double r0 : {0.0, 3e-4})
    for (bool correct : {false, true}) {
      Block b = random_block(k, r0, 1.0, correct);
      continuum_rates(b.ps, b.nl, b.prm);
      double pz = 0, pz_scale = 0, power = 0, power_scale = 0;
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        pz += b.ps.m[i] * b.ps.dv[i][1];
        pz_scale += std::abs(b.ps.m[i] * b.ps.dv[i][1]);
        const double kin = b.ps.m[i] * b.ps.v[i].dot(b.ps.dv[i]);
        power += kin + b.ps.m[i] * b.ps.de[i];
        power_scale += std::abs(kin);
      }
      INFO(name(k) << (correct ? " normalized" : " plain") << ", block from r = " << r0 << ": Σ m dv_z / Σ|m dv_z| = " << pz / pz_scale
                   << ", Σ m (v·dv + de) / Σ |m v·dv| = " << power / power_scale);
      CHECK(std::abs(pz / pz_scale) < 1e-12);
      if (r0 > 0.0) CHECK(std::abs(power / power_scale) < 1e-12);
      else CHECK(std::abs(power / power_scale) < 1e-3);
    }
  }
}

TEST_CASE("area-weighted: free-surface hoop rate and hoop force (Taylor-foot runaway)", "[unit][area]") {
  // The cause of the foot particles of a Taylor bar ejected along the anvil (issue 11): at a
  // free outer surface the sum estimate G/η of ∂η/∂r/η (η = 2πρr) tends to −1/h, not 1/r,
  // because the kernel sum misses the material beyond the surface. The hoop rate of an
  // expanding rim came out compressive and r/h times too large, and its hoop tension pushed it
  // outward instead of pulling it in: a runaway. The difference form −Σ A_j (η_j − η_i) g d_r/η_i
  // has the right sign and order at the surface, where it sees half a kernel (so about half of
  // 1/r with the plain sums; the normalized gradient divides the hoop rate by the moment M_rr).
  // Kinematics: a ring at radius r moving out at U has hoop rate U/r; a hoop tension σ pulls it
  // in at σ/(ρ r). Block of 12 × 30 particles beyond r0 = 40 d0 (r/h ≈ 27), the outer two rows
  // (the free surface) checked away from the top and bottom faces.
  // Measured, plain sums: hoop rate and force 0.50 of exact on the outer row (cubic spline and
  // Wendland C2), right sign on every row; normalized hoop rate to round-off. Before the fix:
  // hoop rate −21 × U/r and a hoop force of 21 × the exact pull, outward, on the outer row.
  for (KernelType k : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    for (bool correct : {false, true}) {
      Block b = make_block(k, correct, 12, 30, 1.5, 40 * 1e-4 / 1.5);
      const double U = 10.0, sigma = 1e8;  // outward speed; hoop tension (tension-positive)
      double rmax = 0;
      for (const auto& x : b.ps.x) rmax = std::max(rmax, x[0]);
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        b.ps.v[i] = Vec2(U, 0.0);
        b.ps.S[i] = Sym4{-sigma / 3.0, -sigma / 3.0, 0.0, 2.0 * sigma / 3.0};  // deviator of σ_θθ = σ
        b.ps.p[i] = -sigma / 3.0;                                              // P = −tr σ/3
      }
      continuum_rates(b.ps, b.nl, b.prm);
      double rate_err = 0, force_err = 0;
      bool signs = true;
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        const double r = b.ps.x[i][0], z = b.ps.x[i][1];
        if (std::abs(z) > 8 * b.d0) continue;  // away from the top and bottom faces
        // σ_rr = σ_zz = 0: only the hoop stress acts, a_r = −σ/(ρ r) on every row.
        const double ar_exact = -sigma / (b.ps.rho[i] * r);
        if (!(b.ps.dv[i][0] < 0.0) || !(b.ps.D[i].tt > 0.0)) signs = false;
        if (r > rmax - 2.0 * b.d0) {
          rate_err = std::max(rate_err, std::abs(b.ps.D[i].tt / (U / r) - 1.0));
          force_err = std::max(force_err, std::abs(b.ps.dv[i][0] / ar_exact - 1.0));
        }
      }
      INFO(name(k) << (correct ? " normalized" : " plain") << ": outer rows: hoop rate error " << rate_err
                   << ", hoop force error " << force_err);
      CHECK(signs);
      CHECK(force_err < 0.6);
      CHECK(rate_err < (correct ? 0.02 : 0.6));
    }
  }
}
