// Coulomb friction on a rigid "projection" wall (scene key walls[].friction / contact.friction,
// Simulation::apply_walls) against rigid-body impact theory: an elastic steel disc (plane
// strain: a "sphere" is a disc) strikes the wall y = 0 obliquely at v = (v_t, −v_n).
//
// Rigid-disc theory (I = mR²/2, normal impulse J_n = m|Δv_n|, tangential J_t, contact point a
// lever arm R below the centre; slip of the contact point s = v_t + ωR, ω anticlockwise):
//  - frictionless (μ = 0): J_t = 0, v_t unchanged;
//  - sliding throughout: J_t = μ J_n, so |Δv_t| = μ|Δv_n| and ωR = −2μ|Δv_n|; it slides
//    throughout while the slip change 3μ|Δv_n| stays below v_t, i.e. μ < v_t/(3|Δv_n|)
//    = v_t/(3(1+e)v_n);
//  - sticking (μ above that): the slip stops, J_t = m v_t/3, so v_t' = (2/3)v_t and ωR = −v_t'.
// The body's mean velocity is its momentum over its mass (the internal forces conserve momentum
// to round-off, so only the wall changes it); ω is its angular momentum about the centre of mass
// over its moment of inertia there, both summed over the particles.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cases/run_support.h"
#include "cases/scene_support.h"

using namespace csph;
using nlohmann::json;

namespace {

struct DiscImpact {
  Vec2 v0{0, 0}, v1{0, 0};   // mean velocity before and after (x tangential, y normal)
  double omega = 0;          // final rigid rotation about the centre of mass, rad/s (anticlockwise)
  double radius = 0;         // R, m
  double spacing = 0;        // d0, m
  double patch_slip = NAN;   // mass-weighted mean tangential velocity of the particles on the
                             // wall at the instant of deepest compression (mean v_n crosses 0)
  int patch_count = 0;       // how many particles were on the wall then
  double contact_end = -1;   // last step with a wall impulse, s
  double balance = 0;        // (kinetic + internal + wall tally) at the end / at the start
  double wall_J = 0, e0 = 0;
  double min_distance = 1e300;
  long steps = 0;
};

// The rigid rotation about the centre of mass: angular momentum over moment of inertia there.
double rigid_omega(const ParticleSet& ps, const Vec2& vc) {
  Vec2 xc(0, 0);
  double m = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) { xc += ps.m[i] * ps.x[i]; m += ps.m[i]; }
  xc /= m;
  double L = 0, I = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec2 r = ps.x[i] - xc, u = ps.v[i] - vc;
    L += ps.m[i] * (r[0] * u[1] - r[1] * u[0]);
    I += ps.m[i] * r.squaredNorm();
  }
  return L / I;
}

// The disc of radius R (plane strain, steel, h as given) starting 10 µm above the wall at
// (v_t, −v_n), run until half a microsecond after the wall's last impulse. The rotation is
// taken then: in free flight the SPH sums do not conserve angular momentum exactly (the
// deviatoric pair forces are not central; a spinning disc loses ~1.4 % of its spin a µs here).
DiscImpact strike(double mu, double vt, double vn, double h, double R = 2e-3, double dt_scale = 1.0) {
  const json disc = {{"type", "sphere"}, {"radius", R}, {"center", {0.0, R + 1e-5}}};
  json j = test::base_scene("plane_strain", json::array({test::body("disc", disc, vt, -vn)}), "none", 60e-6);
  j["resolution"]["h"] = h;
  j["time"]["dt_s"] = dt_scale * 8e-9 * h / 2e-4;  // the suite's 8 ns at h = 0.2 mm (CFL ≈ 0.25)
  j["contact"]["friction"] = mu;
  j["walls"] = json::array({{{"point", {0.0, 0.0}}, {"normal", {0.0, 1.0}}, {"method", "projection"}}});
  const SceneDesc sc = test::scene(j);
  REQUIRE(sc.walls[0].friction == mu);
  Simulation sim(sc);
  const auto& ps = sim.particles();
  auto mean_v = [&] {
    Vec2 p(0, 0);
    double m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) { p += ps.m[i] * ps.v[i]; m += ps.m[i]; }
    return Vec2(p / m);
  };
  DiscImpact out;
  out.radius = R;
  out.spacing = sc.spacing();
  out.v0 = mean_v();
  const double e0 = sim.energies().total();
  out.e0 = e0;
  Vec2 prev = out.v0;
  while (sim.time() < sc.end_s * (1 - 1e-12)) {
    sim.advance();
    ++out.steps;
    if (auto bad = sim.check()) FAIL("unstable: " << bad->what);
    const Vec2 v = mean_v();
    if (std::isnan(out.patch_slip) && prev[1] < 0.0 && v[1] >= 0.0) {
      double mv = 0, m = 0;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.x[i][1] < 0.5 * ps.spacing[i] * (1 + 1e-9)) {  // held on the plane (apply_walls' test)
          mv += ps.m[i] * ps.v[i][0];
          m += ps.m[i];
          ++out.patch_count;
        }
      out.patch_slip = m > 0 ? mv / m : NAN;
    }
    // An impulse above round-off of the momentum: the wall acted in this step.
    if ((v - prev).norm() > 1e-12 * out.v0.norm()) out.contact_end = sim.time();
    prev = v;
    for (std::size_t i = 0; i < ps.size(); ++i) out.min_distance = std::min(out.min_distance, ps.x[i][1]);
    if (out.contact_end > 0 && sim.time() > out.contact_end + 0.5e-6) break;
  }
  out.v1 = mean_v();
  out.omega = rigid_omega(ps, out.v1);
  out.wall_J = sim.energies().wall;
  out.balance = sim.energies().total() / e0;
  return out;
}

void report(const char* what, double mu, const DiscImpact& r) {
  const double dvn = r.v1[1] - r.v0[1], dvt = r.v1[0] - r.v0[0];
  UNSCOPED_INFO(what << " (mu = " << mu << "): v " << r.v0[0] << ", " << r.v0[1] << " -> " << r.v1[0] << ", "
                     << r.v1[1] << " m/s; dv_n " << dvn << ", dv_t " << dvt << " (mu dv_n " << mu * dvn
                     << "), slip of the particles on the wall at deepest compression " << r.patch_slip << " m/s ("
                     << r.patch_count << " particles), omega R " << r.omega * r.radius << " m/s, contact-point slip "
                     << r.v1[0] + r.omega * r.radius << " m/s, contact ends " << r.contact_end * 1e6
                     << " us, " << r.steps << " steps, wall_J " << r.wall_J << " of " << r.e0
                     << " J, energy balance " << r.balance);
}

// 45°: v_t = v_n = 10 m/s. With e ≈ 1 the sliding bound is v_t/(3(1+e)v_n) ≈ 1/6.
constexpr double kV = 10.0;
constexpr double kH = 2e-4;      // coarse: 17 rings, about 900 particles

}  // namespace

TEST_CASE("friction: a frictionless wall leaves the disc's tangential velocity unchanged", "[case][friction]") {
  const DiscImpact r = strike(0.0, kV, kV, kH);
  report("frictionless", 0.0, r);
  CHECK(r.contact_end > 0);
  CHECK(r.v1[1] > 0.5 * kV);  // the disc has left the wall
  CHECK(r.min_distance > 0.0);
  // Only normal impulses: the tangential momentum is unchanged to round-off (the internal forces
  // conserve it to ~1e-16 of Σ|m v|; 1e-12 leaves room for the step count).
  CHECK(r.v1[0] == Approx(r.v0[0]).epsilon(1e-12));
  // No rotation is given either: the disc's |ω|R stays round-off and vibration small.
  CHECK(std::abs(r.omega * r.radius) < 1e-3 * kV);
}

TEST_CASE("friction: sliding, the tangential velocity changes by mu times the normal change", "[case][friction]") {
  // μ = 0.1: 0.6 of the sliding bound v_t/(3(1+e)v_n) ≈ 0.17 at 45° (e ≈ 0.95).
  const double mu = 0.1;
  const DiscImpact r = strike(mu, kV, kV, kH);
  report("sliding", mu, r);
  const double dvn = r.v1[1] - r.v0[1], dvt = r.v1[0] - r.v0[0];
  CHECK(dvn > 1.5 * kV);  // rebounds (e > 0.5)
  CHECK(dvt < 0.0);       // friction opposes the slip
  // While a particle slides, its tangential impulse is exactly μ times its normal one (both
  // parts of apply_walls' impulse), so the sums agree to round-off; one particle that stuck
  // for one step would fall short by far more than 1e-6.
  CHECK(std::abs(dvt) == Approx(mu * std::abs(dvn)).epsilon(1e-6));
  // The particles on the wall still slip at the deepest compression, and the contact point at
  // the end: the sliding regime held throughout.
  CHECK(r.patch_count > 0);
  CHECK(r.patch_slip > 0.5 * kV);
  CHECK(r.v1[0] + r.omega * r.radius > 0.0);
  // Rotation: the angular impulse J_t·ℓ about the centre, ℓ = R − dr/2 the lever arm of the
  // outer ring's centres (dr = R/17 here: −2.9 %), over the layout's moment of inertia I
  // (measured 0.9983 of mR²/2): ωR = −2μ|Δv_n|·(ℓ/R)·(mR²/2)/I. ±2 %: the patch's compression
  // shortens ℓ, and the SPH sums lose angular momentum (a free disc's spin decays ~1.4 %/µs
  // here, the deviatoric pair forces not being central) while the spin builds over the 5 µs.
  const double dr = r.radius / std::lround(r.radius / r.spacing);
  const double rigid = -2.0 * mu * std::abs(dvn) * (1.0 - 0.5 * dr / r.radius) / 0.9983;
  CHECK(r.omega * r.radius == Approx(rigid).epsilon(0.02));
  // The friction's work is in wall_J: the balance closes as the frictionless wall's (wall_test.cpp).
  CHECK(r.wall_J > 0.05 * r.e0);
  CHECK(r.balance == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("friction: sticking, the particles on the wall stop slipping", "[case][friction]") {
  // μ = 0.5: 3× the sliding bound, so the slip the contact can stop is stopped.
  const double mu = 0.5;
  const DiscImpact r = strike(mu, kV, kV, kH);
  report("sticking", mu, r);
  const double dvn = r.v1[1] - r.v0[1], dvt = r.v1[0] - r.v0[0];
  // At the deepest compression the particles held on the wall do not slip: the impulse form
  // stops their tangential velocity exactly when μ times the normal impulse allows (sliding:
  // 6.9 m/s at the same instant, test above).
  CHECK(r.patch_count > 0);
  CHECK(std::abs(r.patch_slip) < 1e-12 * kV);
  // Coulomb's bound holds, and is not reached: the contact stuck.
  CHECK(dvt < 0.0);
  CHECK(std::abs(dvt) < 0.9 * mu * std::abs(dvn));
  CHECK(r.balance == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("friction: sticking against rigid-disc theory (v_t -> 2/3 v_t, the slip stops)",
          "[long][known_gap][friction][!mayfail]") {
  // Rigid-disc theory: J_t = m v_t/3, v_t' = (2/3)v_t, the contact point's final slip 0; ±5 %
  // of v_t. Known gap, measured at h = 0.2 mm: v_t' = 4.08 m/s (−39 %), final slip −7.36 m/s:
  // the slip reverses, a tangential restitution β = −s'/s ≈ 0.74 (0.70 at h = 0.1 mm; 0.74 at
  // dt/2; 0.64 at μ = 2; 0.69 at 30°). Not the friction law: the patch on the wall is stuck (at
  // μ = 5 from first touch; at 0.5 from 2.8 µs on, arriving particles first slide), and the angular impulse matches the rigid lever arm to
  // 0.3 %. It is the disc's elasticity, which rigid-body theory leaves out: the disc's rigid
  // slip v_t + ωR passes through zero at 2.7 µs of the 4.1 µs contact with the patch still
  // stuck and goes on falling — the shear between the stuck patch and the disc is a tangential
  // spring, loaded while the slip is forward and unloading as it reverses, the tangential
  // rebound of elastic bodies (Maw, Barber & Fawcett, Wear 38 (1976) 101); wall_J takes 0.25 J
  // against the 1.64 J a rigid stick dissipates. Its phase sets the final slip: measured from
  // the quarter periods (slip zero at 1.65 µs after first touch, deepest compression at
  // 1.95 µs) ω_t/ω_n ≈ 1.2, so cos(1.2π) ≈ −0.8. Not validated quantitatively: no elastic
  // reference for the disc is done here, and a linear-spring estimate with Mindlin's
  // k_t/k_n = 2(1−ν)/(2−ν) = 0.90 (ν = 0.185) and the tangential mass m/3 gives ω_t/ω_n = 1.64,
  // a final slip of +0.43 s (not reversed): the SPH patch (4 particles) may be too compliant.
  const double mu = 0.5;
  const DiscImpact r = strike(mu, kV, kV, kH);
  report("sticking vs rigid disc", mu, r);
  CHECK(r.v1[0] == Approx(2.0 / 3.0 * r.v0[0]).epsilon(0.05));
  CHECK(std::abs(r.v1[0] + r.omega * r.radius) < 0.05 * kV);
}

TEST_CASE("friction: the scene keys, their default and their refusals", "[case][friction]") {
  const json disc = {{"type", "sphere"}, {"radius", 2e-3}, {"center", {0.0, 2.1e-3}}};
  auto with = [&](const json& contact, const json& wall) {
    json j = test::base_scene("plane_strain", json::array({test::body("disc", disc, 1.0, -1.0)}), "none");
    j["contact"].update(contact);
    j["walls"] = json::array({wall});
    return j;
  };
  const json proj = {{"point", {0.0, 0.0}}, {"normal", {0.0, 1.0}}, {"method", "projection"}};
  const json mirror = {{"point", {0.0, 0.0}}, {"normal", {0.0, 1.0}}, {"method", "mirror"}};
  // The default is frictionless (the paper), and a wall inherits contact.friction unless it sets
  // its own; the resolved scene (DIR/scene.json) holds both values.
  CHECK(test::scene(with(json::object(), proj)).walls[0].friction == 0.0);
  const SceneDesc inherited = test::scene(with({{"friction", 0.3}}, proj));
  CHECK(inherited.contact.friction == 0.3);
  CHECK(inherited.walls[0].friction == 0.3);
  CHECK(inherited.resolved["walls"][0]["friction"] == 0.3);
  CHECK(inherited.resolved["contact"]["friction"] == 0.3);
  json own = proj;
  own["friction"] = 0.7;
  CHECK(test::scene(with({{"friction", 0.3}}, own)).walls[0].friction == 0.7);
  // Refused, naming the key: negative, not a number, and any friction on a mirror wall
  // (inherited included) — its normal force is not separable from the ghost sums.
  CHECK_THROWS_WITH(test::scene(with({{"friction", -0.1}}, proj)), Catch::Contains("contact.friction: expected a number in [0, 10]"));
  own["friction"] = "rough";
  CHECK_THROWS_WITH(test::scene(with(json::object(), own)), Catch::Contains("walls[0].friction: expected a number"));
  CHECK_THROWS_WITH(test::scene(with({{"friction", 0.3}}, mirror)),
                    Catch::Contains("walls[0].friction: expected 0 for a \"mirror\" wall"));
  json mirror0 = mirror;
  mirror0["friction"] = 0.0;  // a frictionless mirror wall beside body-body friction: accepted
  CHECK(test::scene(with({{"friction", 0.3}}, mirror0)).walls[0].friction == 0.0);
}

TEST_CASE("friction: sliding and sticking at h = 0.1 mm", "[case][friction][long]") {
  // The finer disc (about 3,600 particles): the same identities as at 0.2 mm, same tolerances
  // and reasons (tests above). Measured: sticking v_t' = 4.27 m/s, final slip −6.95 m/s.
  const DiscImpact s = strike(0.1, kV, kV, 1e-4);
  report("sliding, h = 0.1 mm", 0.1, s);
  CHECK(std::abs(s.v1[0] - s.v0[0]) == Approx(0.1 * std::abs(s.v1[1] - s.v0[1])).epsilon(1e-6));
  CHECK(s.patch_slip > 0.5 * kV);
  CHECK(s.balance == Approx(1.0).epsilon(2e-3));
  const DiscImpact k = strike(0.5, kV, kV, 1e-4);
  report("sticking, h = 0.1 mm", 0.5, k);
  CHECK(std::abs(k.patch_slip) < 1e-12 * kV);
  CHECK(k.balance == Approx(1.0).epsilon(2e-3));
}

// ---------------------------------------------------------------------------------------------
// Body–body friction (the CSPH pair force): the disc strikes a steel block instead of the wall.

namespace {

// The disc's mean velocity after striking a block 12 mm × 3 mm (its top face y = 0) at
// (v_t, −v_n), CSPH contact of the given formulation, μ as given; run until 1 µs after the last
// pair let go (or 15 µs: the contact lasts ≈ 4 µs).
std::pair<Vec2, Vec2> strike_block(double mu, const std::string& formulation, double vt, double vn) {
  const double R = 2e-3;
  const json disc = {{"type", "sphere"}, {"radius", R}, {"center", {0.0, R + 2e-5}}};
  const json block = {{"type", "box"}, {"min", {-6e-3, -3e-3}}, {"max", {6e-3, 0.0}}};
  json j = test::base_scene("plane_strain", json::array({test::body("disc", disc, vt, -vn), test::body("block", block)}),
                            "csph", 15e-6);
  j["contact"]["friction"] = mu;
  j["contact"]["formulation"] = formulation;
  j["time"] = {{"end_s", 15e-6}, {"cfl", 0.3}};
  Simulation sim(test::scene(j));
  const auto& ps = sim.particles();
  auto disc_v = [&] {
    Vec2 p(0, 0);
    double m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.body[i] == 0) { p += ps.m[i] * ps.v[i]; m += ps.m[i]; }
    return Vec2(p / m);
  };
  const Vec2 v0 = disc_v();
  double last = -1;
  bool touched = false;
  while (sim.time() < 15e-6) {
    sim.advance();
    REQUIRE(!sim.check());
    if (sim.contact()->active_pairs() > 0) { touched = true; last = sim.time(); }
    if (touched && sim.time() > last + 1e-6) break;
  }
  REQUIRE(touched);
  return {v0, disc_v()};
}

}  // namespace

namespace {

// |Δv_t| with μ = 0.1 less the μ = 0 run's, against μ|Δv_n|; and the μ = 0 run's |Δv_t|/|Δv_n|.
void check_block_friction(const std::string& formulation) {
  const auto [a0, a1] = strike_block(0.0, formulation, 10.0, 10.0);
  const auto [b0, b1] = strike_block(0.1, formulation, 10.0, 10.0);
  const double tilt = std::abs(a1[0] - a0[0]) / std::abs(a1[1] - a0[1]);
  const double dvt = std::abs(b1[0] - b0[0]) - std::abs(a1[0] - a0[0]), dvn = std::abs(b1[1] - b0[1]);
  INFO(formulation << ": μ = 0: v_t " << a0[0] << " → " << a1[0] << " (" << 100 * tilt << " % of |Δv_n|); μ = 0.1: "
                   << "|Δv_t| − the frictionless one = " << dvt << ", μ|Δv_n| = " << 0.1 * dvn);
  CHECK(tilt < 0.01);
  CHECK(dvt == Approx(0.1 * dvn).epsilon(0.05));
}

}  // namespace

TEST_CASE("friction between bodies: a disc striking a block obliquely, sliding", "[case][friction]") {
  // Each acting pair carries a tangential force of exactly μ times its normal force while it
  // slides (physics/friction.h), so friction changes the disc's tangential velocity by
  // μ|Δv_n| whatever the block's flexibility. Disc at 45°, 10 m/s each way, μ = 0.1 (the
  // rigid-disc bound for sliding throughout: μ < v_t/(3|Δv_n|) ≈ 0.17). Without friction the
  // pair normals of the curved disc, tilted off the block's, already give a tangential impulse:
  // measured 0.93 % of the normal one (bound 1 %, set before it was measured), subtracted from
  // the friction run's. Tolerance
  // 5 %: a pair whose slip falls below the creep speed μF_n/c sticks on the regularising dashpot
  // and carries less than μF_n. Measured with the signed gap: 1.202 against 1.192 (+0.8 %).
  check_block_friction("signed_gap");
}

TEST_CASE("friction between bodies under the paper's formulation", "[long][known_gap][friction][!mayfail]") {
  // Known gap, measured: friction's share 0.656 against μ|Δv_n| = 1.232 (−47 %). The paper's
  // penalty is about a twentieth as stiff as the material (docs/accuracy.md, Hertz), so the
  // pairs overlap deeply, their normal force over the rate coefficient, F_n/c = ṗ + E*p/(Z*d0),
  // is large, and the creep speed μF_n/c of the regularised stick exceeds the 10 m/s slip: the
  // pairs stick on the dashpot below the Coulomb bound. The frictionless tilt: 1.2 %.
  check_block_friction("paper");
}
