// Tubes, polygons and nosed rods (src/scene/shapes.cpp, src/scene/build.cpp): each body's
// volume Σ m/ρ0 and mass against the exact figure, and the scene reader's refusals.
//
// Tolerances. A shape whose edges lie on the lattice's cell edges (a tube: the radial count is
// fitted to the wall; a polygon with edges a whole number of spacings from the lattice's
// origin) is filled exactly, and the ring volumes 2π r dr dz at the cells' centroid radii add
// up to the exact volume: 1e-12, round-off. A cut edge (slanted, curved) leaves a staircase:
// each cell its centre decides is in or out, so at most the half cell either side of the edge
// is wrong — a relative error bounded by (cut perimeter · d0/2)/area (axisymmetric: weighted
// by 2π r, i.e. 2π ∫ r ds · d0/2 over the cut edges, over the volume). That bound is first
// order in d0 and the tests hold each cut shape to it at two spacings. The in and out halves
// mostly cancel, so the measured errors are 10 to 1000 times smaller and do not fall cleanly by
// 2 per halving (which cells straddle an edge changes irregularly; where a curved nose meets
// the cylinder tangentially the outer column stays full over a stretch ~ sqrt(R d0)): the
// hidden test "[shape_sweep]" prints them at four spacings (docs/scene.md quotes them).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scene/build.h"
#include "io/json_reader.h"
#include "scene/scene.h"

using namespace csph;
using nlohmann::json;

namespace {

constexpr double kRho0 = 7850.0;
constexpr double kNph = 1.5;

json scene_json(const std::string& geometry, const json& shape, double h, double vz = 0.0) {
  json j;
  j["geometry"] = geometry;
  j["resolution"] = {{"h", h}, {"nph", kNph}};
  j["time"] = {{"end_s", 1e-6}};
  j["materials"] = {{"steel", {{"density", kRho0}, {"shear_modulus", 80e9},
                               {"eos", {{"type", "mie_gruneisen"}, {"c0", 3600}}}}}};
  j["bodies"] = json::array({{{"name", "b"}, {"material", "steel"}, {"shape", shape}, {"velocity", {0, vz}}}});
  j["output"] = json::object();
  return j;
}

SceneDesc one_body(const std::string& geometry, const json& shape, double h, double vz = 0.0) {
  return parse_scene(scene_json(geometry, shape, h, vz), "shape-test.json");
}

struct Totals {
  double volume = 0.0, mass = 0.0;
};

// Σ m/ρ0 and Σ m of the one body laid out (axisymmetric: the revolved volume; plane strain:
// the area, per unit depth).
Totals totals(const std::string& geometry, const json& shape, double h) {
  const ParticleSet ps = build_particles(one_body(geometry, shape, h));
  Totals t;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    t.volume += ps.m[i] / ps.rho[i];
    t.mass += ps.m[i];
  }
  return t;
}

// The message of the SceneError a scene raises ("" if it is accepted and laid out).
std::string refusal(const json& j) {
  try {
    build_particles(parse_scene(j, "shape-test.json"));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// A tangent ogive's volume, π ∫0^L (sqrt(R² − x²) − (R − a))² dx with x from the base and
// sqrt(R² − L²) = R − a: π [R² L − L³/3 − (R − a) R² asin(L/R)] (hemisphere, R = L = a: 2πa³/3).
double ogive_volume(double a, double R, double L) {
  return M_PI * (R * R * L - L * L * L / 3.0 - (R - a) * R * R * std::asin(L / R));
}

// Its meridian section's area across the axis (both sides), 2 ∫0^L (sqrt(R² − x²) − (R − a)) dx
// = R² asin(L/R) − (R − a) L (hemisphere: πa²/2).
double ogive_area(double a, double R, double L) { return R * R * std::asin(L / R) - (R - a) * L; }

// A shape whose outline the lattice cuts, with its exact volume (axisymmetric) or area (plane
// strain) and the staircase bound per metre of spacing: (2π ∫ r ds | ∫ ds)·½ / exact, over the
// cut edges.
struct CutCase {
  std::string name, geometry;
  json shape;
  double exact, bound_per_m;
};

std::vector<CutCase> cut_cases() {
  std::vector<CutCase> out;
  // Polygons: area, centroid r̄ (Pappus: V = 2π r̄ A), length and ∫ r ds of the outline (all
  // edges slanted: all cut).
  auto polygon = [&](const std::string& name, const std::vector<Vec2>& P) {
    json pts = json::array();
    double A = 0.0, rA = 0.0, len = 0.0, rds = 0.0;
    for (std::size_t k = 0; k < P.size(); ++k) {
      const Vec2 a = P[k], b = P[(k + 1) % P.size()];
      pts.push_back({a[0], a[1]});
      const double cr = a[0] * b[1] - b[0] * a[1];
      A += 0.5 * cr;
      rA += (a[0] + b[0]) * cr / 6.0;  // ∫ r dA
      len += (b - a).norm();
      rds += 0.5 * (a[0] + b[0]) * (b - a).norm();
    }
    const json shape = {{"type", "polygon"}, {"points", pts}};
    out.push_back({name, "axisymmetric", shape, 2 * M_PI * std::abs(rA), 2 * M_PI * rds * 0.5 / (2 * M_PI * std::abs(rA))});
    out.push_back({name, "plane_strain", shape, std::abs(A), len * 0.5 / std::abs(A)});
  };
  // A triangle touching the axis, clockwise on purpose.
  polygon("triangle", {{0.0, 0.0}, {1.3e-3, 6.2e-3}, {4.1e-3, 0.3e-3}});
  // An L (arms 6 × 1.5 mm and 1.5 × 5 mm, area 16.5 mm²) turned by 20° about its corner.
  const double th = 20.0 * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  std::vector<Vec2> L;
  for (const Vec2& p : std::vector<Vec2>{{0, 0}, {6e-3, 0}, {6e-3, 1.5e-3}, {1.5e-3, 1.5e-3}, {1.5e-3, 6.5e-3}, {0, 6.5e-3}})
    L.emplace_back(2.5e-3 + c * p[0] - s * p[1], 1e-3 + s * p[0] + c * p[1]);
  polygon("slanted L", L);

  // Nosed rods, a = 2 mm, L = 12 mm: only the nose's surface (length s_n) is cut; the rest is
  // the cylinder's fitted lattice. Axisymmetric bound 2π a s_n ½ / V (r ≤ a on the nose).
  const double a = 2e-3, len = 12e-3;
  auto rod = [&](const std::string& name, const json& nose, double Ln, double s_n, double V_nose, double A_nose) {
    const json shape = {{"type", "rod"}, {"radius", a}, {"length", len}, {"center", {0, 0}}, {"nose", nose}};
    const double V = M_PI * a * a * (len - Ln) + V_nose, A = 2 * a * (len - Ln) + A_nose;
    out.push_back({name, "axisymmetric", shape, V, 2 * M_PI * a * s_n * 0.5 / V});
    out.push_back({name, "plane_strain", shape, A, 2 * s_n * 0.5 / A});
  };
  const double Lc = 5e-3;
  rod("conical rod", {{"type", "conical"}, {"length", Lc}}, Lc, std::hypot(a, Lc), M_PI * a * a * Lc / 3.0, a * Lc);
  const double psi = 3.0, R = 2 * psi * a, Lo = a * std::sqrt(4 * psi - 1);
  rod("ogive rod (crh 3)", {{"type", "ogive"}, {"crh", psi}}, Lo, R * std::asin(Lo / R), ogive_volume(a, R, Lo),
      ogive_area(a, R, Lo));
  rod("hemispherical rod", {{"type", "hemispherical"}, {"end", "+z"}}, a, 0.5 * M_PI * a,
      2.0 / 3.0 * M_PI * a * a * a, 0.5 * M_PI * a * a);
  return out;
}

double volume_error(const CutCase& c, double h) { return totals(c.geometry, c.shape, h).volume / c.exact - 1.0; }

}  // namespace

TEST_CASE("tube: volume π(ro² − ri²)L, plane strain two walls 2(ro − ri)L, exactly", "[unit][shape]") {
  const double ri = 2.1e-3, ro = 3.3e-3, L = 7.7e-3;
  const json tube = {{"type", "tube"}, {"inner_radius", ri}, {"outer_radius", ro}, {"length", L}, {"center", {0, 1e-3}}};
  const Totals axi = totals("axisymmetric", tube, 4e-4);
  CHECK(axi.volume == Approx(M_PI * (ro * ro - ri * ri) * L).epsilon(1e-12));
  CHECK(axi.mass == Approx(kRho0 * M_PI * (ro * ro - ri * ri) * L).epsilon(1e-12));
  json off = tube;
  off["center"] = {5e-3, 1e-3};
  const Totals ps = totals("plane_strain", off, 4e-4);
  CHECK(ps.volume == Approx(2.0 * (ro - ri) * L).epsilon(1e-12));

  // The walls straddle the centre line x = center.x; nothing in the bore.
  const ParticleSet p = build_particles(one_body("plane_strain", off, 4e-4));
  for (const Vec2& x : p.x) {
    const double d = std::abs(x[0] - 5e-3);
    REQUIRE((d > ri && d < ro));
  }
}

TEST_CASE("tube: clamped_rim holds the particles within its width of the outer radius", "[unit][shape]") {
  json j = scene_json("axisymmetric", {{"type", "tube"}, {"inner_radius", 2e-3}, {"outer_radius", 4e-3}, {"length", 4e-3}}, 4e-4);
  j["bodies"][0]["boundary_conditions"] = json::array({{{"type", "clamped_rim"}, {"width", 5e-4}}});
  const ParticleSet ps = build_particles(parse_scene(j, "shape-test.json"));
  int fixed = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    CHECK(bool(ps.fixed[i]) == (4e-3 - ps.x[i][0] < 5e-4));
    fixed += ps.fixed[i];
  }
  CHECK(fixed > 0);
}

TEST_CASE("polygon on the lattice (an L): volume exact, Pappus 2π r̄ A and plane-strain A", "[unit][shape]") {
  // The axisymmetric lattice starts at r = 0 and the polygon's lowest z, the plane-strain one
  // at its lowest x and y: an L with every edge a whole number of spacings from those is
  // filled exactly.
  const double h = 4e-4, d = h / kNph, z0 = -1.3e-3, x0 = 0.7e-3;
  auto L_shape = [&](double ox) {
    return json::array({{ox, z0}, {ox + 12 * d, z0}, {ox + 12 * d, z0 + 4 * d}, {ox + 5 * d, z0 + 4 * d},
                        {ox + 5 * d, z0 + 15 * d}, {ox, z0 + 15 * d}});
  };
  // Area 12·4 + 5·11 = 103 cells; centroid r̄ from the two rectangles.
  const double A = 103 * d * d;
  SECTION("axisymmetric, touching the axis") {
    const double rbar = (48 * 6 * d + 55 * 2.5 * d) / 103;
    const Totals t = totals("axisymmetric", {{"type", "polygon"}, {"points", L_shape(0.0)}}, h);
    CHECK(t.volume == Approx(2 * M_PI * rbar * A).epsilon(1e-12));
    CHECK(t.mass == Approx(kRho0 * 2 * M_PI * rbar * A).epsilon(1e-12));
  }
  SECTION("axisymmetric, off the axis by whole spacings (a ring)") {
    const double rbar = (48 * (6 * d + 3 * d) + 55 * (2.5 * d + 3 * d)) / 103;
    const Totals t = totals("axisymmetric", {{"type", "polygon"}, {"points", L_shape(3 * d)}}, h);
    CHECK(t.volume == Approx(2 * M_PI * rbar * A).epsilon(1e-12));
  }
  SECTION("plane strain, anywhere") {
    const Totals t = totals("plane_strain", {{"type", "polygon"}, {"points", L_shape(x0)}}, h);
    CHECK(t.volume == Approx(A).epsilon(1e-12));
  }
}

TEST_CASE("cut shapes (polygons, nosed rods): volume within the staircase bound at two spacings", "[unit][shape]") {
  CHECK(ogive_volume(2e-3, 2e-3, 2e-3) == Approx(2.0 / 3.0 * M_PI * 8e-9).epsilon(1e-14));  // ψ = ½: a hemisphere
  CHECK(ogive_area(2e-3, 2e-3, 2e-3) == Approx(0.5 * M_PI * 4e-6).epsilon(1e-14));
  for (const CutCase& c : cut_cases())
    for (double h : {2e-4, 1e-4}) {
      const double d0 = h / kNph;
      const Totals t = totals(c.geometry, c.shape, h);
      const double err = t.volume / c.exact - 1.0;
      INFO(c.geometry << " " << c.name << ": d0 = " << d0 << " m, volume error " << err << ", bound "
                      << c.bound_per_m * d0);
      CHECK(std::abs(err) < c.bound_per_m * d0);
      CHECK(t.mass == Approx(kRho0 * t.volume).epsilon(1e-12));
    }
}

// The figures quoted in docs/scene.md: each cut shape's volume error at four spacings
// (hidden: ./build/tests/csph_unit_tests "[shape_sweep]", two seconds).
TEST_CASE("cut shapes: the volume error against the spacing", "[.][shape_sweep]") {
  for (const CutCase& c : cut_cases()) {
    std::ostringstream line;
    line << c.geometry << " " << c.name << ":";
    for (double h : {2e-4, 1e-4, 5e-5, 2.5e-5})
      line << "  d0 " << h / kNph * 1e3 << " mm: " << volume_error(c, h) << " (bound " << c.bound_per_m * h / kNph << ")";
    WARN(line.str());
  }
}

TEST_CASE("rod: no nose (or a flat one) is the cylinder's particles exactly", "[unit][shape]") {
  const json cyl = {{"type", "cylinder"}, {"radius", 1e-3}, {"length", 2e-2}, {"center", {0, -1e-2}}};
  json rod = cyl, flat = cyl;
  rod["type"] = "rod";
  flat["type"] = "rod";
  flat["nose"] = {{"type", "flat"}};
  for (const char* g : {"axisymmetric", "plane_strain"}) {
    const ParticleSet a = build_particles(one_body(g, cyl, 1e-4));
    for (const json& other : {rod, flat}) {
      const ParticleSet b = build_particles(one_body(g, other, 1e-4));
      REQUIRE(a.size() == b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(a.x[i] == b.x[i]);
        REQUIRE(a.m[i] == b.m[i]);
        REQUIRE(a.spacing[i] == b.spacing[i]);
      }
    }
  }
}

TEST_CASE("rod: the nose leads by default (the end the velocity points to, -z at rest)", "[unit][shape]") {
  const json s = {{"type", "rod"}, {"radius", 1e-3}, {"length", 6e-3}, {"nose", {{"type", "conical"}, {"length", 2e-3}}}};
  for (double vz : {-50.0, 0.0, 50.0}) {
    const SceneDesc sc = one_body("axisymmetric", s, 2e-4, vz);
    const std::string end = vz > 0 ? "+z" : "-z";
    CHECK(sc.bodies[0].shape.nose.end == end);
    CHECK(sc.resolved["bodies"][0]["shape"]["nose"]["end"] == end);
    // The pointed end holds only particles near the axis.
    const ParticleSet ps = build_particles(sc);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double from_tip = (vz > 0 ? 3e-3 - ps.x[i][1] : ps.x[i][1] + 3e-3);
      if (from_tip < 2e-3) CHECK(ps.x[i][0] < 1e-3 * from_tip / 2e-3);
    }
  }
}

TEST_CASE("new shapes: overlap refused, a rod in a tube's bore accepted", "[unit][shape]") {
  json j = scene_json("axisymmetric", {{"type", "tube"}, {"inner_radius", 2e-3}, {"outer_radius", 3e-3}, {"length", 1e-2}}, 2e-4);
  j["bodies"].push_back({{"name", "core"}, {"material", "steel"},
                         {"shape", {{"type", "rod"}, {"radius", 1.8e-3}, {"length", 2e-2},
                                    {"nose", {{"type", "ogive"}, {"crh", 2.0}}}}}});
  CHECK(refusal(j) == "");
  j["bodies"][1]["shape"]["radius"] = 2.5e-3;
  CHECK_THAT(refusal(j), Catch::Contains("expected bodies that do not overlap"));
  // A polygon ring around the rod, and one cutting into it.
  json k = scene_json("plane_strain", {{"type", "rod"}, {"radius", 1e-3}, {"length", 4e-3}, {"center", {0, 0}},
                                       {"nose", {{"type", "conical"}, {"length", 2e-3}, {"end", "+z"}}}}, 2e-4);
  k["bodies"].push_back({{"name", "wedge"}, {"material", "steel"},
                         {"shape", {{"type", "polygon"}, {"points", {{-1e-3, 2.2e-3}, {1e-3, 2.2e-3}, {0, 4e-3}}}}}});
  CHECK(refusal(k) == "");  // above the cone's tip (at y = 2 mm)
  k["bodies"][1]["shape"]["points"] = {{-1e-3, 1.5e-3}, {1e-3, 1.5e-3}, {0, 4e-3}};
  CHECK_THAT(refusal(k), Catch::Contains("expected bodies that do not overlap"));
}

TEST_CASE("new shapes: bad input refused with the key named", "[unit][shape]") {
  auto msg = [](const std::string& g, const json& shape) { return refusal(scene_json(g, shape, 2e-4)); };
  const std::string at = "shape-test.json: bodies[0].shape.";
  // A bow tie: edges 0 (0,0)→(2,2) and 2 (2,0)→(0,2) cross.
  CHECK_THAT(msg("plane_strain", {{"type", "polygon"}, {"points", {{0, 0}, {2e-3, 2e-3}, {2e-3, 0}, {0, 2e-3}}}}),
             Catch::StartsWith(at + "points: expected a simple polygon") && Catch::Contains("edges 0 and 2 meet"));
  CHECK_THAT(msg("plane_strain", {{"type", "polygon"}, {"points", {{0, 0}, {2e-3, 0}, {0, 2e-3}, {0, 0}}}}),
             Catch::StartsWith(at + "points: expected a closed polygon's vertices without repeating the first"));
  CHECK_THAT(msg("plane_strain", {{"type", "polygon"}, {"points", {{0, 0}, {1e-3, 1e-3}, {3e-3, 3e-3}}}}),
             Catch::StartsWith(at + "points: expected a polygon of non-zero area"));
  CHECK_THAT(msg("plane_strain", {{"type", "polygon"}, {"points", {{0, 0}, {1e-3, 1e-3}}}}),
             Catch::StartsWith(at + "points: expected an array of 3 to 10000 vertices"));
  CHECK_THAT(msg("plane_strain", {{"type", "polygon"}, {"points", {{0, 0}, {1e-3, "x"}, {0, 1e-3}}}}),
             Catch::StartsWith(at + "points[1]: expected a vertex"));
  CHECK_THAT(msg("axisymmetric", {{"type", "polygon"}, {"points", {{0, 0}, {-1e-3, 1e-3}, {1e-3, 2e-3}}}}),
             Catch::StartsWith(at + "points[1]: expected r >= 0 in axisymmetric geometry"));
  CHECK_THAT(msg("axisymmetric", {{"type", "tube"}, {"inner_radius", 3e-3}, {"outer_radius", 3e-3}, {"length", 1e-2}}),
             Catch::StartsWith(at + "inner_radius: expected an inner radius below outer_radius"));
  CHECK_THAT(msg("axisymmetric", {{"type", "tube"}, {"inner_radius", 1e-3}, {"outer_radius", 3e-3}, {"length", 1e-2},
                                  {"center", {1e-3, 0}}}),
             Catch::StartsWith(at + "center: expected r = 0 for a tube"));
  const json rod = {{"type", "rod"}, {"radius", 2e-3}, {"length", 2e-2}};
  auto nosed = [&](const json& nose) {
    json r = rod;
    r["nose"] = nose;
    return r;
  };
  // crh 3 at a = 2 mm: the ogive is 2·sqrt(11) = 6.633 mm long, not 6 mm.
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "ogive"}, {"crh", 3.0}, {"length", 6e-3}})),
             Catch::StartsWith(at + "nose.length: expected the tangent ogive's length a*sqrt(4*crh - 1) = 0.006633"));
  CHECK(msg("axisymmetric", nosed({{"type", "ogive"}, {"crh", 3.0}, {"length", 6.633e-3}})) == "");
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "ogive"}, {"crh", 0.3}})),
             Catch::StartsWith(at + "nose.crh: expected a number in [0.5, 1000]"));
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "ogive"}, {"crh", 400.0}})),
             Catch::StartsWith(at + "nose.crh: expected a nose no longer than the rod's length"));
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "conical"}})), Catch::StartsWith(at + "nose.length: expected a number"));
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "hemispherical"}, {"length", 2e-3}})),
             Catch::Contains("bodies[0].shape.nose.length: expected a known key"));
  CHECK_THAT(msg("axisymmetric", nosed({{"type", "conical"}, {"length", 1e-3}, {"end", "z"}})),
             Catch::StartsWith(at + "nose.end: expected one of \"+z\", \"-z\""));
}
