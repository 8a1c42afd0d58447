// Nonlocal average over a fixed radius (see nonlocal_average.h).
#include "physics/nonlocal_average.h"

namespace csph {

namespace {

// A point's fields in the cell list's order, read sequentially by the search: its position,
// its volume if taken (0 if not: it then adds nothing to either sum), its value and its body.
struct Point {
  double x, y, v, a;
  int body;
};

}  // namespace

void nonlocal_average(const CellList& cells, const std::vector<Vec2>& x, const std::vector<int>& body,
                      const std::vector<double>& volume, const std::vector<unsigned char>& take,
                      const std::vector<double>& a, const std::vector<double>& radius,
                      const std::vector<int>& targets, std::vector<double>& out) {
  const std::vector<int>& order = cells.order();
  const int n = int(order.size());
  std::vector<Point> pts(order.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) {
    const int j = order[k];
    pts[k] = {x[j][0], x[j][1], take[j] ? volume[j] : 0.0, a[j], body[j]};
  }
  const int nt = int(targets.size());
  out.assign(targets.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int t = 0; t < nt; ++t) {
    const int i = targets[t];
    const int bi = body[i];
    const double R = radius[bi];
    const double r2 = R * R, inv_r2 = 1.0 / r2, xi = x[i][0], yi = x[i][1];
    double num = 0.0, den = 0.0;
    cells.for_each_row_near(i, R, [&](int k0, int k1) {
      for (int k = k0; k < k1; ++k) {
        const Point& p = pts[k];
        const double dx = xi - p.x, dy = yi - p.y, d2 = dx * dx + dy * dy;
        const double q = 1.0 - d2 * inv_r2;
        // A select, not a branch: half the candidates fall outside R, unpredictably (adding 0
        // leaves both sums as they were, in the same order).
        const double w = (d2 < r2) & (p.body == bi) ? q * q * p.v : 0.0;
        num += w * p.a;
        den += w;
      }
    });
    out[t] = den > 0.0 ? num / den : a[i];
  }
}

}  // namespace csph
