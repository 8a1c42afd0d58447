// Coulomb friction, regularised, as pure functions (scene keys contact.friction and
// walls[].friction, docs/scene.md; unit tests in tests/unit/friction_test.cpp).
//
// Coulomb's law: the tangential force on a contact opposes the tangential (slip) velocity and is
// bounded by μ times the normal force; below the bound the contact sticks. The set-valued law
// (any force up to μF_n at zero slip) has no explicit form, so each use here regularises it:
//
//  - coulomb_tangential (force form, for penalty contact such as the body–body pair force):
//    a viscous stick. Below the bound the force is a tangential dashpot, F_t = −c_stick·v_t;
//    above it, F_t = −μ F_n v_t/|v_t|. So |F_t| = min(μ F_n, c_stick |v_t|): the contact slides
//    at the bound, and "sticks" with a residual creep v_t = F_t/c_stick. Choose c_stick of the
//    contact's own normal dashpot (the pair's impedance scale Z*·W_c·A_i·V_j of Eq. 16): it is
//    then as stable at the step as the normal rate term already is (an explicit dashpot is
//    stable while c·dt/m < 2), and the creep speed at the bound is μF_n/c_stick, the speed the
//    normal rate term would need to carry μ times the whole normal force.
//
//  - coulomb_velocity_change (impulse form, for the projection wall): the velocity change a
//    normal velocity change of magnitude dvn allows, |Δv_t| ≤ μ·dvn, taking v_t to zero when the
//    bound allows (exact stick, no regularisation parameter: Moreau's time-stepping of the
//    set-valued law, the step's impulse being the regulariser).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.h"

namespace csph {

// The tangential part of v with respect to the unit normal n: v − (v·n) n.
inline Vec2 tangential_part(const Vec2& v, const Vec2& n) { return v - v.dot(n) * n; }

// The regularised Coulomb force on a particle whose velocity relative to its partner (or to the
// wall) is `rel_velocity`, pressed with a normal force of magnitude `normal_force` (≥ 0; a
// non-positive value — no compression — gives no friction) along the unit `normal`. Returns
// the tangential force, opposing the tangential relative velocity, of magnitude
// min(mu·normal_force, stick_coefficient·|v_t|) (N, or N per unit depth, as normal_force).
// mu ≤ 0, stick_coefficient ≤ 0 or zero slip give zero.
inline Vec2 coulomb_tangential(double mu, double normal_force, const Vec2& normal, const Vec2& rel_velocity,
                               double stick_coefficient) {
  if (!(mu > 0.0) || !(normal_force > 0.0) || !(stick_coefficient > 0.0)) return Vec2(0, 0);
  const Vec2 vt = tangential_part(rel_velocity, normal);
  const double s = vt.norm();
  if (!(s > 0.0)) return Vec2(0, 0);
  const double f = std::min(mu * normal_force, stick_coefficient * s);
  return -(f / s) * vt;
}

// The tangential velocity change Coulomb friction gives a particle of tangential velocity `vt`
// (already tangential) when the normal velocity changes by magnitude `dvn` (≥ 0) in the same
// instant: −vt·min(1, mu·dvn/|vt|), i.e. the slip stopped if μ·dvn can stop it (stick), else
// reduced by μ·dvn (slide). mu ≤ 0 or dvn ≤ 0: none.
inline Vec2 coulomb_velocity_change(double mu, double dvn, const Vec2& vt) {
  if (!(mu > 0.0) || !(dvn > 0.0)) return Vec2(0, 0);
  const double s = vt.norm();
  if (!(s > 0.0)) return Vec2(0, 0);
  return -std::min(1.0, mu * dvn / s) * vt;
}

}  // namespace csph
