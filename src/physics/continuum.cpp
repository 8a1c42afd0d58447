// The continuum equations' rates (see continuum.h; docs/method.md, "Ring kernel" to "Artificial
// stress"): the fused scalar pair loop (plane strain, and the ring kernel's reference), and the
// inputs and dispatch of the vectorised axisymmetric loops (pair_kernels.h).
#include "physics/continuum.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kernel/bessel.h"
#include "kernel/cubic_spline.h"
#include "kernel/gaussian_ring.h"
#include "kernel/wendland_c2.h"
#include "physics/pair_kernels.h"

namespace csph {

namespace {

// Plane strain seen through the ring-kernel interface: hoop averages are 1. `plane_value` is the
// kernel the artificial stress's pair factor f_ij = W(d)/W(Δp) is taken of.
template <class Kernel2D>
struct PlaneKernel {
  Kernel2D k;
  PairKernel eval(double, double, double dist2) const {
    const double d = std::sqrt(dist2);
    return {k.value(d), k.grad_factor(d), 1.0, 1.0};
  }
  double plane_value(double dist2) const { return k.value(std::sqrt(dist2)); }
};

// The ring kernel, with its plane Gaussian exp(−d²/h²) for the artificial stress's f_ij (the
// vectorised loop's, pair_kernels_impl.h).
struct RingReference {
  GaussianRing ring;
  PairKernel eval(double ri, double rj, double dist2) const { return ring.eval(ri, rj, dist2); }
  double plane_value(double dist2) const { return std::exp(-dist2 / (ring.h * ring.h)); }
};

template <class Kernel>
void rates_loop(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                const Kernel& kernel) {
  const int n = int(ps.size());
  const double h = prm.h, alpha = prm.alpha, beta = prm.beta;
  const double eps_h2 = 0.01 * h * h;
  const bool correct = prm.correct_gradient;
  const bool viscous = alpha > 0.0 || beta > 0.0;  // off: the viscosity is not evaluated at all
  const double rc2 = kernel_support(prm) * kernel_support(prm);
  const bool axis_fix = prm.axis_correction && prm.geometry == Geometry::axisymmetric;
  const double axis_reach = prm.cutoff * prm.h;

  // σ/ρ² per particle (compression-positive), computed once.
  struct SigmaOverRho2 {
    double rr, zz, rz, tt;
  };
  std::vector<SigmaOverRho2> sr(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double ir2 = 1.0 / (ps.rho[i] * ps.rho[i]);
    const Sym4& S = ps.S[i];
    sr[i] = {(ps.p[i] - S.rr) * ir2, (ps.p[i] - S.zz) * ir2, -S.rz * ir2, (ps.p[i] - S.tt) * ir2};
  }
  std::vector<double> cv;  // the viscosity's sound speed per particle: c, or c·f with Balsara's f
  viscosity_sound_speeds(ps, prm, cv);
  // Artificial stress (ContinuumParams::art_epsilon) per particle, and f_ij^n = (W(d)/W(Δp))^n.
  const bool art = prm.art_epsilon > 0.0;
  std::vector<Sym4> ra(art ? n : 0);
#pragma omp parallel for schedule(static) if (art)
  for (int i = 0; i < int(ra.size()); ++i)
    ra[i] = artificial_stress_axis_weight(prm, ps.x[i][0]) *
            artificial_stress({sr[i].rr, sr[i].zz, sr[i].rz, sr[i].tt}, prm.art_epsilon);
  const double w_dp = art ? kernel.plane_value(prm.art_spacing * prm.art_spacing) : 1.0;

#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    const double ri = ps.x[i][0], zi = ps.x[i][1];
    const double uri = ps.v[i][0], uzi = ps.v[i][1];
    const double rhoi = ps.rho[i];
    const SigmaOverRho2 si = sr[i];
    double ar = 0, az = 0, evis = 0, mumax = 0;
    double Lrr = 0, Lrz = 0, Lzr = 0, Lzz = 0, Ltt = 0;  // V_j-weighted: velocity gradient
    double Grr = 0, Grz = 0, Gzr = 0, Gzz = 0, Gtt = 0;  // m_j-weighted: energy equation
    // Gradient correction: the raw operator applied to the local linear fields. For U^z:
    // fields (r − r_i, z − z_i); for U^r: fields (r, z − z_i) (U^r = r is the ring-exact
    // expansion); for the hoop rate: U^r = r. See ContinuumParams::correct_gradient.
    double Zrr = 0, Zrz = 0, Zzr = 0, Zzz = 0;
    double Rrr = 0, Rrz = 0, Rzr = 0, Rzz = 0, Nt = 0;
    double Urr = 0, Urz = 0, Utt = 0;  // the radial sums' response to a uniform stress (axis correction)
    double Hrr = 0, Hrz = 0, Hzr = 0, Hzz = 0, Htt = 0;  // m_j f^n-weighted: the artificial stress's work
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const int j = nl.index[k];
      const double rj = ps.x[j][0];
      const double dr = ri - rj, dz = zi - ps.x[j][1];
      const double d2 = dr * dr + dz * dz;
      if (d2 >= rc2) continue;  // the list carries a skin beyond the kernel's reach
      const PairKernel K = kernel.eval(ri, rj, d2);
      const double q1 = K.q1, qp = 0.5 * (1.0 + K.q2), qm = 0.5 * (1.0 - K.q2);
      const double a = ri - rj * q1;   // a_ij
      const double b = ri * q1 - rj;   // b_ij
      const double urj = ps.v[j][0];
      const double uzij = uzi - ps.v[j][1];
      const SigmaOverRho2 sj = sr[j];
      const double mj = ps.m[j];
      const double gm = K.g * mj;

      // Monaghan–Gingold viscosity on the (r, z)-plane relative motion.
      double pi_ij = 0.0;
      const double vd = (uri - urj) * dr + uzij * dz;
      if (viscous && vd < 0.0) {
        const double mu = h * vd / (d2 + eps_h2);
        const double cbar = 0.5 * (cv[i] + cv[j]);
        const double rhobar = 0.5 * (rhoi + ps.rho[j]);
        pi_ij = (-alpha * cbar * mu + beta * mu * mu) / rhobar;
        mumax = std::max(mumax, -mu);
      }

      // Momentum (Eqs. 4–5).
      ar += gm * (si.rr * a + si.rz * dz + sj.rr * (ri * qp - rj * q1) + sj.tt * ri * qm +
                  sj.rz * dz * q1 + pi_ij * a);
      if (axis_fix) {
        Urr += gm * (a + ri * qp - rj * q1);
        Urz += gm * dz * (1.0 + q1);
        Utt += gm * ri * qm;
      }
      az += gm * (si.rz * a + sj.rz * b + (si.zz + sj.zz + pi_ij) * dz);

      // Velocity-gradient brackets (shared by continuity, strain rate and energy).
      const double Brr = uri * a - urj * (ri * q1 - rj * qp);
      const double Brz = dz * (uri - urj * q1);
      const double Bzr = uzij * a;
      const double Bzz = uzij * dz;
      const double Btt = urj * rj * qm;
      if (art) {
        // The artificial stress: the momentum terms of σ/ρ² again, with R_i, R_j and f_ij^n.
        const double gf = gm * std::pow(kernel.plane_value(d2) / w_dp, prm.art_exponent);
        const Sym4& ti = ra[i];
        const Sym4& tj = ra[j];
        ar += gf * (ti.rr * a + ti.rz * dz + tj.rr * (ri * qp - rj * q1) + tj.tt * ri * qm + tj.rz * dz * q1);
        az += gf * (ti.rz * a + tj.rz * b + (ti.zz + tj.zz) * dz);
        Hrr += gf * Brr; Hrz += gf * Brz; Hzr += gf * Bzr; Hzz += gf * Bzz; Htt += gf * Btt;
      }
      const double gv = gm / ps.rho[j];
      Lrr += gv * Brr; Lrz += gv * Brz; Lzr += gv * Bzr; Lzz += gv * Bzz; Ltt += gv * Btt;
      Grr += gm * Brr; Grz += gm * Brz; Gzr += gm * Bzr; Gzz += gm * Bzz; Gtt += gm * Btt;
      if (correct) {
        Zrr += gv * dr * a; Zrz += gv * dr * dz; Zzr += gv * dz * a; Zzz += gv * dz * dz;
        Rrr += gv * (ri * a - rj * (ri * q1 - rj * qp)); Rrz += gv * dz * (ri - rj * q1);
        Rzr += gv * dz * (ri * q1 - rj * qp);            Rzz += gv * dz * dz * q1;
        Nt += gv * rj * rj * qm;
      }
      evis += gm * pi_ij * (uri * a - urj * b + uzij * dz);
    }
    if (correct) {
      // (L_ar, L_az) ← (L_ar, L_az)·M_a⁻¹ for each velocity component a, so the gradient of any
      // linear field is exact; skipped where a moment matrix is near-singular.
      auto solve = [](double& lr, double& lz, double m00, double m01, double m10, double m11) {
        const double det = m00 * m11 - m01 * m10;
        const double tr = 0.5 * (m00 + m11);
        if (!(tr > 0.0) || det < 0.05 * tr * tr) return;
        const double r = (lr * m11 - lz * m10) / det, z = (lz * m00 - lr * m01) / det;
        lr = r;
        lz = z;
      };
      solve(Lrr, Lrz, Rrr, Rrz, Rzr, Rzz);
      solve(Lzr, Lzz, Zrr, Zrz, Zzr, Zzz);
      if (Nt > 0.05) Ltt /= Nt;
    }
    double de_fix = 0.0;
    if (axis_fix) {
      const double w = pairs::axis_ramp(ri, axis_reach);
      const double fix = -w * (si.rr * Urr + si.rz * Urz + si.tt * Utt);
      ar += fix;
      de_fix = -uri * fix;  // the correction's work goes to (or comes from) internal energy
    }
    ps.dv[i] = Vec2(ar, az);
    ps.drho[i] = -rhoi * (Lrr + Lzz + Ltt);
    double de_art = 0.0;
    if (art) {
      const Sym4& ti = ra[i];
      de_art = -(ti.rr * Hrr + ti.rz * (Hrz + Hzr) + ti.zz * Hzz + ti.tt * Htt);
    }
    ps.de[i] = prm.energy ? -(si.rr * Grr + si.rz * (Grz + Gzr) + si.zz * Gzz + si.tt * Gtt) -
                                0.5 * evis + de_fix + de_art
                          : 0.0;
    ps.D[i] = Sym4{Lrr, Lzz, 0.5 * (Lrz + Lzr), Ltt};
    ps.spin[i] = 0.5 * (Lrz - Lzr);
    ps.mu_max[i] = mumax;
  }
}

template <class Kernel>
void density_loop(const ParticleSet& ps, const NeighborList& nl, const Kernel& kernel, double rc,
                  std::vector<double>& out) {
  const double rc2 = rc * rc;
  const int n = int(ps.size());
  out.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const int j = nl.index[k];
      const double d2 = (ps.x[i] - ps.x[j]).squaredNorm();
      if (d2 < rc2) s += ps.m[j] * kernel.eval(ps.x[i][0], ps.x[j][0], d2).w;
    }
    out[i] = s;
  }
}

}  // namespace

KernelType kernel_type_from_name(const std::string& name) {
  if (name == "gaussian_ring") return KernelType::gaussian_ring;
  if (name == "cubic_spline") return KernelType::cubic_spline;
  if (name == "wendland_c2") return KernelType::wendland_c2;
  throw std::invalid_argument("unknown kernel type \"" + name + "\"");
}

const char* to_string(KernelType k) {
  switch (k) {
    case KernelType::gaussian_ring: return "gaussian_ring";
    case KernelType::cubic_spline: return "cubic_spline";
    case KernelType::wendland_c2: return "wendland_c2";
  }
  return "?";
}

void viscosity_sound_speeds(const ParticleSet& ps, const ContinuumParams& prm, std::vector<double>& c) {
  const int n = int(ps.size());
  c.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) c[i] = viscosity_sound_speed(ps, prm, i);
}

bool area_weighted(const ContinuumParams& prm) {
  return prm.geometry == Geometry::axisymmetric && prm.kernel != KernelType::gaussian_ring;
}

double kernel_support(const ContinuumParams& prm) {
  const bool ring = prm.geometry == Geometry::axisymmetric && prm.kernel == KernelType::gaussian_ring;
  return ring ? prm.cutoff * prm.h : 2.0 * prm.h;
}

namespace {

// Plane strain: the loops with the scene's compact kernel. The self term is not in the list
// (its gradient vanishes), so the summation density adds its value.
template <class Kernel2D>
void plane_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  rates_loop(ps, nl, prm, PlaneKernel<Kernel2D>{Kernel2D{prm.h}});
}
template <class Kernel2D>
void plane_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                   std::vector<double>& rho_out) {
  const Kernel2D k{prm.h};
  density_loop(ps, nl, PlaneKernel<Kernel2D>{k}, kernel_support(prm), rho_out);
  for (std::size_t i = 0; i < ps.size(); ++i) rho_out[i] += ps.m[i] * k.value(0.0);
}

}  // namespace

namespace {

// The particle records the vectorised loops read, their outputs and their per-thread scratch;
// kept from step to step (one per calling thread) so that nothing is allocated per step.
struct PairWorkspace {
  std::vector<double> pack;  // pairs::kPack doubles a particle (pair_kernels.h)
  std::vector<double> ar, az, drho, de, Drr, Dzz, Drz, Dtt, spin, mu_max;
  std::vector<double> scratch;

  pairs::RatesOut outputs(std::size_t n) {
    for (auto* v : {&ar, &az, &drho, &de, &Drr, &Dzz, &Drz, &Dtt, &spin, &mu_max}) v->resize(n);
    return {ar.data(), az.data(), drho.data(), de.data(), Drr.data(), Dzz.data(), Drz.data(), Dtt.data(),
            spin.data(), mu_max.data()};
  }
  // Per-thread scratch for the rows that are compacted; returns the stride.
  int make_scratch(const NeighborList& nl, int n) {
    int row = 0;
    for (int i = 0; i < n; ++i) row = std::max(row, nl.offset[i + 1] - nl.offset[i]);
    const int stride = pairs::scratch_doubles(row);
    scratch.resize(std::size_t(stride) * std::size_t(omp_get_max_threads()));
    return stride;
  }
  void store(ParticleSet& ps) const {
    const int n = int(ps.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      ps.dv[i] = Vec2(ar[i], az[i]);
      ps.drho[i] = drho[i];
      ps.de[i] = de[i];
      ps.D[i] = Sym4{Drr[i], Dzz[i], Drz[i], Dtt[i]};
      ps.spin[i] = spin[i];
      ps.mu_max[i] = mu_max[i];
    }
  }
};

PairWorkspace& workspace() {
  thread_local PairWorkspace w;
  return w;
}

// Of one loop's three builds, the one for the active instruction set.
template <class Loop>
Loop on_active_isa(Loop portable, Loop v3, Loop v4) {
  switch (active_isa()) {
    case Isa::x86_64_v4: return v4;
    case Isa::x86_64_v3: return v3;
    default: return portable;
  }
}

// Fields of the particle records (pair_kernels.h): one set for both formulations.
enum Field { kR, kZ, kUr, kUz, kM, kRho, kIrho, kCs, kSrr, kSzz, kSrz, kStt, kIeta, kArea, kRt };
// The ring kernel's artificial stress R (ContinuumParams::art_epsilon), in the slots the ring
// records do not use: the area form's three and the spare one.
enum RingField { kTrr = kIeta, kTzz = kArea, kTrz = kRt, kTtt };
static_assert(kTtt < pairs::kPack, "the particle record has no room for the artificial stress");

// Fills the records (the stresses as σ/ρ^rho_power, compression-positive; `extra(q, i)` adds a
// formulation's own fields) and the inputs both loops share.
template <class Extra>
double* fill_inputs(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm, int rho_power,
                    Extra extra, PairWorkspace& w, pairs::PairIn& in) {
  const int n = int(ps.size());
  w.pack.resize(std::size_t(pairs::kPack) * std::size_t(n));
  double* P = w.pack.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double* q = P + std::size_t(pairs::kPack) * std::size_t(i);
    q[kR] = ps.x[i][0]; q[kZ] = ps.x[i][1]; q[kUr] = ps.v[i][0]; q[kUz] = ps.v[i][1];
    q[kM] = ps.m[i]; q[kRho] = ps.rho[i];
    q[kCs] = viscosity_sound_speed(ps, prm, i);  // the loops read c only in the viscosity's c̄
    const double s = rho_power == 2 ? 1.0 / (ps.rho[i] * ps.rho[i]) : 1.0 / ps.rho[i];
    const Sym4& S = ps.S[i];
    q[kSrr] = (ps.p[i] - S.rr) * s; q[kSzz] = (ps.p[i] - S.zz) * s;
    q[kSrz] = -S.rz * s;            q[kStt] = (ps.p[i] - S.tt) * s;
    extra(q, i);
  }
  in.n = n;
  in.offset = nl.offset.data();
  in.index = nl.index.data();
  in.r = P + kR; in.z = P + kZ; in.ur = P + kUr; in.uz = P + kUz; in.m = P + kM;
  in.rho = P + kRho; in.cs = P + kCs;
  in.srr = P + kSrr; in.szz = P + kSzz; in.srz = P + kSrz; in.stt = P + kStt;
  in.h = prm.h; in.alpha = prm.alpha; in.beta = prm.beta;
  in.energy = prm.energy;
  in.correct = prm.correct_gradient;
  in.scratch_stride = w.make_scratch(nl, n);
  in.scratch = w.scratch.data();
  return P;
}

// The ring kernel: σ/ρ² and 1/ρ.
void ring_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  PairWorkspace& w = workspace();
  pairs::RingIn in;
  const double eps = prm.art_epsilon;
  auto extra = [&](double* q, int i) {
    q[kIrho] = 1.0 / ps.rho[i];
    if (eps > 0.0) {
      const Sym4 t = artificial_stress_axis_weight(prm, q[kR]) * artificial_stress({q[kSrr], q[kSzz], q[kSrz], q[kStt]}, eps);
      q[kTrr] = t.rr; q[kTzz] = t.zz; q[kTrz] = t.rz; q[kTtt] = t.tt;
    }
  };
  const double* P = fill_inputs(ps, nl, prm, 2, extra, w, in);
  in.irho = P + kIrho;
  if (eps > 0.0) {
    in.trr = P + kTrr; in.tzz = P + kTzz; in.trz = P + kTrz; in.ttt = P + kTtt;
    in.art_exponent = prm.art_exponent;
    in.art_spacing = prm.art_spacing;
  }
  in.cutoff = prm.cutoff;
  in.axis_fix = prm.axis_correction;
  in.bessel = bessel::tables().near;
  on_active_isa(isa_portable::ring_rates, isa_x86_64_v3::ring_rates, isa_x86_64_v4::ring_rates)(in, w.outputs(ps.size()));
  w.store(ps);
}

// The area-weighted formulation (continuum_area.cpp): s = σ/ρ, 1/η with η = 2π r̃ ρ, A = m/η, r̃.
void area_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  if (prm.art_epsilon > 0.0)
    throw std::logic_error("the area-weighted formulation has no artificial stress (the scene refuses it)");
  PairWorkspace& w = workspace();
  pairs::AreaIn in;
  auto hoop = [&](double* q, int i) {
    const double rt = std::max(ps.x[i][0], 0.25 * ps.spacing[i]);
    const double ieta = 1.0 / (2.0 * M_PI * rt * ps.rho[i]);
    q[kIeta] = ieta; q[kArea] = ps.m[i] * ieta; q[kRt] = rt;
  };
  const double* P = fill_inputs(ps, nl, prm, 1, hoop, w, in);
  in.ieta = P + kIeta; in.area = P + kArea; in.rt = P + kRt;
  in.wendland = prm.kernel == KernelType::wendland_c2;
  on_active_isa(isa_portable::area_rates, isa_x86_64_v3::area_rates, isa_x86_64_v4::area_rates)(in, w.outputs(ps.size()));
  w.store(ps);
}

}  // namespace

void continuum_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  if (area_weighted(prm))
    area_rates(ps, nl, prm);
  else if (prm.geometry == Geometry::axisymmetric)
    ring_rates(ps, nl, prm);
  else if (prm.kernel == KernelType::wendland_c2)
    plane_rates<WendlandC2_2D>(ps, nl, prm);
  else
    plane_rates<CubicSpline2D>(ps, nl, prm);
}

void continuum_rates_reference(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  if (area_weighted(prm))
    area_weighted_rates(ps, nl, prm);
  else if (prm.geometry == Geometry::axisymmetric)
    rates_loop(ps, nl, prm, RingReference{GaussianRing{prm.h, prm.cutoff}});
  else if (prm.kernel == KernelType::wendland_c2)
    plane_rates<WendlandC2_2D>(ps, nl, prm);
  else
    plane_rates<CubicSpline2D>(ps, nl, prm);
}

void summation_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                       std::vector<double>& rho_out) {
  if (area_weighted(prm))
    area_weighted_density(ps, nl, prm, rho_out);
  else if (prm.geometry == Geometry::axisymmetric)
    density_loop(ps, nl, GaussianRing{prm.h, prm.cutoff}, kernel_support(prm), rho_out);
  else if (prm.kernel == KernelType::wendland_c2)
    plane_density<WendlandC2_2D>(ps, nl, prm, rho_out);
  else
    plane_density<CubicSpline2D>(ps, nl, prm, rho_out);
}

}  // namespace csph
