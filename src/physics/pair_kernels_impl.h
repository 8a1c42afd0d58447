// The pair loops of pair_kernels.h, included once per instruction set by
// src/physics/isa/pair_kernels_<isa>.cpp inside `namespace csph::CSPH_ISA_NS`. Everything here
// other than the two entry points has internal linkage (see pair_kernels.h for why).
//
// Each particle's neighbour row is first compacted (scalar) into the pairs within the kernel's
// reach — the list carries a Verlet skin — with their separations, then the sums run over the
// compacted pairs in one #pragma omp simd loop: gathers of the neighbours' fields, the kernel
// inline and branch-free, every conditional a select. The per-particle epilogue (gradient
// correction, outputs) is scalar. The physics is that of continuum.cpp's rates_loop
// (method.md §1, §3) and continuum_area.cpp (see there), term for term.
#ifndef CSPH_ISA_NS
#error "define CSPH_ISA_NS before including pair_kernels_impl.h"
#endif

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "physics/pair_kernels.h"

namespace csph::CSPH_ISA_NS {
namespace {

// e^y for y ≤ 0 (y ≥ −700), vectorisable: y = n ln2 + r with n = round(y/ln2) (the 1.5·2^52
// trick), Cody–Waite reduction with fdlibm's split of ln2, a degree-13 Taylor polynomial on
// |r| ≤ ln2/2 (truncation 4e-18), and 2^n put straight into the exponent bits. Relative error
// about 2 ulp (std::exp: 0.5 ulp; the difference is round-off, tests/unit/ring_kernel_test.cpp).
inline double exp_neg(double y) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5·2^52
  const double t = y * 1.4426950408889634 + kMagic;
  const double n = t - kMagic;
  const double r = (y - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  std::int64_t tb;
  std::memcpy(&tb, &t, sizeof tb);
  std::int64_t mb;
  std::memcpy(&mb, &kMagic, sizeof mb);
  const std::int64_t sb = (tb - mb + 1023) << 52;
  double scale;
  std::memcpy(&scale, &sb, sizeof scale);
  return p * scale;
}

// The scaled Bessel functions from bessel::tables() (src/kernel/bessel.h: 4096 near intervals
// in x, then 1025 far intervals in t = 32/x, 8 coefficients each), branch-free; I2/I0 from the
// recurrence, as bessel::scaled does.
constexpr double kNearMax = 32.0;
constexpr double kNearPerUnit = 128.0;
constexpr double kFarIntervals = 1024.0;
constexpr int kNearIntervals = 4096;

struct Bessel3 {
  double i0, q1, q2;
};
inline Bessel3 bessel_scaled(const double* tab, double x) {
  const bool near = x < kNearMax;
  const double tf = kNearMax / (near ? kNearMax : x);
  double u = near ? x * kNearPerUnit : tf * kFarIntervals;
  u = u > 0.0 ? u : 0.0;
  const int k = int(u);
  const double s = u - k;
  const double* c = tab + 8 * (near ? k : kNearIntervals + k);
  const double i0 = c[0] + s * (c[1] + s * (c[2] + s * c[3]));
  const double f1 = c[4] + s * (c[5] + s * (c[6] + s * c[7]));  // near: (I1/I0)/x; far: I1/I0
  const double scale = near ? 1.0 : std::sqrt(tf * (1.0 / (2.0 * M_PI * kNearMax)));
  const double q1 = near ? f1 * x : f1;
  const double q2 = 1.0 - 2.0 * (near ? f1 : f1 * tf * (1.0 / kNearMax));
  return {i0 * scale, q1, q2};
}

inline double max_of(double a, double b) { return a > b ? a : b; }

// Compacts row i: the neighbours within reach (d² < rc2), with dr, dz, d², into the scratch.
inline int compact(const int* idx, int begin, int end, const double* r, const double* z, double ri,
                   double zi, double rc2, int* js, double* dr, double* dz, double* d2) {
  int m = 0;
  for (int k = begin; k < end; ++k) {
    const int j = idx[k];
    const double a = ri - r[j], b = zi - z[j];
    const double q = a * a + b * b;
    if (q < rc2) {
      js[m] = j;
      dr[m] = a;
      dz[m] = b;
      d2[m] = q;
      ++m;
    }
  }
  return m;
}

// Scratch of one thread: js (as ints in the first block), dr, dz, d2.
struct Scratch {
  int* js;
  double *dr, *dz, *d2;
};
inline Scratch thread_scratch(double* base, int stride) {
  double* s = base + std::size_t(omp_get_thread_num()) * std::size_t(stride);
  const int row = (stride - 8) / 4;
  return {reinterpret_cast<int*>(s), s + row, s + 2 * row, s + 3 * row};
}

// (L_ar, L_az) ← (L_ar, L_az)·M⁻¹, skipped where M is near-singular.
inline void solve2(double& lr, double& lz, double m00, double m01, double m10, double m11) {
  const double det = m00 * m11 - m01 * m10;
  const double tr = 0.5 * (m00 + m11);
  if (!(tr > 0.0) || det < 0.05 * tr * tr) return;
  const double a = (lr * m11 - lz * m10) / det, b = (lz * m00 - lr * m01) / det;
  lr = a;
  lz = b;
}

template <bool Viscous, bool Correct, bool AxisFix>
void ring_loop(const pairs::RingIn& in, const pairs::RatesOut& out) {
  const double h = in.h, alpha = in.alpha, beta = in.beta;
  const double eps_h2 = 0.01 * h * h, ih2 = 1.0 / (h * h);
  const double rc = in.cutoff * h, rc2 = rc * rc;
  const double wnorm = 1.0 / (M_PI * std::sqrt(M_PI) * h * h * h);
  const double axis_reach = in.cutoff * h;
  const double* tab = in.bessel;
  const double *R = in.r, *Z = in.z, *UR = in.ur, *UZ = in.uz, *M = in.m, *RHO = in.rho, *IRHO = in.irho,
               *CS = in.cs, *SRR = in.srr, *SZZ = in.szz, *SRZ = in.srz, *STT = in.stt;
#pragma omp parallel
  {
    const Scratch sc = thread_scratch(in.scratch, in.scratch_stride);
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < in.n; ++i) {
      const double ri = R[i], zi = Z[i], uri = UR[i], uzi = UZ[i], rhoi = RHO[i], ci = CS[i];
      const double si_rr = SRR[i], si_zz = SZZ[i], si_rz = SRZ[i], si_tt = STT[i];
      const int m = compact(in.index, in.offset[i], in.offset[i + 1], R, Z, ri, zi, rc2, sc.js, sc.dr,
                            sc.dz, sc.d2);
      const int* js = sc.js;
      const double *DR = sc.dr, *DZ = sc.dz, *D2 = sc.d2;
      double ar = 0, az = 0, evis = 0, mumax = 0;
      double Lrr = 0, Lrz = 0, Lzr = 0, Lzz = 0, Ltt = 0;  // V_j-weighted: velocity gradient
      double Grr = 0, Grz = 0, Gzr = 0, Gzz = 0, Gtt = 0;  // m_j-weighted: energy equation
      double Zrr = 0, Zrz = 0, Zzr = 0, Zzz = 0;           // correction moments (continuum.cpp)
      double Rrr = 0, Rrz = 0, Rzr = 0, Rzz = 0, Nt = 0;
      double Urr = 0, Urz = 0, Utt = 0;  // radial sums' response to a uniform stress
#pragma omp simd reduction(+ : ar, az, evis, Lrr, Lrz, Lzr, Lzz, Ltt, Grr, Grz, Gzr, Gzz, Gtt, Zrr, Zrz, Zzr, \
                               Zzz, Rrr, Rrz, Rzr, Rzz, Nt, Urr, Urz, Utt) reduction(max : mumax)
      for (int k = 0; k < m; ++k) {
        const int j = js[k];
        const double dr = DR[k], dz = DZ[k], d2 = D2[k];
        const double rj = ri - dr;
        const Bessel3 b3 = bessel_scaled(tab, 2.0 * ri * rj * ih2);
        const double w = exp_neg(-d2 * ih2) * b3.i0 * wnorm;
        const double g = 2.0 * w * ih2;
        const double q1 = b3.q1, qp = 0.5 * (1.0 + b3.q2), qm = 0.5 * (1.0 - b3.q2);
        const double a = ri - rj * q1;  // a_ij
        const double b = ri * q1 - rj;  // b_ij
        const double urj = UR[j];
        const double uzij = uzi - UZ[j];
        const double mj = M[j];
        const double gm = g * mj;
        double pi_ij = 0.0;
        const double vd = (uri - urj) * dr + uzij * dz;
        if (Viscous) {
          const double mu = h * vd / (d2 + eps_h2);
          const double cbar = 0.5 * (ci + CS[j]);
          const double rhobar = 0.5 * (rhoi + RHO[j]);
          const bool approach = vd < 0.0;
          pi_ij = approach ? (-alpha * cbar * mu + beta * mu * mu) / rhobar : 0.0;
          mumax = max_of(mumax, approach ? -mu : 0.0);
        }
        const double sj_rr = SRR[j], sj_zz = SZZ[j], sj_rz = SRZ[j], sj_tt = STT[j];
        ar += gm * (si_rr * a + si_rz * dz + sj_rr * (ri * qp - rj * q1) + sj_tt * ri * qm + sj_rz * dz * q1 +
                    pi_ij * a);
        if (AxisFix) {
          Urr += gm * (a + ri * qp - rj * q1);
          Urz += gm * dz * (1.0 + q1);
          Utt += gm * ri * qm;
        }
        az += gm * (si_rz * a + sj_rz * b + (si_zz + sj_zz + pi_ij) * dz);
        const double Brr = uri * a - urj * (ri * q1 - rj * qp);
        const double Brz = dz * (uri - urj * q1);
        const double Bzr = uzij * a;
        const double Bzz = uzij * dz;
        const double Btt = urj * rj * qm;
        const double gv = gm * IRHO[j];
        Lrr += gv * Brr; Lrz += gv * Brz; Lzr += gv * Bzr; Lzz += gv * Bzz; Ltt += gv * Btt;
        Grr += gm * Brr; Grz += gm * Brz; Gzr += gm * Bzr; Gzz += gm * Bzz; Gtt += gm * Btt;
        if (Correct) {
          Zrr += gv * dr * a; Zrz += gv * dr * dz; Zzr += gv * dz * a; Zzz += gv * dz * dz;
          Rrr += gv * (ri * a - rj * (ri * q1 - rj * qp)); Rrz += gv * dz * (ri - rj * q1);
          Rzr += gv * dz * (ri * q1 - rj * qp);            Rzz += gv * dz * dz * q1;
          Nt += gv * rj * rj * qm;
        }
        if (Viscous) evis += gm * pi_ij * (uri * a - urj * b + uzij * dz);
      }
      if (Correct) {
        solve2(Lrr, Lrz, Rrr, Rrz, Rzr, Rzz);
        solve2(Lzr, Lzz, Zrr, Zrz, Zzr, Zzz);
        if (Nt > 0.05) Ltt /= Nt;
      }
      double de_fix = 0.0;
      if (AxisFix) {
        double w = 2.0 - ri / axis_reach;
        w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
        const double fix = -w * (si_rr * Urr + si_rz * Urz + si_tt * Utt);
        ar += fix;
        de_fix = -uri * fix;  // the correction's work goes to (or comes from) internal energy
      }
      out.ar[i] = ar;
      out.az[i] = az;
      out.drho[i] = -rhoi * (Lrr + Lzz + Ltt);
      out.de[i] = in.energy ? -(si_rr * Grr + si_rz * (Grz + Gzr) + si_zz * Gzz + si_tt * Gtt) - 0.5 * evis + de_fix
                            : 0.0;
      out.Drr[i] = Lrr;
      out.Dzz[i] = Lzz;
      out.Drz[i] = 0.5 * (Lrz + Lzr);
      out.Dtt[i] = Ltt;
      out.spin[i] = 0.5 * (Lrz - Lzr);
      out.mu_max[i] = mumax;
    }
  }
}

}  // namespace

void ring_rates(const pairs::RingIn& in, const pairs::RatesOut& out) {
  const bool v = in.alpha > 0.0 || in.beta > 0.0;
  const int key = (v ? 4 : 0) + (in.correct ? 2 : 0) + (in.axis_fix ? 1 : 0);
  switch (key) {
    case 0: ring_loop<false, false, false>(in, out); break;
    case 1: ring_loop<false, false, true>(in, out); break;
    case 2: ring_loop<false, true, false>(in, out); break;
    case 3: ring_loop<false, true, true>(in, out); break;
    case 4: ring_loop<true, false, false>(in, out); break;
    case 5: ring_loop<true, false, true>(in, out); break;
    case 6: ring_loop<true, true, false>(in, out); break;
    default: ring_loop<true, true, true>(in, out); break;
  }
}

void area_rates(const pairs::AreaIn&, const pairs::RatesOut&) {}

}  // namespace csph::CSPH_ISA_NS
