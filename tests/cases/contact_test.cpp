// CSPH contact (paper §2.3–2.4; docs/method.md, "Contact: boundary particles and normals" and
// "Contact: the paper's penalty (CSPH)"): boundary particles and normals, no ghost stress,
// no force without penetration, momentum conserved in a glancing impact.
#include <catch2/catch.hpp>
#include <cmath>

#include "cases/scene_support.h"
#include "physics/contact.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;

namespace {

// Distance from a point to the boundary of an axis-aligned rectangle, and its outward normal.
struct EdgeInfo { double dist; Vec2 normal; double corner_dist; };
EdgeInfo rect_edge(const Vec2& p, double x0, double x1, double y0, double y1, bool axis_at_x0) {
  EdgeInfo e{1e300, Vec2(0, 0), 0};
  auto consider = [&](double d, Vec2 n) { if (d < e.dist) { e.dist = d; e.normal = n; } };
  if (!axis_at_x0) consider(p[0] - x0, Vec2(-1, 0));
  consider(x1 - p[0], Vec2(1, 0));
  consider(p[1] - y0, Vec2(0, -1));
  consider(y1 - p[1], Vec2(0, 1));
  double cd = 1e300;
  for (double cx : {x0, x1})
    for (double cy : {y0, y1})
      if (!(axis_at_x0 && cx == x0)) cd = std::min(cd, (p - Vec2(cx, cy)).norm());
  e.corner_dist = cd;
  return e;
}

}  // namespace

TEST_CASE("boundary particles sit on the outline only, with outward normals", "[case][contact]") {
  // Paper Eqs. 17–20 with mirror particles in axisymmetry: flags on the outer row of the
  // outline, never on the rows along the axis; normals within 10° of the exact outward normal
  // farther than 2h from a corner (issue 3).
  for (const char* geo : {"axisymmetric", "plane_strain"}) {
    const bool axi = std::string(geo) == "axisymmetric";
    const double x0 = axi ? 0.0 : -2e-3, x1 = 2e-3, y0 = -1.5e-3, y1 = 1.5e-3;
    const json box = {{"type", "box"}, {"min", {x0, y0}}, {"max", {x1, y1}}};
    // A second body far away so that a contact module is built.
    const json far = {{"type", "box"}, {"min", {axi ? 0.0 : -1e-3, 5e-3}}, {"max", {1e-3, 6e-3}}};
    json sc = test::base_scene(geo, json::array({test::body("block", box), test::body("far", far)}));
    sc["contact"] = {{"method", "csph"}, {"formulation", "paper"}, {"boundary_search", "all"}};  // every particle
    Simulation sim(test::scene(sc));
    const auto& ps = sim.particles();
    const Contact& c = *sim.contact();
    const double d0 = 2e-4 / 1.65, h = 2e-4;
    int flagged = 0, missed = 0, wrong = 0, bad_normal = 0;
    double worst_angle = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.body[i] != 0) continue;
      const EdgeInfo e = rect_edge(ps.x[i], x0, x1, y0, y1, axi);
      const bool outer_row = e.dist < 0.6 * d0;
      if (c.boundary()[i]) {
        ++flagged;
        if (!outer_row) ++wrong;
        if (e.corner_dist > 2 * h) {
          const double ang = std::acos(std::clamp(c.normal()[i].dot(e.normal), -1.0, 1.0)) * 180 / M_PI;
          worst_angle = std::max(worst_angle, ang);
          if (ang > 10) ++bad_normal;
        }
      } else if (outer_row) {
        ++missed;
      }
    }
    INFO(geo << ": " << flagged << " flagged, " << wrong << " off the outline, " << missed
             << " outline particles missed, worst normal " << worst_angle << "°");
    CHECK(flagged > 0);
    CHECK(wrong == 0);
    CHECK(missed == 0);
    CHECK(bad_normal == 0);
  }
}

TEST_CASE("boundary particles of a disc, axisymmetric (a ball)", "[case][contact]") {
  const double R = 2e-3;
  const json ball = {{"type", "sphere"}, {"radius", R}, {"center", {0, 0}}};
  const json far = {{"type", "box"}, {"min", {0.0, 5e-3}}, {"max", {1e-3, 6e-3}}};
  json sc = test::base_scene("axisymmetric", json::array({test::body("ball", ball), test::body("far", far)}));
  sc["contact"] = {{"method", "csph"}, {"formulation", "paper"}, {"boundary_search", "all"}};  // every particle
  Simulation sim(test::scene(sc));
  const auto& ps = sim.particles();
  const Contact& c = *sim.contact();
  const double d0 = 2e-4 / 1.65;
  int wrong = 0, flagged = 0, bad_normal = 0;
  double worst = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != 0 || !c.boundary()[i]) continue;
    ++flagged;
    const double r = ps.x[i].norm();
    if (r < R - 1.5 * d0) ++wrong;  // interior, or an axis row away from the surface
    const double ang = std::acos(std::clamp(c.normal()[i].dot(ps.x[i] / r), -1.0, 1.0)) * 180 / M_PI;
    worst = std::max(worst, ang);
    if (ang > 10) { ++bad_normal; WARN("normal off by " << ang << "° at r = " << ps.x[i][0] / d0 << " d0, z = " << ps.x[i][1] / d0 << " d0"); }
  }
  INFO(flagged << " flagged, " << wrong << " inside, worst normal " << worst << "°");
  CHECK(flagged > 0);
  CHECK(wrong == 0);
  CHECK(bad_normal == 0);
}

TEST_CASE("no ghost stress: bodies within a kernel radius but not in contact", "[case][contact]") {
  // A block approaches a plate at 10 m/s; the gap (1.5 d0 between surfaces) stays larger than
  // Eq. 21's reach for 1,000 steps (8 µs × 10 m/s = 0.66 d0), but the kernel (2h = 3.3 d0)
  // spans it. CSPH: the plate stays stress-free (|σ| < 1 kPa, issue 3); RSPH: it is stressed
  // through the kernel before any contact, the paper's ghost stress.
  const double d0 = 2e-4 / 1.65, gap = 1.5 * d0;
  for (const char* method : {"csph", "rsph"}) {
    const json plate = {{"type", "box"}, {"min", {0.0, -1e-3}}, {"max", {3e-3, 0.0}}};
    const json block = {{"type", "box"}, {"min", {0.0, gap}}, {"max", {2e-3, gap + 1e-3}}};
    json sc = test::base_scene("axisymmetric", json::array({test::body("plate", plate), test::body("block", block, 0, -10)}), method);
    Simulation sim(test::scene(sc));
    for (int k = 0; k < 1000; ++k) sim.advance();
    double smax = 0;
    const auto& ps = sim.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.body[i] == 0) smax = std::max(smax, std::abs(ps.p[i]) + von_mises(ps.S[i]));
    INFO(method << ": largest plate stress " << smax << " Pa");
    if (std::string(method) == "csph") CHECK(smax < 1e3);
    else CHECK(smax > 1e6);
  }
}

TEST_CASE("a body sliding past another without penetration feels no force", "[case][contact]") {
  // Surfaces 0.05 d0 apart: within Eq. 21's candidate reach (1.118 d0 between centres) but with
  // no penetration (p = d0 − 1.05 d0 < 0), so no pair acts and the slider keeps its velocity.
  const double d0 = 2e-4 / 1.65, gap = 0.05 * d0;
  const json base = {{"type", "box"}, {"min", {-3e-3, -1e-3}}, {"max", {3e-3, 0.0}}};
  const json slider = {{"type", "box"}, {"min", {-2.5e-3, gap}}, {"max", {-1.5e-3, gap + 6e-4}}};
  json sc = test::base_scene("plane_strain", json::array({test::body("base", base), test::body("slider", slider, 20, 0)}));
  Simulation sim(test::scene(sc));
  int pairs = 0;
  for (int k = 0; k < 500; ++k) {
    sim.advance();
    pairs = std::max(pairs, sim.contact()->active_pairs());
  }
  double dv = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().body[i] == 1) dv = std::max(dv, (sim.particles().v[i] - Vec2(20, 0)).norm());
  INFO("largest velocity change of the slider " << dv << " m/s, most active pairs " << pairs);
  CHECK(pairs == 0);
  CHECK(dv < 1e-9);
}

TEST_CASE("glancing contact in plane strain conserves momentum and does not stick", "[case][contact]") {
  // A disc strikes a block at 45°, 100 m/s. The pairwise penalty force (F_j = −F_i) conserves
  // both momentum components to round-off; after the impact the disc leaves (no pair acts, and
  // it moves away from the block).
  const json block = {{"type", "box"}, {"min", {-4e-3, -2e-3}}, {"max", {4e-3, 0.0}}};
  const double R = 1e-3, d0 = 2e-4 / 1.65;
  const json disc = {{"type", "sphere"}, {"radius", R}, {"center", {-1.5e-3, R + 0.3 * d0}}};
  const double v = 100.0 / std::sqrt(2.0);
  json sc = test::base_scene("plane_strain", json::array({test::body("block", block), test::body("disc", disc, v, -v)}), "csph", 12e-6);
  Simulation sim(test::scene(sc));
  const auto& ps = sim.particles();
  auto momentum = [&] {
    Vec2 p(0, 0);
    double abs = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) { p += ps.m[i] * ps.v[i]; abs += ps.m[i] * ps.v[i].norm(); }
    return std::make_pair(p, abs);
  };
  const auto [p0, abs0] = momentum();
  double drift = 0;
  bool touched = false;
  while (sim.time() < 12e-6) {
    sim.advance();
    REQUIRE(!sim.check());
    touched = touched || sim.contact()->active_pairs() > 0;
    drift = std::max(drift, (momentum().first - p0).norm() / abs0);
  }
  double vy = 0, m = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 1) { vy += ps.m[i] * ps.v[i][1]; m += ps.m[i]; }
  vy /= m;
  INFO("momentum drift " << drift << "; disc's mean v_y after " << sim.time() * 1e6 << " µs: " << vy << " m/s; pairs now " << sim.contact()->active_pairs());
  CHECK(touched);
  CHECK(drift < 1e-12);
  CHECK(vy > 0.0);                               // rebounding, not stuck
  CHECK(sim.contact()->active_pairs() == 0);
}

namespace {

struct SlideWork {
  double t_touch, force, slid, springs, damped;
  double created;  // Energies::contact_created(): the springs' energy measured from the springs
};

// An elastic slider (8 × 4 mm, plane strain) driven along an elastic base at 200 m/s and pressed
// into it at 1 m/s (its top rows held at that velocity, the base's bottom rows held still),
// h = 0.3 mm, for 20 µs of contact: 4.0 mm of sliding under a normal force of 4.4 MN/m at the
// end. Frictionless, the contact can only store energy in its springs and dissipate it in its
// rate term: the work it takes from the bodies, contact + damped (tallied exactly, step by step),
// cannot go below zero but by the leapfrog's error of a spring, O((ω dt)²) of ½ k p², about 1 J.
SlideWork pressed_slide(const std::string& formulation) {
  const json slider = {{"type", "box"}, {"min", {-0.012, 1e-5}}, {"max", {-0.004, 0.00401}}};
  const json base = {{"type", "box"}, {"min", {-0.015, -0.004}}, {"max", {0.015, 0.0}}};
  json s = test::body("slider", slider, 200, -1);
  s["boundary_conditions"] = {{{"type", "prescribed_velocity"}, {"region", {-1, 1, 0.0036, 0.01}}, {"velocity", {200, -1}}}};
  json b = test::body("base", base);
  b["boundary_conditions"] = {{{"type", "prescribed_velocity"}, {"region", {-1, 1, -0.01, -0.0036}}, {"velocity", {0, 0}}}};
  json sc = test::base_scene("plane_strain", json::array({s, b}), "csph", 3e-5);
  sc["resolution"] = {{"h", 3e-4}, {"nph", 1.5}};
  sc["time"] = {{"end_s", 3e-5}, {"cfl", 0.3}};
  sc["kernel"] = {{"type", "cubic_spline"}, {"gradient_correction", "normalized"}};
  sc["contact"]["formulation"] = formulation;
  Simulation sim(test::scene(sc));
  double t_touch = -1;
  while (sim.time() < 3e-5 * (1 - 1e-12)) {
    sim.advance();
    if (t_touch < 0 && sim.contact()->active_pairs() > 0) t_touch = sim.time();
  }
  const Energies en = sim.energies();
  return {t_touch, std::abs(sim.contact()->axial_force_on(1)), 200.0 * (sim.time() - t_touch),
          en.contact_work - en.damped, en.damped, en.contact_created()};
}

void check_slide(const SlideWork& r) {
  INFO("contact from " << r.t_touch * 1e6 << " us; normal force " << r.force << " N/m, slid " << r.slid * 1e3
                       << " mm; the contact's work from the bodies " << r.springs + r.damped << " J (springs "
                       << r.springs << ", rate term " << r.damped << ")");
  REQUIRE(r.t_touch > 0);
  // Tolerance: 1e-4 of the normal force times the sliding distance (an effective friction
  // coefficient of −1e-4), 1.7 J.
  CHECK(r.springs + r.damped > -1e-4 * r.force * r.slid);
}

}  // namespace

TEST_CASE("a pressed frictionless slide: the contact gives the bodies no energy", "[long][known_gap][contact][!mayfail]") {
  // Known gap of the signed gap (docs/stability.md, "A pressed slide creates energy"). Measured:
  // −10.0 J (the springs −56.1 J, the rate term +46.1 J): the contact gives the bodies energy as
  // they slide, like a friction coefficient of −6e-4 (the springs alone −3e-3). In the
  // perforation runs the contact gave the bodies 1–11 % of the impact's energy (blunt nose) and
  // 7–45 % (hemispherical nose; docs/perforation.md). contact.formulation "colour_potential"
  // (below) closes it.
  check_slide(pressed_slide("signed_gap"));
}

TEST_CASE("colour potential: a pressed frictionless slide gives the bodies no energy", "[case][contact]") {
  // contact.formulation "colour_potential": the springs' forces are the gradient of an energy of
  // the positions, so they can store energy and give it back, never make it (contact.h).
  // Measured: +1.11 J (the springs +1.09 J, stored at the end; the rate term +0.02 J), so the
  // contact takes energy, as it must. (The faces touch at 15.0 µs, not 10.0 µs: the colour of
  // the base's lattice at its top row's half spacing reads the faces 5 µm apart; the normal force
  // at the end is then 3.3 MN/m, 3.0 mm slid.)
  const SlideWork r = pressed_slide("colour_potential");
  check_slide(r);
  // The energy balance sees the same: what the contact created beyond its springs' own energy
  // (U = Σ ½ (K/2) δ² A/d0, 0.65 J at the end) and its dashpot is at most the tolerance above
  // (1e-4 of force × slide). Measured −0.45 J (the springs' K = ρc² and volumes move); the
  // signed gap on the same slide +57.3 J (tests/cli: it warns).
  CHECK(r.created < 1e-4 * r.force * r.slid);
}

namespace {

struct SleeveRun {
  double t_on = -1, t_off = -1;   // first and last step with an acting pair
  double stored_max = 0;          // the springs' largest energy, J
  double work_min = 0;            // the contact's least work from the bodies over the run, J
  double created_max = 0;         // the largest contact_created over the run, J
  double volumes = 0;             // ∫ Contact::volume_power dt: Σ U's change through V = m/ρ, J
  double beyond_max = 0;          // the largest |contact_created − volumes| over the run, J
  double omega_dt2 = 0;           // the largest (ω dt)² of the contact's stiffest particle
  double tol = 0;                 // max over the run of ¼ (ω dt)² × the springs' energy, J
  double kinetic0 = 0;
  Energies end;
  double vz_end = 0;              // the sleeve's mean axial velocity at the end, m/s
};

// An elastic steel sleeve (tube r ∈ [1.95, 3.15] mm, 3 mm long) shot at 200 m/s along the axis
// over an elastic steel rod (r < 2 mm, 6 mm long, free): 0.05 mm of interference (a quarter
// spacing), so the sleeve's inner face rides up over the rod's top corner, slides down the rod
// expanded (about 4 µs a rod particle's length of sliding under 150 acting pairs) and comes off
// its bottom end. Axisymmetric, h = 0.3 mm, NPH 1.5, CFL 0.3, ring kernel; frictionless.
SleeveRun sleeve_over_rod(const std::string& stiffness) {
  const json rod = {{"type", "box"}, {"min", {0.0, -6e-3}}, {"max", {2e-3, 0.0}}};
  const json tube = {{"type", "tube"}, {"inner_radius", 1.95e-3}, {"outer_radius", 3.15e-3}, {"length", 3e-3}, {"center", {0.0, 1.8e-3}}};
  const double end = 5.2e-5;
  json sc = test::base_scene("axisymmetric", json::array({test::body("rod", rod), test::body("sleeve", tube, 0, -200)}), "csph", end);
  sc["resolution"] = {{"h", 3e-4}, {"nph", 1.5}};
  sc["time"] = {{"end_s", end}, {"cfl", 0.3}};
  sc["contact"]["formulation"] = "colour_potential";
  sc["contact"]["stiffness_coefficient"] = stiffness;
  Simulation sim(test::scene(sc));
  SleeveRun r;
  r.kinetic0 = sim.energies().kinetic;
  double t_prev = 0, pv_prev = 0;
  while (sim.time() < end * (1 - 1e-12)) {
    sim.advance();
    const double dt = sim.time() - t_prev;
    t_prev = sim.time();
    const Contact& c = *sim.contact();
    const Energies en = sim.energies();
    if (c.active_pairs() > 0) {
      if (r.t_on < 0) r.t_on = sim.time();
      r.t_off = sim.time();
    }
    r.volumes += 0.5 * dt * (pv_prev + c.volume_power());  // the trapezoid, as the dashpot's
    pv_prev = c.volume_power();
    // The leapfrog's energy error of a spring: ½ k x² is off the conserved (shadow) energy by up
    // to (ω dt)²/4 of it; ω of the stiffest particle from its stable step, dt_c = 2/ω (undamped).
    const double wdt2 = std::isfinite(c.stable_dt()) ? std::pow(2.0 * dt / c.stable_dt(), 2) : 0.0;
    r.omega_dt2 = std::max(r.omega_dt2, wdt2);
    r.tol = std::max(r.tol, 0.25 * wdt2 * en.contact);
    r.stored_max = std::max(r.stored_max, en.contact);
    r.work_min = std::min(r.work_min, en.contact_work);
    r.created_max = std::max(r.created_max, en.contact_created());
    r.beyond_max = std::max(r.beyond_max, std::abs(en.contact_created() - r.volumes));
  }
  r.end = sim.energies();
  const ParticleSet& ps = sim.particles();
  double mv = 0, m = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 1) { mv += ps.m[i] * ps.v[i][1]; m += ps.m[i]; }
  r.vz_end = mv / m;
  return r;
}

}  // namespace

TEST_CASE("colour potential, axisymmetric: a sleeve slid over a rod with interference stores and returns its energy",
          "[case][contact]") {
  // issue 33, item 6. Frictionless, the contact's forces are the gradient of its springs' energy
  // Σ U in the positions (tests/unit/colour_potential_test.cpp), so it can store energy and give
  // it back, and its rate term dissipate it: its work from the bodies (contact_work) stays ≥ 0,
  // stored → 0 once the sleeve is off the rod, and what it created beyond its springs and its
  // dashpot (contact_created = stored + damped − work) is the energy Σ U gained through what is
  // not a position: the volumes m/ρ in the colour and the faces, tallied here from
  // Contact::volume_power, and K (held here: stiffness_coefficient "youngs", E of each body). The
  // rest is the leapfrog's error of a spring, (ω dt)²/4 of the springs' energy: the tolerance.
  // Measured: stored at most 0.0496 J (impact energy 9.06 J), the dashpot 0.040 J, the work at
  // least 0; created at most 0.0239 J and 0.0037 J at the end, the volumes' 0.0037 J at the end;
  // |created − volumes| at most 3.7e-5 J against a tolerance of 8.3e-4 J.
  // (Stiffness "p_wave", K = ρc² of the state, as the scenes: created 0.0245 J at most, and
  // |created − volumes| 7.9e-4 J, K's share, 96 % of the tolerance: so K is held here; with K and
  // the volumes frozen, in a scratch build, created 2.2e-5 J. The volumes of the reference state instead
  // of m/ρ would close it, but then the rods at ±1,000 m/s overlap by 0.98 spacings (Wendland C2),
  // against 0.36: a shocked face's colour must see its density.)
  const SleeveRun r = sleeve_over_rod("youngs");
  INFO("contact " << r.t_on * 1e6 << "–" << r.t_off * 1e6 << " µs; springs' energy at most " << r.stored_max
       << " J, at the end " << r.end.contact << " J; the contact's work from the bodies: least " << r.work_min
       << " J, at the end " << r.end.contact_work << " J (dashpot " << r.end.damped << " J); created: largest "
       << r.created_max << " J, at the end " << r.end.contact_created() << " J; through the volumes " << r.volumes
       << " J; |created − volumes| at most " << r.beyond_max << " J; tolerance " << r.tol
       << " J ((ω dt)² up to " << r.omega_dt2 << "); impact energy " << r.kinetic0 << " J; sleeve's v_z at the end "
       << r.vz_end << " m/s");
  REQUIRE(r.t_on > 0);
  CHECK(r.t_off < 5.0e-5);               // off the rod before the end
  CHECK(r.end.contact == 0.0);           // nothing stored once off
  CHECK(r.work_min > -r.tol);
  CHECK(r.beyond_max < r.tol);
  CHECK(std::abs(r.end.contact_created() - r.volumes) < r.tol);
}
