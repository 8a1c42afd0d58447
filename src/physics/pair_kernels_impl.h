// The pair loops of pair_kernels.h, included once per instruction set by
// src/physics/isa/pair_kernels_<isa>.cpp inside `namespace csph::CSPH_ISA_NS`. Everything here
// other than the two entry points has internal linkage (see pair_kernels.h for why).
//
// Each particle's neighbour row is summed in blocks of 8 pairs (#pragma omp simd over the lanes,
// lane accumulators added in a fixed order at the end): gathers of the neighbours' records, the
// kernel inline and branch-free, every conditional a select, a pair beyond the kernel's reach (the
// list carries a Verlet skin) or past the row's end weighted 0. A row is read in place
// (pair_at<true>) unless it must be sorted: the ring kernel's rows that straddle the split between
// the near Bessel table and the far series, and the area-weighted axis images, are first compacted
// (scalar, branch-free) into the scratch, padded to whole blocks. The per-particle epilogue
// (gradient correction, outputs) is scalar. The physics is that of continuum.cpp's rates_loop
// (docs/method.md, "Continuity" to "Artificial stress") and continuum_area.cpp (see there;
// docs/method.md, "Area-weighted formulation"), term for term.
#ifndef CSPH_ISA_NS
#error "define CSPH_ISA_NS before including pair_kernels_impl.h"
#endif

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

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
// x < 32: the near table (gathers of one cache line per pair).
inline Bessel3 bessel_near(const double* tab, double x) {
  // (An integer clamp and an int subscript: a clamped double index or a pointer offset
  // keep GCC 12 from vectorising the loop, as control flow or as an unanalysable gather.)
  const double u = x * kNearPerUnit;
  int k = int(u);
  k = k < 0 ? 0 : k;  // x < 0 (a ring a round-off across the axis): the first interval, extrapolated
  k = k < kNearIntervals ? k : kNearIntervals - 1;  // a skin entry of an in-place row (weight 0)
  const double s = u - k;
  const int c = 8 * k;
  const double i0 = tab[c] + s * (tab[c + 1] + s * (tab[c + 2] + s * tab[c + 3]));
  const double q1x = tab[c + 4] + s * (tab[c + 5] + s * (tab[c + 6] + s * tab[c + 7]));  // (I1/I0)/x
  return {i0, q1x * x, 1.0 - 2.0 * q1x};
}
// x ≥ 32: the Hankel asymptotic series of Ĩ0 and Ĩ1 as polynomials in 1/(8x) (no memory
// traffic), 13 terms: the 14th is below 5e-16 of the sum at x = 32 and smaller beyond.
// c_k(n) = (−1)^k Π_{m=1..k} (4n² − (2m−1)²)/k! (bessel.cpp).
inline Bessel3 bessel_far(double x) {
  x = x > 1.0 ? x : 1.0;  // finite for a skin entry of an in-place row (weight 0)
  const double ix = 1.0 / x, t = 0.125 * ix;
  double s0 = 208775990187193.19, s1 = -226930424116514.31;  // k = 12
  s0 = s0 * t + 4735939285909.8643;
  s1 = s1 * t + -5186981122663.1846;
  s0 = s0 * t + 118130004863.96486;
  s1 = s1 * t + -130564742218.06644;
  s0 = s0 * t + 3272299303.710938;
  s1 = s1 * t + -3657275692.382813;
  s0 = s0 * t + 101905514.6484375;
  s1 = s1 * t + -115492916.60156251;
  s0 = s0 * t + 3623307.1875;
  s1 = s1 * t + -4180739.0625000005;
  s0 = s0 * t + 150077.8125;
  s1 = s1 * t + -177364.6875;
  s0 = s0 * t + 7441.875;
  s1 = s1 * t + -9095.625;
  s0 = s0 * t + 459.375;
  s1 = s1 * t + -590.625;
  s0 = s0 * t + 37.5;
  s1 = s1 * t + -52.5;
  s0 = s0 * t + 4.5;
  s1 = s1 * t + -7.5;
  s0 = s0 * t + 1;
  s1 = s1 * t + -3;
  s0 = s0 * t + 1;
  s1 = s1 * t + 1;
  const double q1 = s1 / s0;
  return {s0 * std::sqrt(ix * (1.0 / (2.0 * M_PI))), q1, 1.0 - 2.0 * q1 * ix};
}

inline double max_of(double a, double b) { return a > b ? a : b; }

// The lanes of a block accumulator, added (or maxed) in lane order.
inline double lane_sum(const double* v) {
  double t = 0.0;
  for (int l = 0; l < pairs::kPad; ++l) t += v[l];
  return t;
}
inline double lane_max(const double* v) {
  double t = v[0];
  for (int l = 1; l < pairs::kPad; ++l) t = max_of(t, v[l]);
  return t;
}

// Scratch of one thread: the compacted pairs' neighbour index (as ints in the first block), dr,
// dz, d² and weight (1; 0 for the padding).
struct Scratch {
  int row;  // capacity of each array
  int* js;
  double *dr, *dz, *d2, *wt;
};
inline Scratch thread_scratch(double* base, int stride) {
  double* s = base + std::size_t(omp_get_thread_num()) * std::size_t(stride);
  const int row = (stride - 8) / 5;
  return {row, reinterpret_cast<int*>(s), s + row, s + 2 * row, s + 3 * row, s + 4 * row};
}

// A neighbour row read in place (no compaction): entries [begin, end) of the list, the pair's
// weight 1 if within reach (and not `skip`), else 0; the last block's lanes past the row's end
// repeat its last entry with weight 0. Used where a row needs no sorting into kinds.
struct DirectRow {
  const int* index;
  const double *R, *Z;  // the records' r and z
  double zi, rc2;
  int skip;
};

// Pair k of a row: its neighbour, separation and weight, from the compacted scratch or
// (Direct) from the list in place.
struct PairAt {
  int j;
  double dr, dz, d2, wt;
};
template <bool Direct>
inline PairAt pair_at(const Scratch& sc, const DirectRow& D, double ri, int k, int end) {
  if (Direct) {
    const int kk = k < end ? k : end - 1;
    const int j = D.index[kk];
    const double dr = ri - D.R[pairs::kPack * j], dz = D.zi - D.Z[pairs::kPack * j];
    const double d2 = dr * dr + dz * dz;
    return {j, dr, dz, d2, (k < end) & (d2 < D.rc2) & (j != D.skip) ? 1.0 : 0.0};
  }
  return {sc.js[k], sc.dr[k], sc.dz[k], sc.d2[k], sc.wt[k]};
}

// Pads the sub-row [begin, end) up (forward) or down (backward) to a multiple of kPad pairs with
// copies of its last pair of weight 0: the vector loops then run whole vectors, every padded
// lane computes finite values from a real geometry, and the weight removes it from every sum.
inline void pad(const Scratch& sc, int at, int& count, int step) {
  if (count == 0) return;
  const int last = at + step * (count - 1);
  while (count % pairs::kPad != 0) {
    const int k = at + step * count;
    sc.js[k] = sc.js[last];
    sc.dr[k] = sc.dr[last];
    sc.dz[k] = sc.dz[last];
    sc.d2[k] = sc.d2[last];
    sc.wt[k] = 0.0;
    ++count;
  }
}

// Compacts row i into the pairs within reach (d² < rc2), with dr, dz, d²: those with r_j below
// `split_r` from the front of the scratch (count returned in n_near), the others from the back
// (n_far), each padded to whole vectors, so that each kind is summed by its own loop (ring
// kernel: the near Bessel table or the far series; split_r = ±inf keeps all at the front or
// back). The neighbour `skip` is left out (the area-weighted sums exclude j = i).
inline void compact(const int* idx, int begin, int end, const double* r, const double* z, double ri, double zi,
                    double rc2, double split_r, const Scratch& sc, int& n_near, int& n_far, int skip = -1) {
  // Branch-free: every candidate is written at both ends and the counters advance by whether it
  // is kept (a list with a skin keeps a hard-to-predict ~60 % of its candidates).
  int a = 0, b = sc.row;
  for (int k = begin; k < end; ++k) {
    const int j = idx[k];
    const double rj = r[pairs::kPack * j];
    const double u = ri - rj, v = zi - z[pairs::kPack * j];
    const double q = u * u + v * v;
    const int keep = (q < rc2) & (j != skip);
    const int near = keep & (rj < split_r);
    const int far = keep - near;
    sc.js[a] = j; sc.dr[a] = u; sc.dz[a] = v; sc.d2[a] = q; sc.wt[a] = 1.0;
    sc.js[b - 1] = j; sc.dr[b - 1] = u; sc.dz[b - 1] = v; sc.d2[b - 1] = q; sc.wt[b - 1] = 1.0;
    a += near;
    b -= far;
  }
  n_near = a;
  n_far = sc.row - b;
  pad(sc, 0, n_near, 1);
  pad(sc, sc.row - 1, n_far, -1);
}

// (L_ar, L_az) ← (L_ar, L_az)·M⁻¹, skipped where M is near-singular: the reference loop's `solve`
// (continuum.cpp), repeated because these units may not share another file's inline code.
inline void solve2(double& lr, double& lz, double m00, double m01, double m10, double m11) {
  const double det = m00 * m11 - m01 * m10;
  const double tr = 0.5 * (m00 + m11);
  if (!(tr > 0.0) || det < 0.05 * tr * tr) return;
  const double a = (lr * m11 - lz * m10) / det, b = (lz * m00 - lr * m01) / det;
  lr = a;
  lz = b;
}

// The sums of particle i over its compacted pairs [begin, end), one kind of Bessel evaluation.
struct RingSums {
  double ar = 0, az = 0, evis = 0, mumax = 0;
  double Lrr = 0, Lrz = 0, Lzr = 0, Lzz = 0, Ltt = 0;  // V_j-weighted: velocity gradient
  double Grr = 0, Grz = 0, Gzr = 0, Gzz = 0, Gtt = 0;  // m_j-weighted: energy equation
  double Zrr = 0, Zrz = 0, Zzr = 0, Zzz = 0;           // correction moments (continuum.cpp)
  double Rrr = 0, Rrz = 0, Rzr = 0, Rzz = 0, Nt = 0;
  double Urr = 0, Urz = 0, Utt = 0;  // radial sums' response to a uniform stress
  double Hrr = 0, Hrz = 0, Hzr = 0, Hzz = 0, Htt = 0;  // m_j f^n-weighted: the artificial stress's work
};

struct RingConst {
  double h, alpha, beta, eps_h2, ih2, wnorm;
  const double* tab;
  const double *UR, *UZ, *M, *RHO, *IRHO, *CS, *SRR, *SZZ, *SRZ, *STT;
  const double *TRR, *TZZ, *TRZ, *TTT;  // artificial stress (Art)
  double art_nih2, art_scale;          // f^n = exp(−n d²/h²)·exp(n Δp²/h²)
};

template <bool Far, bool Direct, bool Viscous, bool Correct, bool AxisFix, bool Art>
void ring_row(const RingConst& C, int i, double ri, const Scratch& sc, const DirectRow& D, int begin, int end,
              RingSums& out) {
  const double h = C.h, alpha = C.alpha, beta = C.beta, eps_h2 = C.eps_h2, ih2 = C.ih2, wnorm = C.wnorm;
  const double uri = C.UR[pairs::kPack * i], uzi = C.UZ[pairs::kPack * i], rhoi = C.RHO[pairs::kPack * i], ci = C.CS[pairs::kPack * i];
  const double si_rr = C.SRR[pairs::kPack * i], si_zz = C.SZZ[pairs::kPack * i], si_rz = C.SRZ[pairs::kPack * i];
  const double *UR = C.UR, *UZ = C.UZ, *M = C.M, *RHO = C.RHO, *IRHO = C.IRHO, *CS = C.CS, *SRR = C.SRR,
               *SZZ = C.SZZ, *SRZ = C.SRZ, *STT = C.STT;
  constexpr int W = pairs::kPad;
  alignas(64) double ar[W]{}, az[W]{}, evis[W]{}, mumax[W]{};
  alignas(64) double Lrr[W]{}, Lrz[W]{}, Lzr[W]{}, Lzz[W]{}, Ltt[W]{};
  alignas(64) double Grr[W]{}, Grz[W]{}, Gzr[W]{}, Gzz[W]{}, Gtt[W]{};
  alignas(64) double Zrr[W]{}, Zrz[W]{}, Zzr[W]{}, Zzz[W]{};
  alignas(64) double Rrr[W]{}, Rrz[W]{}, Rzr[W]{}, Rzz[W]{}, Nt[W]{};
  alignas(64) double Urr[W]{}, Urz[W]{}, Utt[W]{};
  alignas(64) double Hrr[W]{}, Hrz[W]{}, Hzr[W]{}, Hzz[W]{}, Htt[W]{};
  const double *TRR = C.TRR, *TZZ = C.TZZ, *TRZ = C.TRZ, *TTT = C.TTT;
  double ti_rr = 0, ti_zz = 0, ti_rz = 0;
  if (Art) ti_rr = TRR[pairs::kPack * i], ti_zz = TZZ[pairs::kPack * i], ti_rz = TRZ[pairs::kPack * i];
  for (int kb = begin; kb < end; kb += W) {
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const PairAt pa = pair_at<Direct>(sc, D, ri, kb + l, end);
    const int j = pa.j;
    const double dr = pa.dr, dz = pa.dz, d2 = pa.d2, wt = pa.wt;
    const int jj = pairs::kPack * j;  // the neighbour's record
    const double rj = ri - dr;
    const double x = 2.0 * ri * rj * ih2;
    const Bessel3 b3 = Far ? bessel_far(x) : bessel_near(C.tab, x);
    const double w = exp_neg(-d2 * ih2) * b3.i0 * wnorm * wt;
    const double g = 2.0 * w * ih2;
    const double q1 = b3.q1, qp = 0.5 * (1.0 + b3.q2), qm = 0.5 * (1.0 - b3.q2);
    const double a = ri - rj * q1;  // a_ij
    const double b = ri * q1 - rj;  // b_ij
    const double urj = UR[jj];
    const double uzij = uzi - UZ[jj];
    const double gm = g * M[jj];
    double pi_ij = 0.0;
    const double vd = (uri - urj) * dr + uzij * dz;
    if (Viscous) {
      const double mu = h * vd / (d2 + eps_h2);
      const double cbar = 0.5 * (ci + CS[jj]);
      const double rhobar = 0.5 * (rhoi + RHO[jj]);
      const bool approach = vd < 0.0;
      const double pi_any = (-alpha * cbar * mu + beta * mu * mu) / rhobar;  // unconditional: a select
      pi_ij = approach ? pi_any : 0.0;
      mumax[l] = max_of(mumax[l], approach ? -mu * wt : 0.0);  // padding: wt = 0
    }
    const double sj_rr = SRR[jj], sj_zz = SZZ[jj], sj_rz = SRZ[jj], sj_tt = STT[jj];
    ar[l] += gm * (si_rr * a + si_rz * dz + sj_rr * (ri * qp - rj * q1) + sj_tt * ri * qm + sj_rz * dz * q1 +
                pi_ij * a);
    if (AxisFix) {
      Urr[l] += gm * (a + ri * qp - rj * q1);
      Urz[l] += gm * dz * (1.0 + q1);
      Utt[l] += gm * ri * qm;
    }
    az[l] += gm * (si_rz * a + sj_rz * b + (si_zz + sj_zz + pi_ij) * dz);
    const double Brr = uri * a - urj * (ri * q1 - rj * qp);
    const double Brz = dz * (uri - urj * q1);
    const double Bzr = uzij * a;
    const double Bzz = uzij * dz;
    const double Btt = urj * rj * qm;
    const double gv = gm * IRHO[jj];
    Lrr[l] += gv * Brr; Lrz[l] += gv * Brz; Lzr[l] += gv * Bzr; Lzz[l] += gv * Bzz; Ltt[l] += gv * Btt;
    Grr[l] += gm * Brr; Grz[l] += gm * Brz; Gzr[l] += gm * Bzr; Gzz[l] += gm * Bzz; Gtt[l] += gm * Btt;
    if (Art) {
      // The artificial stress: the momentum terms of σ/ρ² again, with R_i, R_j and f_ij^n.
      const double gf = gm * exp_neg(-C.art_nih2 * d2) * C.art_scale;
      const double tj_rr = TRR[jj], tj_zz = TZZ[jj], tj_rz = TRZ[jj], tj_tt = TTT[jj];
      ar[l] += gf * (ti_rr * a + ti_rz * dz + tj_rr * (ri * qp - rj * q1) + tj_tt * ri * qm + tj_rz * dz * q1);
      az[l] += gf * (ti_rz * a + tj_rz * b + (ti_zz + tj_zz) * dz);
      Hrr[l] += gf * Brr; Hrz[l] += gf * Brz; Hzr[l] += gf * Bzr; Hzz[l] += gf * Bzz; Htt[l] += gf * Btt;
    }
    if (Correct) {
      Zrr[l] += gv * dr * a; Zrz[l] += gv * dr * dz; Zzr[l] += gv * dz * a; Zzz[l] += gv * dz * dz;
      Rrr[l] += gv * (ri * a - rj * (ri * q1 - rj * qp)); Rrz[l] += gv * dz * (ri - rj * q1);
      Rzr[l] += gv * dz * (ri * q1 - rj * qp);            Rzz[l] += gv * dz * dz * q1;
      Nt[l] += gv * rj * rj * qm;
    }
    if (Viscous) evis[l] += gm * pi_ij * (uri * a - urj * b + uzij * dz);
  }
  }
  // Lanes summed in a fixed order (lane_sum): the same sums on every instruction set.
  out.mumax = max_of(out.mumax, lane_max(mumax));
  auto sum = lane_sum;
  out.ar += sum(ar); out.az += sum(az); out.evis += sum(evis);
  out.Lrr += sum(Lrr); out.Lrz += sum(Lrz); out.Lzr += sum(Lzr); out.Lzz += sum(Lzz); out.Ltt += sum(Ltt);
  out.Grr += sum(Grr); out.Grz += sum(Grz); out.Gzr += sum(Gzr); out.Gzz += sum(Gzz); out.Gtt += sum(Gtt);
  if (Correct) {
    out.Zrr += sum(Zrr); out.Zrz += sum(Zrz); out.Zzr += sum(Zzr); out.Zzz += sum(Zzz);
    out.Rrr += sum(Rrr); out.Rrz += sum(Rrz); out.Rzr += sum(Rzr); out.Rzz += sum(Rzz); out.Nt += sum(Nt);
  }
  if (AxisFix) { out.Urr += sum(Urr); out.Urz += sum(Urz); out.Utt += sum(Utt); }
  if (Art) { out.Hrr += sum(Hrr); out.Hrz += sum(Hrz); out.Hzr += sum(Hzr); out.Hzz += sum(Hzz); out.Htt += sum(Htt); }
}

template <bool Viscous, bool Correct, bool AxisFix, bool Art>
void ring_loop(const pairs::RingIn& in, const pairs::RatesOut& out) {
  const double h = in.h;
  const double rc = in.cutoff * h, rc2 = rc * rc;
  const double axis_reach = in.cutoff * h;
  const double nih2 = in.art_exponent / (h * h);
  const RingConst C{h, in.alpha, in.beta, 0.01 * h * h, 1.0 / (h * h), 1.0 / (M_PI * std::sqrt(M_PI) * h * h * h),
                    in.bessel, in.ur, in.uz, in.m, in.rho, in.irho, in.cs, in.srr, in.szz, in.srz, in.stt,
                    in.trr, in.tzz, in.trz, in.ttt, nih2, std::exp(nih2 * in.art_spacing * in.art_spacing)};
  const double *R = in.r, *Z = in.z;
#pragma omp parallel
  {
    const Scratch sc = thread_scratch(in.scratch, in.scratch_stride);
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < in.n; ++i) {
      const double ri = R[pairs::kPack * i];
      // x = 2 r_i r_j/h² < 32 ⇔ r_j < 16 h²/r_i (r_i ≤ 0: every pair is near).
      const double split = ri > 0.0 ? 0.5 * kNearMax * h * h / ri : 1e300;
      const int b0 = in.offset[i], b1 = in.offset[i + 1];
      const DirectRow D{in.index, R, Z, Z[pairs::kPack * i], rc2, -1};
      RingSums S;
      // Pairs within reach have r_j ∈ (r_i − rc, r_i + rc): a row wholly on one side of the
      // split is summed in place; a row across it is compacted into its two kinds.
      if (ri - rc >= split) {
        ring_row<true, true, Viscous, Correct, AxisFix, Art>(C, i, ri, sc, D, b0, b1, S);
      } else if (ri + rc < split) {
        ring_row<false, true, Viscous, Correct, AxisFix, Art>(C, i, ri, sc, D, b0, b1, S);
      } else {
        int n_near = 0, n_far = 0;
        compact(in.index, b0, b1, R, Z, ri, Z[pairs::kPack * i], rc2, split, sc, n_near, n_far);
        ring_row<false, false, Viscous, Correct, AxisFix, Art>(C, i, ri, sc, D, 0, n_near, S);
        ring_row<true, false, Viscous, Correct, AxisFix, Art>(C, i, ri, sc, D, sc.row - n_far, sc.row, S);
      }
      const double si_rr = in.srr[pairs::kPack * i], si_zz = in.szz[pairs::kPack * i], si_rz = in.srz[pairs::kPack * i], si_tt = in.stt[pairs::kPack * i];
      if (Correct) {
        solve2(S.Lrr, S.Lrz, S.Rrr, S.Rrz, S.Rzr, S.Rzz);
        solve2(S.Lzr, S.Lzz, S.Zrr, S.Zrz, S.Zzr, S.Zzz);
        if (S.Nt > 0.05) S.Ltt /= S.Nt;
      }
      double de_fix = 0.0;
      if (AxisFix) {
        const double w = pairs::axis_ramp(ri, axis_reach);
        const double fix = -w * (si_rr * S.Urr + si_rz * S.Urz + si_tt * S.Utt);
        S.ar += fix;
        de_fix = -in.ur[pairs::kPack * i] * fix;  // the correction's work goes to (or comes from) internal energy
      }
      out.ar[i] = S.ar;
      out.az[i] = S.az;
      out.drho[i] = -in.rho[pairs::kPack * i] * (S.Lrr + S.Lzz + S.Ltt);
      double de_art = 0.0;
      if (Art) {
        const int ii = pairs::kPack * i;
        de_art = -(in.trr[ii] * S.Hrr + in.trz[ii] * (S.Hrz + S.Hzr) + in.tzz[ii] * S.Hzz + in.ttt[ii] * S.Htt);
      }
      out.de[i] = in.energy ? -(si_rr * S.Grr + si_rz * (S.Grz + S.Gzr) + si_zz * S.Gzz + si_tt * S.Gtt) -
                                  0.5 * S.evis + de_fix + de_art
                            : 0.0;
      out.Drr[i] = S.Lrr;
      out.Dzz[i] = S.Lzz;
      out.Drz[i] = 0.5 * (S.Lrz + S.Lzr);
      out.Dtt[i] = S.Ltt;
      out.spin[i] = 0.5 * (S.Lrz - S.Lzr);
      out.mu_max[i] = S.mumax;
    }
  }
}

// ---- the area-weighted formulation (continuum_area.cpp has the equations and their reasons) ----

// g = −W'(d)/d of the 2D kernel at d = sqrt(d2) < 2h (the compacted pairs are within reach).
template <bool Wendland>
inline double grad_factor(double d2, double ih, double gnorm) {
  const double q = std::sqrt(d2) * ih;
  if (Wendland) {
    const double u = 1.0 - 0.5 * q;
    return gnorm * 5.0 * u * u * u;  // gnorm = σ/h⁴ with σ = 7/(4π)
  }
  const double u = 2.0 - q;
  const double inner = 3.0 - 2.25 * q;
  const double outer = 0.75 * u * u / (q > 1.0 ? q : 1.0);
  return gnorm * (q < 1.0 ? inner : outer);  // gnorm = 10/(7π h⁴)
}

struct AreaConst {
  double h, ih, gnorm, alpha, beta, eps_h2;
  const double *R, *Z, *UR, *UZ, *M, *RHO, *CS, *SRR, *SZZ, *SRZ, *STT, *IETA, *AREA, *RT;
};

struct AreaSums {
  double ar = 0, az = 0, evis = 0, mumax = 0;
  double Lrr = 0, Lrz = 0, Lzr = 0, Lzz = 0;
  double Mrr = 0, Mrz = 0, Mzz = 0;
  double G = 0, Sr = 0;
};

// The sums of particle i over its compacted pairs [begin, end): the neighbours themselves
// (Image = false, dr = r_i − r_j) or their images at (−r_j, z_j) (Image = true, dr = r_i + r_j).
template <bool Image, bool Direct, bool Wendland, bool Viscous, bool Correct>
void area_row(const AreaConst& C, int i, const Scratch& sc, const DirectRow& D, int begin, int end, AreaSums& out) {
  constexpr int W = pairs::kPad;
  const double h = C.h, ih = C.ih, gnorm = C.gnorm, alpha = C.alpha, beta = C.beta, eps_h2 = C.eps_h2;
  const double uri = C.UR[pairs::kPack * i], uzi = C.UZ[pairs::kPack * i], rhoi = C.RHO[pairs::kPack * i], ci = C.CS[pairs::kPack * i], rti = C.RT[pairs::kPack * i];
  const double li_rr = C.SRR[pairs::kPack * i], li_zz = C.SZZ[pairs::kPack * i], li_rz = C.SRZ[pairs::kPack * i], li_ieta = C.IETA[pairs::kPack * i];
  const double *UR = C.UR, *UZ = C.UZ, *M = C.M, *RHO = C.RHO, *CS = C.CS, *SRR = C.SRR, *SZZ = C.SZZ,
               *SRZ = C.SRZ, *IETA = C.IETA, *AREA = C.AREA, *RT = C.RT;
  alignas(64) double ar[W]{}, az[W]{}, evis[W]{}, mumax[W]{};
  alignas(64) double Lrr[W]{}, Lrz[W]{}, Lzr[W]{}, Lzz[W]{};
  alignas(64) double Mrr[W]{}, Mrz[W]{}, Mzz[W]{}, G[W]{}, Sr[W]{};
  for (int kb = begin; kb < end; kb += W) {
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const PairAt pa = pair_at<Direct>(sc, D, C.R[pairs::kPack * i], kb + l, end);
      const int j = pa.j;
      const double dr = pa.dr, dz = pa.dz, d2 = pa.d2, wt = pa.wt;
      const int jj = pairs::kPack * j;  // the neighbour's record
      const double g = grad_factor<Wendland>(d2, ih, gnorm) * wt;
      const double gm = g * M[jj], ga = g * AREA[jj];
      const double urj = UR[jj], uzj = UZ[jj];
      const double lj_ieta = IETA[jj];
      const double ai_rr = li_rr * lj_ieta, ai_zz = li_zz * lj_ieta, ai_rz = li_rz * lj_ieta;
      const double aj_rr = SRR[jj] * li_ieta, aj_zz = SZZ[jj] * li_ieta, aj_rz = SRZ[jj] * li_ieta;
      // Relative velocity: (v_r,i − v_r,j, v_z,ij); against an image (v_r,i + v_r,j, v_z,ij).
      const double ur = Image ? uri + urj : uri - urj, uz = uzi - uzj;
      double pi_ij = 0.0;
      if (Viscous) {
        const double vd = ur * dr + uz * dz;
        const double mu = h * vd / (d2 + eps_h2);
        const double cbar = 0.5 * (ci + CS[jj]);
        const double rhobar = 0.5 * (rhoi + RHO[jj]);
        const double pi_any = (-alpha * cbar * mu + beta * mu * mu) / rhobar / (M_PI * (rti + RT[jj]));
        const bool approach = vd < 0.0;
        pi_ij = approach ? pi_any : 0.0;
        mumax[l] = max_of(mumax[l], approach ? -mu * wt : 0.0);  // padding: wt = 0
      }
      if (Image) {
        // Radial momentum only: (−m_j) g (s_i/(−η_j) + s̃_j/η_i) · d', and the viscosity in r.
        ar[l] += gm * ((ai_rr - aj_rr) * dr + (ai_rz + aj_rz) * dz) + gm * pi_ij * dr;
        if (Viscous) evis[l] += gm * pi_ij * ur * dr;
        G[l] += gm * dr;
      } else {
        const double trz = ai_rz + aj_rz;
        ar[l] += gm * ((ai_rr + aj_rr + pi_ij) * dr + trz * dz);
        az[l] += gm * (trz * dr + (ai_zz + aj_zz + pi_ij) * dz);
        if (Viscous) evis[l] += gm * pi_ij * (ur * dr + uz * dz);
        G[l] -= gm * dr;
      }
      Lrr[l] += ga * ur * dr; Lrz[l] += ga * ur * dz;
      Lzr[l] += ga * uz * dr; Lzz[l] += ga * uz * dz;
      if (Correct) { Mrr[l] += ga * dr * dr; Mrz[l] += ga * dr * dz; Mzz[l] += ga * dz * dz; }
      Sr[l] += ga * dr;
    }
  }
  out.mumax = max_of(out.mumax, lane_max(mumax));
  auto sum = lane_sum;
  out.ar += sum(ar); out.az += sum(az); out.evis += sum(evis);
  out.Lrr += sum(Lrr); out.Lrz += sum(Lrz); out.Lzr += sum(Lzr); out.Lzz += sum(Lzz);
  if (Correct) { out.Mrr += sum(Mrr); out.Mrz += sum(Mrz); out.Mzz += sum(Mzz); }
  out.G += sum(G); out.Sr += sum(Sr);
}

// Compacts the images of row i's neighbours within reach: (r_i + r_j)² + dz² < rc2 (the
// neighbour j = i included), into the scratch's front, padded; returns their count.
inline int compact_images(const int* idx, int begin, int end, const double* r, const double* z, double ri,
                          double zi, double rc2, const Scratch& sc) {
  int a = 0;
  for (int k = begin; k < end; ++k) {
    const int j = idx[k];
    const double u = ri + r[pairs::kPack * j], v = zi - z[pairs::kPack * j];
    const double q = u * u + v * v;
    sc.js[a] = j; sc.dr[a] = u; sc.dz[a] = v; sc.d2[a] = q; sc.wt[a] = 1.0;
    a += q < rc2;  // branch-free, as compact()
  }
  pad(sc, 0, a, 1);
  return a;
}

template <bool Wendland, bool Viscous, bool Correct>
void area_loop(const pairs::AreaIn& in, const pairs::RatesOut& out) {
  const double h = in.h, rc2 = 4.0 * h * h;
  const double gnorm = Wendland ? 7.0 / (4.0 * M_PI * h * h * h * h) : 10.0 / (7.0 * M_PI * h * h * h * h);
  const AreaConst C{h, 1.0 / h, gnorm, in.alpha, in.beta, 0.01 * h * h, in.r, in.z, in.ur, in.uz, in.m, in.rho,
                    in.cs, in.srr, in.szz, in.srz, in.stt, in.ieta, in.area, in.rt};
#pragma omp parallel
  {
    const Scratch sc = thread_scratch(in.scratch, in.scratch_stride);
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < in.n; ++i) {
      const double ri = in.r[pairs::kPack * i], zi = in.z[pairs::kPack * i];
      const int b0 = in.offset[i], b1 = in.offset[i + 1];
      AreaSums S;
      // The neighbours, in place, j = i excluded (d = 0).
      const DirectRow D{in.index, in.r, in.z, zi, rc2, i};
      area_row<false, true, Wendland, Viscous, Correct>(C, i, sc, D, b0, b1, S);
      // The images, only within reach of the axis (their distance is at least r_i).
      if (ri * ri < rc2) {
        const int n_img = compact_images(in.index, b0, b1, in.r, in.z, ri, zi, rc2, sc);
        area_row<true, false, Wendland, Viscous, Correct>(C, i, sc, D, 0, n_img, S);
      }
      // The raw sums for the energy equation (dual to the pair forces).
      const double Err = S.Lrr, Erz = S.Lrz, Ezr = S.Lzr, Ezz = S.Lzz;
      if (Correct) {
        const double det = S.Mrr * S.Mzz - S.Mrz * S.Mrz, tr = 0.5 * (S.Mrr + S.Mzz);
        if (tr > 0.0 && det > 0.05 * tr * tr) {
          auto apply = [&](double& lr, double& lz) {
            const double a = (lr * S.Mzz - lz * S.Mrz) / det, b = (lz * S.Mrr - lr * S.Mrz) / det;
            lr = a;
            lz = b;
          };
          apply(S.Lrr, S.Lrz);
          apply(S.Lzr, S.Lzz);
        }
      }
      // Hoop factor κ = (G + η_i S_r)/η_i (difference form; continuum_area.cpp says why).
      const double rti = in.rt[pairs::kPack * i], ieta = in.ieta[pairs::kPack * i], uri = in.ur[pairs::kPack * i];
      const bool off_axis = ri >= rti;
      const double kappa = S.G * ieta + S.Sr;
      const double Ltt_raw = off_axis ? uri * kappa : Err;
      double Ltt = off_axis ? uri * kappa : S.Lrr;
      if (Correct && off_axis && S.Mrr > 0.25) Ltt /= S.Mrr;  // a free surface has M_rr ≈ 0.5
      const double li_rr = in.srr[pairs::kPack * i], li_zz = in.szz[pairs::kPack * i], li_rz = in.srz[pairs::kPack * i], li_tt = in.stt[pairs::kPack * i];
      out.ar[i] = S.ar + li_tt * kappa;
      out.az[i] = S.az;
      out.drho[i] = -in.rho[pairs::kPack * i] * (S.Lrr + S.Lzz + Ltt);
      out.de[i] = in.energy ? -(li_rr * Err + li_rz * (Erz + Ezr) + li_zz * Ezz + li_tt * Ltt_raw) - 0.5 * S.evis
                            : 0.0;
      out.Drr[i] = S.Lrr;
      out.Dzz[i] = S.Lzz;
      out.Drz[i] = 0.5 * (S.Lrz + S.Lzr);
      out.Dtt[i] = Ltt;
      out.spin[i] = 0.5 * (S.Lrz - S.Lzr);
      out.mu_max[i] = S.mumax;
    }
  }
}

// Calls f with the three run-time flags as compile-time constants (std::bool_constant), so that
// each combination is its own instantiation of a loop with the branches folded away.
template <class F>
void with_flags(bool a, bool b, bool c, F f) {
  auto third = [&](auto A, auto B) { c ? f(A, B, std::true_type{}) : f(A, B, std::false_type{}); };
  auto second = [&](auto A) { b ? third(A, std::true_type{}) : third(A, std::false_type{}); };
  a ? second(std::true_type{}) : second(std::false_type{});
}

}  // namespace

void ring_rates(const pairs::RingIn& in, const pairs::RatesOut& out) {
  // With the artificial stress only the viscous loops are built (any scene that needs it has a
  // viscosity; with α = β = 0 the viscous loop's Π is 0, and the μ_max it measures is cleared
  // as the inviscid loop leaves it, so both paths report the same).
  if (in.trr) {
    with_flags(true, in.correct, in.axis_fix, [&](auto, auto correct, auto axis_fix) {
      ring_loop<true, correct(), axis_fix(), true>(in, out);
    });
    if (!(in.alpha > 0.0 || in.beta > 0.0))
      for (int i = 0; i < in.n; ++i) out.mu_max[i] = 0.0;
  } else
    with_flags(in.alpha > 0.0 || in.beta > 0.0, in.correct, in.axis_fix, [&](auto viscous, auto correct, auto axis_fix) {
      ring_loop<viscous(), correct(), axis_fix(), false>(in, out);
    });
}

void area_rates(const pairs::AreaIn& in, const pairs::RatesOut& out) {
  with_flags(in.wendland, in.alpha > 0.0 || in.beta > 0.0, in.correct,
             [&](auto wendland, auto viscous, auto correct) { area_loop<wendland(), viscous(), correct()>(in, out); });
}

}  // namespace csph::CSPH_ISA_NS
