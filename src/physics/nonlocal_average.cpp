// Nonlocal average over a fixed radius (see nonlocal_average.h).
#include "physics/nonlocal_average.h"

namespace csph {

void nonlocal_average(const CellList& cells, const std::vector<Vec2>& x, const std::vector<int>& body,
                      const std::vector<double>& volume, const std::vector<unsigned char>& take,
                      const std::vector<double>& a, const std::vector<double>& radius,
                      const std::vector<int>& targets, std::vector<double>& out) {
  const int nt = int(targets.size());
  out.assign(targets.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int k = 0; k < nt; ++k) {
    const int i = targets[k];
    const double R = radius[body[i]];
    const double inv_r2 = 1.0 / (R * R);
    double num = 0.0, den = 0.0;
    cells.for_each_within(x, i, R, [&](int j) {
      if (body[j] != body[i] || !take[j]) return;
      const double q = 1.0 - (x[i] - x[j]).squaredNorm() * inv_r2;
      const double w = q * q * volume[j];
      num += w * a[j];
      den += w;
    });
    out[k] = den > 0.0 ? num / den : a[i];
  }
}

}  // namespace csph
