// Area-weighted axisymmetric SPH: a 2D compact kernel in the meridian plane (r, z) with explicit
// hoop terms (Brookshaw 2003; García-Senz, Relaño, Cabezón & Bravo 2009, MNRAS 392, 346), the
// cheaper alternative to the ring kernel (docs/method.md, "Area-weighted formulation"). Selected by
// an axisymmetric scene with kernel.type "cubic_spline" or "wendland_c2".
//
// Each particle is still a ring of mass m = 2π r ρ A (A its meridian area), so Σ m v is the 3D
// body's momentum. Multiplying the cylindrical equations by r turns the meridian part into a 2D
// divergence of r·σ, which symmetric 2D SPH discretises with the "planar density" η = 2π r ρ
// (mass per unit meridian area) in place of ρ. With σ compression-positive, s = σ/ρ,
// A_j = m_j/η_j, ∇_i W = −g d, d = x_i − x_j, r̃ = max(r, d/4) (d the particle spacing):
//
//   gradient:   L_i,ab  = Σ_j A_j g (v_i − v_j)_a d_b,          L_θθ = v_r,i κ_i
//   momentum:   dv_i/dt = Σ_j m_j g (s_i/η_j + s_j/η_i + Π̂_ij) · d  +  e_r sθθ_i κ_i
//   continuity: dρ_i/dt = −ρ_i (L_rr + L_zz + L_θθ)
//   energy:     de_i/dt = −s_i : L_i − ½ Σ_j m_j g Π̂_ij (v_ij · d)
//
// κ_i ≈ 1/r is the hoop factor: the kernel estimate of (∂η/∂r)/η in difference form,
// κ_i = −Σ_j A_j (η_j − η_i) g d_r / η_i = G_i/η_i + S_r,i, with G_i = −Σ_j m_j g d_r the sum
// estimate of ∂η/∂r (→ 2πρ) and S_r,i = Σ_j A_j g d_r the Shepard gradient (0 inside a regular
// lattice). Inside, κ = G/η, and the hoop force cancels the j-terms Σ m_j g s_j/η_i · d of a
// uniform stress exactly rather than to the lattice's moment error. At a free surface G/η alone
// tends to −1/h (the sum misses the material outside): the hoop rate of an expanding rim then
// came out compressive and r/h times too large and its hoop tension pushed it outward — the
// runaway that ejected a Taylor bar's foot particles along the anvil at 4× the impact speed
// (tests/unit/area_weighted_test.cpp, "free-surface hoop"). The difference form keeps the
// sign and the order (half of 1/r at the surface row with the plain sums, as every SPH sum
// there; the normalized gradient divides the hoop rate by M_rr). Π̂_ij = Π_ij/(π (r̃_i + r̃_j)) is
// the Monaghan–Gingold term (docs/method.md, "Artificial viscosity") in the units of s/η. The
// gradient weights A_j (not m_j/η_i) keep the operator
// Near the axis (within 2h) the kernel would be cut by r = 0. Each neighbour j (and i itself)
// gets an image at (−r_j, z_j) with mass −m_j (the odd extension of η = 2πρr, a linear
// function through the axis), area A_j, velocity (−v_r, v_z) and σ_rz reversed (U^r and σ_rz
// are odd in r for a smooth axisymmetric field):
//   - in the velocity gradient, every component: linear fields come out on the first rows as
//     on the interior ones, and η and G in the density and hoop terms;
//   - in the radial momentum, as an image particle: a uniform stress then gives no radial force
//     on any row. The axial momentum takes no image terms: they would not be pairwise
//     antisymmetric, so an axial stress gradient within 2h of the axis sees the cut kernel;
//   - the viscosity acts between a particle and the images in r only (it resists convergence on
//     the axis); its heating is that force's work, so it conserves energy.
// Known limit near the axis (tests/unit/area_weighted_test.cpp, measured on the first five
// rows): a uniform stress and linear velocity fields are exact there, but a stress gradient is
// not — an axial one is 38 % off (no images in the axial momentum: the first rows see a cut
// kernel), a radial quadratic one 116 % of the gradient one h out (the sums smooth ∇(η s) and
// divide by η ∝ r, so their O(h²) smoothing error grows like h²/r²). The ring kernel: 3 % and
// 2 %. A difference-form radial equation cures the second on a lattice but ran unstable in the
// rod impact.
// The images' radial stress terms are not dual to the gradient's image terms, so within 2h of
// the axis energy is conserved only to the discretisation error (measured in
// tests/unit/area_weighted_test.cpp and the rod case). r̃ keeps the 1/r terms finite for a
// particle that comes closer to the axis than d/4 (the first row starts at d/2); there,
// v_r/r → ∂v_r/∂r and L_θθ = L_rr is used. The gradient correction
// (kernel.gradient_correction "normalized") multiplies L by the inverse moment matrix of the
// same sums (images included), and L_θθ by 1/M_rr, so linear fields are exact on every row;
// de/dt keeps the raw sums (above).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kernel/cubic_spline.h"
#include "kernel/wendland_c2.h"
#include "physics/continuum.h"

namespace csph {

namespace {

template <class Kernel2D>
void area_rates_loop(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  const Kernel2D kernel{prm.h};
  const int n = int(ps.size());
  const double h = prm.h, alpha = prm.alpha, beta = prm.beta;
  const double eps_h2 = 0.01 * h * h;
  const double rc2 = kernel.support() * kernel.support();
  const bool correct = prm.correct_gradient;
  const bool viscous = alpha > 0.0 || beta > 0.0;  // off: the viscosity is not evaluated at all

  // Per particle: s = σ/ρ (compression-positive), 1/η with η = 2π r̃ ρ, A = m/η, r̃.
  struct Local {
    double rr, zz, rz, tt;
    double ieta, area, rt;
  };
  std::vector<Local> loc(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double rt = std::max(ps.x[i][0], 0.25 * ps.spacing[i]);
    const double ieta = 1.0 / (2.0 * M_PI * rt * ps.rho[i]);
    const double irho = 1.0 / ps.rho[i];
    const Sym4& S = ps.S[i];
    loc[i] = {(ps.p[i] - S.rr) * irho, (ps.p[i] - S.zz) * irho, -S.rz * irho, (ps.p[i] - S.tt) * irho,
              ieta, ps.m[i] * ieta, rt};
  }
  std::vector<double> cv;  // the viscosity's sound speed per particle: c, or c·f with Balsara's f
  viscosity_sound_speeds(ps, prm, cv);

  // Π̂_ij of the Monaghan–Gingold viscosity for relative velocity u and separation d.
  auto viscosity = [&](int i, int j, double ur, double uz, double dr, double dz, double d2,
                       double& mumax) {
    if (!viscous) return 0.0;
    const double vd = ur * dr + uz * dz;
    if (vd >= 0.0) return 0.0;
    const double mu = h * vd / (d2 + eps_h2);
    mumax = std::max(mumax, -mu);
    const double cbar = 0.5 * (cv[i] + cv[j]);
    const double rhobar = 0.5 * (ps.rho[i] + ps.rho[j]);
    return (-alpha * cbar * mu + beta * mu * mu) / rhobar / (M_PI * (loc[i].rt + loc[j].rt));
  };

#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    const double ri = ps.x[i][0], zi = ps.x[i][1];
    const double uri = ps.v[i][0], uzi = ps.v[i][1];
    const Local li = loc[i];
    double ar = 0, az = 0, evis = 0, mumax = 0;
    double Lrr = 0, Lrz = 0, Lzr = 0, Lzz = 0;  // velocity gradient ∂v_a/∂x_b
    double Mrr = 0, Mrz = 0, Mzz = 0;           // the same sums of the field x (correction)
    double G = 0;                               // −Σ m_j g d_r (→ ∂η/∂r = 2πρ inside)
    double Sr = 0;                              // Σ A_j g d_r: the Shepard gradient (0 inside)
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const int j = nl.index[k];
      const double rj = ps.x[j][0];
      const double dz = zi - ps.x[j][1];
      const double mj = ps.m[j];
      const Local lj = loc[j];
      const double urj = ps.v[j][0], uzj = ps.v[j][1];
      // s_i/η_j and s_j/η_i (an image has η_j' = −η_j, so it takes the same with signs).
      const double ai_rr = li.rr * lj.ieta, ai_zz = li.zz * lj.ieta, ai_rz = li.rz * lj.ieta;
      const double aj_rr = lj.rr * li.ieta, aj_zz = lj.zz * li.ieta, aj_rz = lj.rz * li.ieta;

      // The particle j itself (j = i contributes nothing: d = 0).
      const double dr = ri - rj;
      const double d2 = dr * dr + dz * dz;
      if (d2 < rc2 && j != i) {
        const double g = kernel.grad_factor(std::sqrt(d2));
        const double gm = g * mj, ga = g * lj.area;
        const double pi_ij = viscosity(i, j, uri - urj, uzi - uzj, dr, dz, d2, mumax);
        const double trz = ai_rz + aj_rz;
        ar += gm * ((ai_rr + aj_rr + pi_ij) * dr + trz * dz);
        az += gm * (trz * dr + (ai_zz + aj_zz + pi_ij) * dz);
        Lrr += ga * (uri - urj) * dr; Lrz += ga * (uri - urj) * dz;
        Lzr += ga * (uzi - uzj) * dr; Lzz += ga * (uzi - uzj) * dz;
        if (correct) { Mrr += ga * dr * dr; Mrz += ga * dr * dz; Mzz += ga * dz * dz; }
        G -= gm * dr;
        Sr += ga * dr;
        evis += gm * pi_ij * ((uri - urj) * dr + (uzi - uzj) * dz);
      }

      // Its image at (−r_j, z_j): mass −m_j, area A_j, velocity (−v_r, v_z), σ_rz reversed.
      const double dri = ri + rj;
      const double d2i = dri * dri + dz * dz;
      if (d2i < rc2) {
        const double g = kernel.grad_factor(std::sqrt(d2i));
        const double gm = g * mj, ga = g * lj.area;
        // Radial momentum: (−m_j) g (s_i/(−η_j) + s̃_j/η_i) · d'.
        ar += gm * ((ai_rr - aj_rr) * dri + (ai_rz + aj_rz) * dz);
        // Viscosity against the image, radial only; relative velocity (v_r,i + v_r,j, v_z,ij).
        const double pi_im = viscosity(i, j, uri + urj, uzi - uzj, dri, dz, d2i, mumax);
        ar += gm * pi_im * dri;
        evis += gm * pi_im * (uri + urj) * dri;
        // Gradient: A_j (v_j' − v_i) ⊗ ∇W' = A_j g' (v_i − v_j') ⊗ d'.
        Lrr += ga * (uri + urj) * dri; Lrz += ga * (uri + urj) * dz;
        Lzr += ga * (uzi - uzj) * dri; Lzz += ga * (uzi - uzj) * dz;
        if (correct) { Mrr += ga * dri * dri; Mrz += ga * dri * dz; Mzz += ga * dz * dz; }
        G += gm * dri;
        Sr += ga * dri;
      }
    }
    // The velocity gradient of the energy equation: the raw sums, dual to the pair forces (the
    // corrected one below would break the semi-discrete energy balance).
    const double Err = Lrr, Erz = Lrz, Ezr = Lzr, Ezz = Lzz;
    if (correct) {
      // L ← L·M⁻¹ with M the (symmetric) moment matrix of the same sums: exact for linear
      // fields; skipped where M is near-singular.
      const double det = Mrr * Mzz - Mrz * Mrz, tr = 0.5 * (Mrr + Mzz);
      if (tr > 0.0 && det > 0.05 * tr * tr) {
        auto apply = [&](double& lr, double& lz) {
          const double r = (lr * Mzz - lz * Mrz) / det, z = (lz * Mrr - lr * Mrz) / det;
          lr = r;
          lz = z;
        };
        apply(Lrr, Lrz);
        apply(Lzr, Lzz);
      }
    }
    // Hoop factor κ ≈ 1/r: the kernel estimate of ∂η/∂r / η in difference form,
    // κ = (G + η_i S_r)/η_i = −Σ_j A_j (η_j − η_i) g d_r / η_i. The sum form G/η alone is
    // truncated at a free surface, where it tends to −1/h instead of 1/r: the hoop force
    // s_θθ κ then pushes an expanding rim outward with r/h times the true hoop pull, and the
    // hoop rate v_r κ has the wrong sign — the runaway that ejected the foot particles of a
    // Taylor bar along the anvil (tests/unit/area_weighted_test.cpp, "free-surface hoop").
    // Inside, S_r = 0 on a regular lattice and κ = G/η balances a uniform stress exactly.
    const bool off_axis = ri >= li.rt;
    const double kappa = G * li.ieta + Sr;
    const double Ltt_raw = off_axis ? uri * kappa : Err;
    double Ltt = off_axis ? uri * kappa : Lrr;
    if (correct && off_axis && Mrr > 0.25) Ltt /= Mrr;  // a free surface has M_rr ≈ 0.5
    ps.dv[i] = Vec2(ar + li.tt * kappa, az);
    ps.drho[i] = -ps.rho[i] * (Lrr + Lzz + Ltt);
    ps.de[i] = prm.energy ? -(li.rr * Err + li.rz * (Erz + Ezr) + li.zz * Ezz + li.tt * Ltt_raw) - 0.5 * evis : 0.0;
    ps.D[i] = Sym4{Lrr, Lzz, 0.5 * (Lrz + Lzr), Ltt};
    ps.spin[i] = 0.5 * (Lrz - Lzr);
    ps.mu_max[i] = mumax;
  }
}

// η_i = Σ_j m_j W_ij − Σ_images m_j W_ij', then ρ_i = η_i / (2π r̃_i).
template <class Kernel2D>
void area_density_loop(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                       std::vector<double>& out) {
  const Kernel2D kernel{prm.h};
  const double rc2 = kernel.support() * kernel.support();
  const int n = int(ps.size());
  out.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double ri = ps.x[i][0];
    double eta = 0.0;
    bool self_seen = false;
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const int j = nl.index[k];
      self_seen = self_seen || j == i;
      const double dz = ps.x[i][1] - ps.x[j][1];
      const double dr = ri - ps.x[j][0], dri = ri + ps.x[j][0];
      const double d2 = dr * dr + dz * dz, d2i = dri * dri + dz * dz;
      if (d2 < rc2) eta += ps.m[j] * kernel.value(std::sqrt(d2));
      if (d2i < rc2) eta -= ps.m[j] * kernel.value(std::sqrt(d2i));
    }
    if (!self_seen) {  // a list built without self terms
      eta += ps.m[i] * kernel.value(0.0);
      if (4.0 * ri * ri < rc2) eta -= ps.m[i] * kernel.value(2.0 * ri);
    }
    out[i] = eta / (2.0 * M_PI * std::max(ri, 0.25 * ps.spacing[i]));
  }
}

}  // namespace

void area_weighted_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  if (prm.art_epsilon > 0.0)
    throw std::logic_error("the area-weighted formulation has no artificial stress (the scene refuses it)");
  if (prm.kernel == KernelType::wendland_c2)
    area_rates_loop<WendlandC2_2D>(ps, nl, prm);
  else
    area_rates_loop<CubicSpline2D>(ps, nl, prm);
}

void area_weighted_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                           std::vector<double>& rho_out) {
  if (prm.kernel == KernelType::wendland_c2)
    area_density_loop<WendlandC2_2D>(ps, nl, prm, rho_out);
  else
    area_density_loop<CubicSpline2D>(ps, nl, prm, rho_out);
}

}  // namespace csph
