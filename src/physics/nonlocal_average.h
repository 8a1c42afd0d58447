// The nonlocal average of a particle field over a fixed physical radius R, the integral
// regularisation of softening damage (Pijaudier-Cabot & Bažant 1987, J. Eng. Mech. 113, 1512;
// the bell weight and the local normalisation of Bažant & Jirásek 2002, J. Eng. Mech. 128, 1119):
//   ā_i = Σ_j w(r_ij) V_j a_j / Σ_j w(r_ij) V_j,   w(r) = (1 − r²/R²)² for r < R,
// over the particles j of i's own body that `take` admits (i itself included when admitted).
// The weights are normalised at each point, so a uniform field is its own average, near free
// surfaces too. In the axisymmetric meridian plane V_j is the ring's volume, so the sum is a
// volume average over the rings, weighted by their distance in the (r, z) plane (the 3D
// distance between two rings' points is not used: an approximation within R of the axis).
// Independent of the kernel and of h: R is a length of the material, not of the discretisation.
#pragma once

#include <vector>

#include "neighbor/cell_list.h"

namespace csph {

// out[k] = ā at targets[k], for the radius of its body (radius[body]; > 0). `cells` must hold
// the current positions x (its drift 0) and may have any cell size.
void nonlocal_average(const CellList& cells, const std::vector<Vec2>& x, const std::vector<int>& body,
                      const std::vector<double>& volume, const std::vector<unsigned char>& take,
                      const std::vector<double>& a, const std::vector<double>& radius,
                      const std::vector<int>& targets, std::vector<double>& out);

}  // namespace csph
