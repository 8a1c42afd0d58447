// Benchmark support: peak FMA loops, pair counts, power-law fit (see roofline.h).
#include "perf/roofline.h"

#include <immintrin.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "kernel/bessel.h"

namespace csph::perf {

namespace {

// Independent chains a thread: at least latency × pipes (a 4-cycle FMA on two pipes needs 8 in
// flight; a scalar multiply then add, about 6 cycles, on two multiply and two add pipes, 12),
// so the loop is bound by throughput. 12 vectors and b, c fit the 16 AVX2 registers.
constexpr int kChains = 12;
constexpr double kB = 0.999999999, kC = 1e-9;  // a ← a·b + c stays near 1: no denormals, no overflow

// The portable build's scalar code: kept scalar (no packed SSE2) so that it measures what the
// solver's scalar pair loop can reach.
__attribute__((optimize("no-tree-vectorize"))) double scalar_chains(long iters) {
  double a[kChains];
  for (int j = 0; j < kChains; ++j) a[j] = 1.0 + 1e-3 * j;
  for (long k = 0; k < iters; ++k) {
#pragma GCC unroll 16
    for (int j = 0; j < kChains; ++j) a[j] = a[j] * kB + kC;
  }
  double s = 0.0;
  for (int j = 0; j < kChains; ++j) s += a[j];
  return s;
}

// The vector loops: one body for both widths (each function needs its own target attribute for
// the intrinsics, so a template cannot serve). The sum goes through memory: GCC 12 warns inside
// _mm512_reduce_add_pd (-Wuninitialized).
#define CSPH_VECTOR_CHAINS(target_isa, name, V, lanes, set1, fmadd, storeu)       \
  __attribute__((target(target_isa))) double name(long iters) {                   \
    V a[kChains];                                                                  \
    const V b = set1(kB), c = set1(kC);                                            \
    for (int j = 0; j < kChains; ++j) a[j] = set1(1.0 + 1e-3 * j);                 \
    for (long k = 0; k < iters; ++k) {                                             \
      _Pragma("GCC unroll 16") for (int j = 0; j < kChains; ++j) a[j] = fmadd(a[j], b, c); \
    }                                                                              \
    double out[lanes], sum = 0.0;                                                  \
    for (int j = 0; j < kChains; ++j) {                                            \
      storeu(out, a[j]);                                                           \
      for (double v : out) sum += v;                                               \
    }                                                                              \
    return sum;                                                                    \
  }
CSPH_VECTOR_CHAINS("avx2,fma", avx2_chains, __m256d, 4, _mm256_set1_pd, _mm256_fmadd_pd, _mm256_storeu_pd)
CSPH_VECTOR_CHAINS("avx512f", avx512_chains, __m512d, 8, _mm512_set1_pd, _mm512_fmadd_pd, _mm512_storeu_pd)
#undef CSPH_VECTOR_CHAINS

// GFLOP/s of `threads` threads each running chains(iters) at once; the sums are kept so the
// loops cannot be dropped.
template <class Chains>
double rate(Chains chains, double flops_per_iter, int threads, double seconds, int repeats) {
  volatile double sink = 0.0;
  long iters = 1 << 14;
  double best = 0.0;
  for (int r = 0; r < repeats;) {
    const auto t0 = std::chrono::steady_clock::now();
    double s = 0.0;
#pragma omp parallel num_threads(threads) reduction(+ : s)
    s += chains(iters);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sink = sink + s;
    if (w < seconds) {  // calibrating: run long enough to time
      iters *= 2;
      continue;
    }
    best = std::max(best, 1e-9 * flops_per_iter * double(iters) * threads / w);
    ++r;
  }
  return best;
}

}  // namespace

Peak measure_peak(int threads, double seconds, int repeats) {
  Peak p;
  p.threads = threads;
  p.scalar = rate(scalar_chains, 2.0 * kChains, threads, seconds, repeats);
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    p.avx2 = rate(avx2_chains, 2.0 * 4 * kChains, threads, seconds, repeats);
  if (__builtin_cpu_supports("avx512f")) p.avx512 = rate(avx512_chains, 2.0 * 8 * kChains, threads, seconds, repeats);
  return p;
}

PairCounts& PairCounts::operator+=(const PairCounts& o) {
  particles += o.particles;
  entries += o.entries;
  pairs += o.pairs;
  approaching += o.approaching;
  images += o.images;
  images_approaching += o.images_approaching;
  bessel_far += o.bessel_far;
  return *this;
}

PairCounts count_pairs(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm) {
  const bool area = area_weighted(prm);
  const bool ring = !area && prm.geometry == Geometry::axisymmetric;
  const bool viscous = prm.alpha > 0.0 || prm.beta > 0.0;
  const double rc2 = kernel_support(prm) * kernel_support(prm), ih2 = 1.0 / (prm.h * prm.h);
  const int n = int(nl.offset.size()) - 1;
  long entries = 0, pairs = 0, appr = 0, images = 0, images_appr = 0, far = 0;
#pragma omp parallel for schedule(static) reduction(+ : entries, pairs, appr, images, images_appr, far)
  for (int i = 0; i < n; ++i) {
    const Vec2 xi = ps.x[i], vi = ps.v[i];
    entries += nl.offset[i + 1] - nl.offset[i];
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const int j = nl.index[k];
      const Vec2 d = xi - ps.x[j], u = vi - ps.v[j];
      const double d2 = d.squaredNorm();
      if (area) {  // continuum_area.cpp: the particle j ≠ i, then its image at (−r_j, z_j)
        if (d2 < rc2 && j != i) {
          ++pairs;
          appr += viscous && u.dot(d) < 0.0;
        }
        const double dri = xi[0] + ps.x[j][0];
        if (dri * dri + d[1] * d[1] < rc2) {
          ++images;
          images_appr += viscous && (vi[0] + ps.v[j][0]) * dri + u[1] * d[1] < 0.0;
        }
        continue;
      }
      if (d2 >= rc2) continue;  // continuum.cpp: the skin's entries
      ++pairs;
      appr += viscous && u.dot(d) < 0.0;
      if (!ring) continue;
      far += 2.0 * xi[0] * ps.x[j][0] * ih2 >= bessel::kNearMax;  // pair_kernels_impl.h's split
    }
  }
  PairCounts c;
  c.particles = n;
  c.entries = entries;
  c.pairs = pairs;
  c.approaching = appr;
  c.images = images;
  c.images_approaching = images_appr;
  c.bessel_far = far;
  return c;
}

PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  PowerFit f;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
    if (!(x[k] > 0.0) || !(y[k] > 0.0)) continue;
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++f.points;
  }
  const double m = f.points, det = m * sxx - sx * sx;
  if (f.points < 2 || !(std::abs(det) > 0.0)) return f;
  f.exponent = (m * sxy - sx * sy) / det;
  f.prefactor = std::exp((sy - f.exponent * sx) / m);
  return f;
}

double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0.0;
  return double(resident) * double(sysconf(_SC_PAGE_SIZE));
}

}  // namespace csph::perf
