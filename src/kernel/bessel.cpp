// Scaled modified Bessel functions for the ring kernel: reference series and a fast table.
#include "kernel/bessel.h"

#include <array>
#include <cmath>
#include <vector>

namespace csph::bessel {
namespace {

constexpr int kNearIntervals = int(kNearMax) * kNearPerUnit;

// Power series In(x) = Σ_k (x/2)^{2k+n} / (k! (k+n)!), all terms positive: no cancellation.
// Evaluated as e^{-x} Σ … by carrying the scale in the first term.
double series_scaled(int n, double x) {
  const double half = 0.5 * x;
  double term = std::exp(-x);
  for (int k = 1; k <= n; ++k) term *= half / k;  // e^{-x} (x/2)^n / n!
  double sum = term;
  const double q = half * half;
  for (int k = 1; k < 500; ++k) {
    term *= q / (double(k) * double(k + n));
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

// Hankel asymptotic series e^{-x} In(x) ~ (2πx)^{-1/2} Σ_k c_k(n) t^k, t = 1/(8x),
// c_k(n) = (−1)^k Π_{m=1..k} (4n² − (2m−1)²) / k!. At x ≥ 32 with 14 terms the truncation is
// below 1e-14 relative. Coefficients are computed once, then the sums are Horner polynomials.
constexpr int kAsymTerms = 14;
struct AsymCoefficients {
  std::array<std::array<double, kAsymTerms + 1>, 3> c{};
  AsymCoefficients() {
    for (int n = 0; n < 3; ++n) {
      double ck = 1.0;
      c[n][0] = 1.0;
      for (int k = 1; k <= kAsymTerms; ++k) {
        const double odd = 2.0 * k - 1.0;
        ck *= -(4.0 * n * n - odd * odd) / k;
        c[n][k] = ck;
      }
    }
  }
};
const AsymCoefficients& asym() {
  static const AsymCoefficients a;
  return a;
}
double asymptotic_sum(int n, double t, int terms) {
  const auto& c = asym().c[n];
  double s = c[terms];
  for (int k = terms - 1; k >= 0; --k) s = s * t + c[k];
  return s;
}
Scaled asymptotic(double x) {
  // Fewer terms where fewer suffice: the k-th term is below |c_k| (8x)^{-k}, under 1e-13
  // relative with these counts (checked against GSL in tests/unit/bessel_test.cpp).
  const int terms = x > 2000.0 ? 4 : x > 400.0 ? 6 : x > 120.0 ? 9 : kAsymTerms;
  const double t = 0.125 / x;
  const double s0 = asymptotic_sum(0, t, terms);
  return {s0 / std::sqrt(2.0 * M_PI * x), asymptotic_sum(1, t, terms) / s0,
          asymptotic_sum(2, t, terms) / s0};
}

// Monomial coefficients (in s ∈ [0, 1) from the interval's start) of the cubic through the
// values y at the nodes s = p[0..3].
std::array<double, 4> cubic_through(const std::array<double, 4>& p, const std::array<double, 4>& y) {
  // Newton divided differences, then expansion of the Newton form into monomials.
  std::array<double, 4> d = y;
  for (int o = 1; o < 4; ++o)
    for (int k = 3; k >= o; --k) d[k] = (d[k] - d[k - 1]) / (p[k] - p[k - o]);
  std::array<double, 4> c{d[3], 0.0, 0.0, 0.0};  // Horner on the Newton form, degree by degree
  for (int k = 2; k >= 0; --k) {
    std::array<double, 4> nc{};
    for (int m = 0; m < 3; ++m) {  // nc = c·(s − p[k]) + d[k]
      nc[m + 1] += c[m];
      nc[m] -= c[m] * p[k];
    }
    nc[0] += d[k];
    c = nc;
  }
  return c;
}

// Intervals [k, k+1) of a grid whose node values come from `node(k)` (two functions); the cubic
// of interval k goes through nodes k−1..k+2 (0..3 for k = 0, where no node −1 exists).
template <class Node>
std::vector<double> interval_table(int intervals, Node node) {
  std::vector<double> out(kCoefficients * std::size_t(intervals));
  for (int k = 0; k < intervals; ++k) {
    const int first = k == 0 ? 0 : k - 1;
    std::array<double, 4> p{};
    std::array<std::array<double, 4>, 2> y{};
    for (int m = 0; m < 4; ++m) {
      p[m] = double(first + m - k);
      const std::array<double, 2> v = node(first + m);
      for (int f = 0; f < 2; ++f) y[f][m] = v[f];
    }
    for (int f = 0; f < 2; ++f) {
      const std::array<double, 4> c = cubic_through(p, y[f]);
      for (int m = 0; m < 4; ++m) out[kCoefficients * std::size_t(k) + 4 * f + m] = c[m];
    }
  }
  return out;
}

struct Storage {
  std::vector<double> all;  // the near intervals, then the far ones, contiguous
  Tables tables;
  Storage() {
    const std::vector<double> near = interval_table(kNearIntervals, [](int k) {
      if (k == 0) return std::array<double, 2>{1.0, 0.5};  // I1/I0 ~ x/2 at the axis
      const double x = double(k) / kNearPerUnit;
      const Scaled s = reference(x);
      return std::array<double, 2>{s.i0, s.q1 / x};
    });
    // Far nodes at t = k/kFarIntervals, x = kNearMax/t; t = 0 is x = ∞ (all three are 1).
    // Interval kFarIntervals is reached only at x = kNearMax exactly.
    const std::vector<double> far = interval_table(kFarIntervals + 1, [](int k) {
      if (k == 0) return std::array<double, 2>{1.0, 1.0};
      const double x = kNearMax * kFarIntervals / double(k);
      const Scaled s = asymptotic(x);
      return std::array<double, 2>{s.i0 * std::sqrt(2.0 * M_PI * x), s.q1};
    });
    all = near;
    all.insert(all.end(), far.begin(), far.end());
    tables = {all.data(), all.data() + near.size()};
  }
};

}  // namespace

const Tables& tables() {
  static const Storage s;  // built once, thread-safe (C++11 magic static)
  return s.tables;
}

Scaled reference(double x) {
  if (x < 0.0) x = 0.0;
  if (x > kNearMax + 4.0 / kNearPerUnit) return asymptotic(x);
  const double i0 = series_scaled(0, x);
  return {i0, series_scaled(1, x) / i0, series_scaled(2, x) / i0};
}

}  // namespace csph::bessel
