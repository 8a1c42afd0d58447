// Scaled modified Bessel functions for the ring kernel: reference series and a fast table.
#include "kernel/bessel.h"

#include <array>
#include <cmath>
#include <vector>

namespace csph::bessel {
namespace {

constexpr double kTableMax = 32.0;        // table on [0, kTableMax], asymptotic series beyond
constexpr int kPerUnit = 128;             // grid points per unit of x
constexpr int kTableSize = int(kTableMax) * kPerUnit + 4;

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
  const int terms = asymptotic_terms(x);
  const double t = 0.125 / x;
  const double s0 = asymptotic_sum(0, t, terms);
  return {s0 / std::sqrt(2.0 * M_PI * x), asymptotic_sum(1, t, terms) / s0,
          asymptotic_sum(2, t, terms) / s0};
}

struct Table {
  std::vector<std::array<double, 3>> v;  // i0, q1, q2 at x = k / kPerUnit
  Table() : v(kTableSize) {
    for (int k = 0; k < kTableSize; ++k) {
      const Scaled s = reference(double(k) / kPerUnit);
      v[k] = {s.i0, s.q1, s.q2};
    }
  }
};

const Table& table() {
  static const Table t;  // built once, thread-safe (C++11 magic static)
  return t;
}

}  // namespace

Scaled reference(double x) {
  if (x < 0.0) x = 0.0;
  if (x > kTableMax + 4.0 / kPerUnit) return asymptotic(x);
  const double i0 = series_scaled(0, x);
  return {i0, series_scaled(1, x) / i0, series_scaled(2, x) / i0};
}

int asymptotic_terms(double x) {
  if (x < kTableMax) return 0;
  return x > 2000.0 ? 4 : x > 400.0 ? 6 : x > 120.0 ? 9 : kAsymTerms;
}

Scaled scaled(double x) {
  if (x >= kTableMax) return asymptotic(x);
  // 4-point Lagrange interpolation on nodes k-1, k, k+1, k+2 (node -1 mirrored: all three
  // functions are smooth and the table starts at 0, so use nodes 0..3 near the origin).
  const double u = x * kPerUnit;
  int k = int(u);
  if (k < 1) k = 1;
  const double t = u - k;  // in [-1, 1) near the origin, [0, 1) elsewhere
  const double w0 = -t * (t - 1.0) * (t - 2.0) / 6.0;
  const double w1 = (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0;
  const double w2 = -(t + 1.0) * t * (t - 2.0) / 2.0;
  const double w3 = (t + 1.0) * t * (t - 1.0) / 6.0;
  const auto& v = table().v;
  const auto& a = v[k - 1];
  const auto& b = v[k];
  const auto& c = v[k + 1];
  const auto& d = v[k + 2];
  return {w0 * a[0] + w1 * b[0] + w2 * c[0] + w3 * d[0],
          w0 * a[1] + w1 * b[1] + w2 * c[1] + w3 * d[1],
          w0 * a[2] + w1 * b[2] + w2 * c[2] + w3 * d[2]};
}

}  // namespace csph::bessel
