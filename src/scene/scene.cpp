// Scene file → SceneDesc, strictly (every key read, every value checked; see docs/scene.md).
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/json_reader.h"
#include "scene/history_columns.h"
#include "scene/shapes.h"

namespace csph {

using nlohmann::json;

namespace {

constexpr double kHuge = 1e300;
// Coulomb μ above this is a slip of the pen (measured dry metal pairs: 0.1–1.5; "sticking"
// needs no more than the sliding bound v_t/(3(1+e)v_n) of the impact).
constexpr double kMaxFriction = 10.0;

MaterialDesc parse_material(const JsonNode& n, const std::string& name) {
  MaterialDesc m;
  m.name = name;
  m.density = n.number("density", std::nullopt, Bounds::range(1e-3, 1e6));
  if (m.density <= 0) n.fail("density", "a positive density in kg/m^3", nullptr);
  m.shear_modulus = n.number("shear_modulus", 0.0, Bounds::range(0.0, 1e15));
  m.youngs_modulus = n.number("youngs_modulus", 0.0, Bounds::range(0.0, 1e15));
  m.specific_heat = n.number("specific_heat", 0.0, Bounds::range(0.0, 1e6));
  m.taylor_quinney = n.number("taylor_quinney", 0.9, Bounds::range(0.0, 1.0));

  const JsonNode eos = n.at("eos");
  m.eos.type = eos.string("type", "mie_gruneisen", {"mie_gruneisen"});
  m.eos.c0 = eos.number("c0", std::nullopt, {1e-3, 1e6, true});
  m.eos.s = eos.number("s", 0.0, Bounds::range(0.0, 10.0));
  m.eos.gamma0 = eos.number("gamma0", 0.0, Bounds::range(0.0, 10.0));

  if (auto st = n.child("strength")) {
    m.strength.type = st->string("type", "elastic", {"elastic", "von_mises_power_law", "johnson_cook", "none"});
    if (m.strength.type == "von_mises_power_law") {
      m.strength.yield_stress = st->number("yield_stress", std::nullopt, Bounds::positive(1e13));
      m.strength.hardening_modulus =
          st->number("hardening_modulus", 0.0, Bounds::nonnegative(1e13));
      m.strength.hardening_exponent =
          st->number("hardening_exponent", 1.0, Bounds::range(0.0, 10.0));
    } else if (m.strength.type == "johnson_cook") {
      // Ranges span every published metal (JC 1983's A 90 MPa–1.5 GPa, n 0.1–1, C ≤ 0.1, m ≤ 2)
      // with room to spare; a value outside is a unit slip (MPa for Pa, °C for K).
      StrengthDesc& j = m.strength;
      j.jc_A = st->number("A", std::nullopt, Bounds::range(1e5, 1e11));
      j.jc_B = st->number("B", 0.0, Bounds::range(0.0, 1e11));
      j.jc_n = st->number("n", 1.0, {0.0, 2.0, true});
      j.jc_C = st->number("C", 0.0, Bounds::range(0.0, 1.0));
      j.jc_m = st->number("m", 1.0, {0.0, 10.0, true});
      j.reference_strain_rate = st->number("reference_strain_rate", 1.0, Bounds::range(1e-12, 1e12));
      j.room_temperature = st->number("room_temperature", 293.0, Bounds::range(1.0, 5000.0));
      j.melt_temperature = st->number("melt_temperature", std::nullopt, Bounds::range(1.0, 1e4));
      if (!(j.melt_temperature > j.room_temperature))
        st->fail("melt_temperature", "a melting temperature above room_temperature (K)", nullptr);
      j.rate_measure = st->string("rate_measure", "total", {"total", "plastic"});
      j.rate_form = st->string("rate_form", "log", {"log", "power"});
      if (!(m.specific_heat > 0.0))
        n.fail("specific_heat", "a positive specific heat c_p in J/(kg K) for a Johnson–Cook material "
                                "(its temperature rises with plastic work)", nullptr);
    }
  }
  if (m.strength.type != "none" && m.shear_modulus <= 0.0)
    n.fail("shear_modulus", "a positive shear modulus for a material with strength \"" +
                                m.strength.type + "\"",
           nullptr);

  if (auto fr = n.child("fracture")) {
    FractureDesc& f = m.fracture;
    f.type = fr->string("type", "none", {"none", "pmin", "johnson_cook"});
    if (f.type == "pmin") f.pmin = fr->number("pmin", std::nullopt, Bounds::range(-1e13, 0.0));
    if (f.type == "johnson_cook") {
      // Published sets span D1 −0.1…0.8, D2 0…7, D3 −6…0 (4340, Weldox, OFHC copper, 2024-T351):
      // the ranges catch a sign or unit slip with room to spare.
      f.D1 = fr->number("D1", std::nullopt, Bounds::range(-10.0, 10.0));
      f.D2 = fr->number("D2", std::nullopt, Bounds::range(-100.0, 100.0));
      f.D3 = fr->number("D3", std::nullopt, Bounds::range(-100.0, 100.0));
      f.D4 = fr->number("D4", 0.0, Bounds::range(-1.0, 1.0));
      f.D5 = fr->number("D5", 0.0, Bounds::range(-10.0, 100.0));
      const bool jc = m.strength.type == "johnson_cook";
      f.reference_strain_rate = fr->number("reference_strain_rate", jc ? m.strength.reference_strain_rate : 1.0,
                                           Bounds::range(1e-12, 1e12));
      f.rate_form = fr->string("rate_form", jc ? m.strength.rate_form : "log", {"log", "power"});
      f.min_failure_strain = fr->number("min_failure_strain", 0.0, Bounds::range(0.0, 100.0));
      f.critical_damage = fr->number("critical_damage", 0.0, Bounds::range(0.0, 0.99));
      if (fr->has("max_triaxiality")) f.max_triaxiality = fr->number("max_triaxiality", std::nullopt, Bounds::range(0.0, 100.0));
      if (fr->has("nonlocal_radius") && !fr->is_null("nonlocal_radius"))
        f.nonlocal_radius = fr->number("nonlocal_radius", std::nullopt, Bounds::range(1e-9, 10.0));
      if (f.D5 != 0.0 && !jc)
        fr->fail("D5", "0 unless the material's strength is \"johnson_cook\" (T* needs its temperature, "
                       "room and melting temperatures)", nullptr);
      if (m.strength.type != "von_mises_power_law" && m.strength.type != "johnson_cook")
        fr->fail("type", "a plastic strength (\"von_mises_power_law\" or \"johnson_cook\") for Johnson–Cook "
                         "damage, which grows with the plastic strain", nullptr);
      if (fr->has("pmin")) f.pmin = fr->number("pmin", std::nullopt, Bounds::range(-1e13, 0.0));
    }
    if (f.type != "none") {
      f.failed_keeps_deviatoric = fr->boolean("failed_keeps_deviatoric", false);
      f.failed_keeps_tension = fr->boolean("failed_keeps_tension", false);
      f.debris_min_density = fr->number("debris_min_density", 0.0, Bounds::range(0.0, 0.99));
    }
  }
  return m;
}

// A rod's nose: its length from the key (conical) or from the radius (ogive, hemispherical).
NoseDesc parse_nose(const JsonNode& n, double a, double rod_length, const std::string& default_end) {
  NoseDesc nose;
  nose.type = n.string("type", std::nullopt, {"flat", "conical", "ogive", "hemispherical"});
  if (nose.type == "flat") return nose;  // a plain cylinder: no other key
  nose.end = n.string("end", default_end, {"+z", "-z"});
  if (nose.type == "conical") {
    nose.length = n.number("length", std::nullopt, Bounds::positive(1e3));
  } else if (nose.type == "hemispherical") {
    nose.length = a;
  } else {
    // ψ = 1/2 is the hemisphere; above a few hundred calibres the ogive is a needle.
    nose.crh = n.number("crh", std::nullopt, Bounds::range(0.5, 1e3));
    nose.length = ogive_length(a, nose.crh);
    if (n.has("length")) {
      // Optional, for the reader of the file; the geometry is ψ's. 0.1 %: four significant digits.
      const double given = n.number("length", std::nullopt, Bounds::positive(1e3));
      if (std::abs(given - nose.length) > 1e-3 * nose.length)
        n.fail("length", "the tangent ogive's length a*sqrt(4*crh - 1) = " + std::to_string(nose.length) +
                             " m (within 0.1 %) for radius " + std::to_string(a) + " m and crh " +
                             std::to_string(nose.crh) + ", or no length",
               nullptr);
    }
  }
  if (nose.length > rod_length)
    n.fail(nose.type == "ogive" ? "crh" : nose.type == "conical" ? "length" : "type",
           "a nose no longer than the rod's length " + std::to_string(rod_length) + " m (the nose is " +
               std::to_string(nose.length) + " m long)",
           nullptr);
  return nose;
}

// A polygon's vertices: at least 3, the last not repeating the first, a simple outline of
// non-zero area.
std::vector<Vec2> parse_points(const JsonNode& n) {
  const JsonNode pts = n.at("points", "an array");
  const nlohmann::json& a = pts.raw();
  // At most 10,000: the simplicity test compares every pair of edges.
  const char* what = "an array of 3 to 10000 vertices [r, z] (plane strain [x, y]) in m";
  if (a.size() < 3 || a.size() > 10000) n.fail("points", what, &a);
  std::vector<Vec2> p;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto& v = a[k];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      n.fail("points[" + std::to_string(k) + "]", "a vertex [r, z] (plane strain [x, y]) of two numbers", &v);
    p.emplace_back(v[0].get<double>(), v[1].get<double>());
    if (!std::isfinite(p.back()[0]) || !std::isfinite(p.back()[1]) || p.back().cwiseAbs().maxCoeff() > 1e3)
      n.fail("points[" + std::to_string(k) + "]", "two finite numbers in [-1000, 1000] m", &v);
  }
  if (p.front() == p.back())
    n.fail("points", "a closed polygon's vertices without repeating the first at the end (it is joined to "
                     "the first by itself)", &a);
  // Collinear vertices first (their edges also fold back on each other, a less telling message).
  std::size_t far = 0;
  for (std::size_t k = 1; k < p.size(); ++k)
    if ((p[k] - p[0]).norm() > (p[far] - p[0]).norm()) far = k;
  const Vec2 u = p[far] - p[0];
  double off_line = 0.0;
  for (const auto& v : p) off_line = std::max(off_line, std::abs(u[0] * (v - p[0])[1] - u[1] * (v - p[0])[0]));
  if (!(off_line > 1e-12 * u.squaredNorm()))
    n.fail("points", "a polygon of non-zero area (its vertices are collinear)", &a);
  const auto [i, j] = polygon_crossing(p);
  if (i >= 0)
    n.fail("points", "a simple polygon, no edge crossing or touching another and no vertex repeated (here edges " +
                         std::to_string(i) + " and " + std::to_string(j) + " meet; edge k joins vertex k to k + 1)",
           &a);
  return p;  // simple and not collinear: its area is not zero
}

ShapeDesc parse_shape(const JsonNode& n, const std::string& default_nose_end) {
  ShapeDesc s;
  std::string type = n.string("type", std::nullopt,
                              {"cylinder", "rod", "sphere", "plate", "disc", "box", "tube", "polygon"});
  if (type == "rod") type = "cylinder";
  if (type == "disc") type = "plate";
  s.type = type;
  const Bounds len = Bounds::positive(1e3);
  if (type == "cylinder") {
    s.radius = n.number("radius", std::nullopt, len);
    s.length = n.number("length", std::nullopt, len);
    s.center = n.vec2("center", Vec2(0, 0), Bounds::range(-1e3, 1e3));
    if (auto nose = n.child("nose")) s.nose = parse_nose(*nose, s.radius, s.length, default_nose_end);
  } else if (type == "sphere") {
    s.radius = n.number("radius", std::nullopt, len);
    s.center = n.vec2("center", Vec2(0, 0), Bounds::range(-1e3, 1e3));
    s.layout = n.string("layout", "polar", {"polar", "lattice"});
  } else if (type == "plate") {
    s.radius = n.number("radius", std::nullopt, len);
    s.thickness = n.number("thickness", std::nullopt, len);
    s.center = n.vec2("center", Vec2(0, 0), Bounds::range(-1e3, 1e3));
  } else if (type == "tube") {
    s.inner_radius = n.number("inner_radius", std::nullopt, len);
    s.outer_radius = n.number("outer_radius", std::nullopt, len);
    if (!(s.outer_radius > s.inner_radius))
      n.fail("inner_radius", "an inner radius below outer_radius " + std::to_string(s.outer_radius) + " m", nullptr);
    s.length = n.number("length", std::nullopt, len);
    s.center = n.vec2("center", Vec2(0, 0), Bounds::range(-1e3, 1e3));
  } else if (type == "polygon") {
    s.points = parse_points(n);
  } else {
    s.min = n.vec2("min", std::nullopt, Bounds::range(-1e3, 1e3));
    s.max = n.vec2("max", std::nullopt, Bounds::range(-1e3, 1e3));
    if (!(s.max[0] > s.min[0]) || !(s.max[1] > s.min[1]))
      n.fail("max", "a corner above and right of \"min\" (max > min in both coordinates)", nullptr);
  }
  return s;
}

// The history.csv columns a check may name: any a run of this scene can write
// (scene/history_columns.h, the list the run driver writes its header from).
bool is_history_column(const std::string& c, const SceneDesc& sc) {
  const std::vector<std::string> all = history_columns(sc, HistoryModules::all());
  return std::find(all.begin(), all.end(), c) != all.end();
}

CheckDesc parse_check(const JsonNode& n, const SceneDesc& sc) {
  CheckDesc c;
  c.name = n.string("name", std::nullopt);
  const bool taken = std::any_of(sc.checks.begin(), sc.checks.end(), [&](const CheckDesc& o) { return o.name == c.name; });
  if (c.name.empty() || c.name.find_first_of(" ,\"") != std::string::npos || taken)
    n.fail("name", "a name no other check has, without spaces, commas or quotes (it names study.csv columns)", nullptr);
  c.metric = n.string("metric", std::nullopt,
                      {"contact_duration_s", "mean_contact_force_N", "final_mean_velocity_mps", "history_mean",
                       "first_crossing_s", "final_value", "history_max", "residual_velocity_mps", "perforated"});
  if (n.has("reference")) {
    c.reference = n.number("reference", std::nullopt, Bounds::range(-1e300, 1e300));
    if (*c.reference == 0.0) n.fail("reference", "a non-zero reference (errors are relative to it)", nullptr);
  }
  c.source = n.string("source", std::nullopt);
  if (c.source.empty()) n.fail("source", "where the reference value comes from (a formula, a table, a paper)", nullptr);
  if (n.has("tolerance")) {
    if (!c.reference) n.fail("tolerance", "a reference for the tolerance to be relative to (or no tolerance)", nullptr);
    c.tolerance = n.number("tolerance", std::nullopt, Bounds::positive(1e3));
  }
  const auto find_body = [&](const std::string& name) {
    return std::find_if(sc.bodies.begin(), sc.bodies.end(), [&](const BodyDesc& b) { return b.name == name; });
  };
  if (c.metric == "final_mean_velocity_mps" || c.metric == "residual_velocity_mps" || c.metric == "perforated") {
    c.body = n.string("body", std::nullopt);
    const auto b = find_body(c.body);
    if (b == sc.bodies.end()) n.fail("body", "the name of a body", nullptr);
    if (c.metric != "final_mean_velocity_mps" && !(b->velocity.norm() > 0.0))
      n.fail("body", "a projectile: a body with a non-zero initial velocity (its flight direction)", nullptr);
  }
  if (c.metric == "perforated" || (c.metric == "residual_velocity_mps" && n.has("target"))) {
    c.target = n.string("target", std::nullopt);
    if (find_body(c.target) == sc.bodies.end() || c.target == c.body)
      n.fail("target", "the name of another body (the target)", nullptr);
  }
  if (c.metric == "history_mean" || c.metric == "first_crossing_s" || c.metric == "final_value" ||
      c.metric == "history_max") {
    c.column = n.string("column", std::nullopt);
    if (!is_history_column(c.column, sc))
      n.fail("column", "a history.csv column of this scene (e.g. probe.<probe>.stress_zz_Pa, <body>.mean_vz_mps)",
             nullptr);
  }
  if (c.metric == "history_mean") {
    c.window_s = n.vec2("window_s", std::nullopt, Bounds::range(0.0, 1e3));
    if (!(c.window_s[1] > c.window_s[0])) n.fail("window_s", "[t0, t1] with t1 > t0", nullptr);
  }
  if (c.metric == "history_max" && n.has("window_s")) {  // optional: the whole run without it
    c.window_s = n.vec2("window_s", std::nullopt, Bounds::range(0.0, 1e3));
    if (!(c.window_s[1] > c.window_s[0])) n.fail("window_s", "[t0, t1] with t1 > t0", nullptr);
  }
  if (c.metric == "first_crossing_s") c.level = n.number("level", std::nullopt, Bounds::range(-1e300, 1e300));
  return c;
}

}  // namespace

// Numerical presets (docs/scene.md, "Presets"; docs/accuracy.md, the validation matrix): every
// numerical option at once — kernel, cut-off, gradient and axis corrections, viscosity and its
// switches, contact formulation, CFL — and none of the physics (materials, bodies, contact
// method, friction). A key the scene gives wins over its preset's.
const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names{"paper", "accurate", "robust", "fast"};
  return names;
}

json preset_options(const std::string& preset, bool axisymmetric) {
  // Seo, Min & Lee (2008): the ring kernel cut at 2h (plane strain: the cubic spline), plain sums.
  const json paper_kernel = {{"type", axisymmetric ? "gaussian_ring" : "cubic_spline"}, {"cutoff", 2.0},
                             {"gradient_correction", "none"}, {"axis_correction", "none"}};
  // α = β = 1; `failed_shear` "balsara": no viscous shear in failed material.
  auto viscosity = [](const char* failed_shear) {
    return json{{"alpha", 1.0}, {"beta", 1.0}, {"shear_correction", "none"}, {"failed_shear_correction", failed_shear}};
  };
  auto options = [](json kernel, json viscosity, const char* formulation, double cfl) {
    return json{{"kernel", std::move(kernel)}, {"viscosity", std::move(viscosity)},
                {"contact", {{"formulation", formulation}}}, {"time", {{"cfl", cfl}}}};
  };
  if (preset == "paper")  // the paper's method: its kernel, α = β = 1 everywhere, its penalty
    return options(paper_kernel, viscosity("none"), "paper", 0.3);
  if (preset == "accurate")  // Wendland C2 with the normalized gradient (area-weighted in
                             // axisymmetry), no viscous shear in failed material, the signed gap
    return options({{"type", "wendland_c2"}, {"gradient_correction", "normalized"}, {"axis_correction", "none"}},
                   viscosity("balsara"), "signed_gap", 0.3);
  if (preset == "robust")  // the perforation scenes' numerics: the paper's kernel with the
                           // normalized gradient, no viscous shear in failed material, the contact
                           // that cannot make energy (the ring kernel at 3h with the axis
                           // correction was tried first: 5 of the matrix's 8 cases went unstable)
    return options({{"type", axisymmetric ? "gaussian_ring" : "cubic_spline"}, {"cutoff", 2.0},
                    {"gradient_correction", "normalized"}, {"axis_correction", "none"}},
                   viscosity("balsara"), "colour_potential", 0.3);
  // "fast": the paper's kernel and sums with the signed gap at twice the paper's CFL factor (the
  // ring kernel's rods are stable to 1.6, docs/stability.md; the area-weighted cubic spline with
  // plain sums ran Hertz unstable next to the axis at 0.45 and the rods at 0.6)
  return options(paper_kernel, viscosity("balsara"), "signed_gap", 0.6);
}

namespace {

// The scene with its preset's options filled in where it gives none. time.cfl only without a
// fixed time.dt_s; the kernel's cut-off only for the ring kernel.
json with_preset(const json& doc, const std::string& file) {
  if (!doc.is_object()) return doc;
  std::string preset = kDefaultPreset;
  if (doc.contains("preset")) {
    const json& p = doc["preset"];
    const auto& names = preset_names();
    if (!p.is_string() || std::find(names.begin(), names.end(), p.get<std::string>()) == names.end())
      throw SceneError(file + ": preset: expected one of \"paper\", \"accurate\", \"robust\", \"fast\", got " + p.dump());
    preset = p.get<std::string>();
  }
  const bool axi = !doc.contains("geometry") || doc["geometry"] == "axisymmetric";
  json out = doc;
  out["preset"] = preset;
  const json opts = preset_options(preset, axi);
  for (const auto& [block, keys] : opts.items()) {
    if (out.contains(block) && !out[block].is_object()) continue;  // the reader refuses it
    if (block == "time" && !out.contains(block)) continue;          // required: the reader names it
    json& dst = out[block];
    if (dst.is_null()) dst = json::object();
    // The kernel the scene will run: its own type, else the preset's.
    const json ring = "gaussian_ring";
    const bool ring_kernel = block == "kernel" && (dst.contains("type") ? dst["type"] == ring : keys.value("type", json()) == ring);
    for (const auto& [key, value] : keys.items()) {
      if (dst.contains(key)) continue;
      if (block == "time" && key == "cfl" && dst.contains("dt_s") && !dst["dt_s"].is_null()) continue;
      // The cut-off and the axis correction are the ring kernel's: not on a compact kernel.
      if (block == "kernel" && (key == "cutoff" || key == "axis_correction") && !ring_kernel) continue;
      // The colour potential has no friction: a scene with friction keeps the signed gap.
      if (block == "contact" && key == "formulation" && value == "colour_potential" && dst.contains("friction") &&
          dst["friction"].is_number() && dst["friction"].get<double>() > 0.0) {
        dst[key] = "signed_gap";
        continue;
      }
      dst[key] = value;
    }
  }
  return out;
}

}  // namespace

SceneDesc parse_scene(const json& doc_in, const std::string& file) {
  const json doc = with_preset(doc_in, file);
  JsonReader reader(doc, file);
  JsonNode root = reader.root();
  SceneDesc sc;
  sc.file = file;
  sc.preset = root.string("preset", kDefaultPreset);
  sc.name = root.string("name", std::filesystem::path(file).stem().string());
  sc.description = root.string("description", "");
  const std::string geo = root.string("geometry", "axisymmetric", {"axisymmetric", "plane_strain"});
  sc.geometry = geo == "axisymmetric" ? Geometry::axisymmetric : Geometry::plane_strain;

  const JsonNode res = root.at("resolution");
  sc.h = res.number("h", std::nullopt, Bounds::positive(1.0));
  sc.nph = res.number("nph", 1.5, Bounds::range(0.5, 4.0));
  sc.mass = res.string("mass", "volume", {"volume", "eq13"});

  {
    const auto kn = root.child("kernel");
    const std::string def = sc.geometry == Geometry::axisymmetric ? "gaussian_ring" : "cubic_spline";
    // Axisymmetric: the ring kernel, or a compact kernel with the area-weighted formulation.
    sc.kernel = kn ? kn->string("type", def, {"gaussian_ring", "cubic_spline", "wendland_c2"}) : def;
    if (sc.geometry == Geometry::plane_strain && sc.kernel == "gaussian_ring")
      throw SceneError(file + ": kernel.type: expected \"cubic_spline\" or \"wendland_c2\" for plane_strain "
                       "geometry, got \"gaussian_ring\" (the ring kernel is axisymmetric)");
    sc.kernel_cutoff = kn ? kn->number("cutoff", 2.0, Bounds::range(1.5, 5.0)) : 2.0;
    sc.gradient_correction =
        kn ? kn->string("gradient_correction", "none", {"none", "normalized"}) : "none";
    sc.axis_correction = kn ? kn->string("axis_correction", "none", {"none", "uniform_stress"}) : "none";
  }

  const JsonNode time = root.at("time");
  sc.end_s = time.number("end_s", std::nullopt, Bounds::positive(1e3));
  if (time.has("dt_s") && !time.is_null("dt_s")) {
    sc.dt_s = time.number("dt_s", std::nullopt, Bounds::positive(1.0));
    if (time.has("cfl"))
      time.fail("cfl", "either time.dt_s (fixed step) or time.cfl, not both", nullptr);
  } else {
    sc.cfl = time.number("cfl", 0.3, Bounds::positive(10.0));
    if (sc.cfl > kMaxCfl) {  // above the measured stability limit (scene.h, kMaxCfl)
      std::ostringstream limit;
      limit << kMaxCfl;
      time.fail("cfl", "at most " + limit.str() + ", the measured stability limit of the CFL factor (bisected "
                "on configs/rod_impact.json at h = 0.2 mm: docs/stability.md, \"Time step: the CFL limit\")", nullptr);
    }
  }
  sc.max_steps = time.integer("max_steps", 0, 0, 1L << 40);

  if (auto vis = root.child("viscosity")) {
    sc.visc_alpha = vis->number("alpha", 1.0, Bounds::range(0.0, 100.0));
    sc.visc_beta = vis->number("beta", 1.0, Bounds::range(0.0, 100.0));
    sc.visc_shear_correction = vis->string("shear_correction", "none", {"none", "balsara"});
    sc.visc_failed_shear_correction = vis->string("failed_shear_correction", "balsara", {"none", "balsara"});
  }
  if (auto as = root.child("artificial_stress")) {
    sc.art_epsilon = as->number("epsilon", 0.3, Bounds::range(0.0, 2.0));
    sc.art_exponent = as->number("exponent", 4.0, Bounds::range(1.0, 12.0));
    if (sc.art_epsilon > 0.0 && sc.geometry == Geometry::axisymmetric && sc.kernel != "gaussian_ring")
      throw SceneError(file + ": artificial_stress: available with the ring kernel (kernel.type \"gaussian_ring\") "
                       "and in plane strain, not with the area-weighted formulation (kernel.type \"" + sc.kernel +
                       "\" in axisymmetry)");
  }
  sc.threads = int(root.integer("threads", 0, 0, 1024));

  if (auto c = root.child("contact")) {
    sc.contact.method = c->string("method", "csph", {"csph", "rsph", "none"});
    sc.contact.formulation = c->string("formulation", "signed_gap", {"signed_gap", "paper", "colour_potential"});
    const bool paper = sc.contact.formulation == "paper";
    sc.contact.boundary_search = c->string("boundary_search", "near", {"near", "all"});
    // s_b: the paper's 0.88; the signed gap's 0.99 — near another body every particle whose
    // colour sum is short of a full support acts (docs/stability.md: at 0.88 the face particles
    // of a shocked, disordered face lose the flag and the other body flows in past them).
    sc.contact.boundary_threshold = c->number("boundary_threshold", paper ? 0.88 : 0.99,
                                              Bounds::range(0.1, 0.999));
    sc.contact.critical_angle_deg = c->number("critical_angle_deg", 70.0, Bounds::range(0.0, 180.0));
    sc.contact.stiffness_coefficient =
        c->string("stiffness_coefficient", paper ? "youngs" : "p_wave",
                  {"youngs", "p_wave", "none"});
    sc.contact.colour_volume =
        c->string("colour_volume", paper ? "spacing_squared" : "smaller",
                  {"spacing_squared", "mass_density", "smaller"});
    sc.contact.penalty_scale = c->number("penalty_scale", 1.0, Bounds::range(0.0, 1e3));
    sc.contact.damping = c->string("damping", "paper", {"paper", "approach_only"});
    sc.contact.friction = c->number("friction", 0.0, Bounds::range(0.0, kMaxFriction));
    if (sc.contact.friction > 0.0 && sc.contact.formulation == "colour_potential")
      throw SceneError(file + ": contact.friction: expected 0 with contact.formulation \"colour_potential\" "
                       "(its body-body force has no tangential term yet), got " + std::to_string(sc.contact.friction));
    // A failed particle near another body: "boundary" flagged whatever its colour sum; "colour"
    // as any particle, by its colour sum (docs/perforation.md, "Debris in the contact").
    sc.contact.debris = c->string("debris", "boundary", {"boundary", "colour"});
  } else {
    sc.contact.method = "csph";
  }

  // materials: an object of name → material
  const JsonNode mats = root.at("materials");
  if (mats.size() == 0) mats.fail("", "at least one material", &mats.raw());
  for (const auto& name : mats.keys()) sc.materials.push_back(parse_material(mats.at(name), name));

  const JsonNode bodies = root.at("bodies", "an array");
  if (bodies.size() == 0) throw SceneError(file + ": bodies: expected at least one body, got an empty array");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const JsonNode b = bodies[k];
    BodyDesc bd;
    bd.name = b.string("name", std::nullopt);
    if (bd.name.empty() || bd.name.find_first_of(" ,.\"") != std::string::npos)
      b.fail("name", "a non-empty name without spaces, commas, dots or quotes", nullptr);
    for (const auto& other : sc.bodies)
      if (other.name == bd.name) b.fail("name", "a name no other body has", nullptr);
    bd.material = b.string("material", std::nullopt);
    for (std::size_t m = 0; m < sc.materials.size(); ++m)
      if (sc.materials[m].name == bd.material) bd.material_index = int(m);
    if (bd.material_index < 0) b.fail("material", "the name of a material in \"materials\"", nullptr);
    bd.velocity = b.vec2("velocity", Vec2(0, 0), Bounds::range(-1e5, 1e5));
    // A nose leads: by default on the end the body moves towards (-z when it is at rest).
    bd.shape = parse_shape(b.at("shape"), bd.velocity[1] > 0.0 ? "+z" : "-z");
    if (auto bcs = b.child("boundary_conditions")) {
      if (!bcs->is_array()) b.fail("boundary_conditions", "an array", nullptr);
      for (std::size_t q = 0; q < bcs->size(); ++q) {
        const JsonNode bc = (*bcs)[q];
        BoundaryDesc d;
        d.type = bc.string("type", std::nullopt, {"clamped_rim", "prescribed_velocity"});
        if (d.type == "clamped_rim") d.width = bc.number("width", std::nullopt, Bounds::positive(1e3));
        if (d.type == "prescribed_velocity") {
          const JsonNode reg = bc.at("region", "an array");
          const auto& a = reg.raw();
          if (a.size() != 4 || !std::all_of(a.begin(), a.end(), [](const json& v) { return v.is_number(); }))
            bc.fail("region", "[rmin, rmax, zmin, zmax] in m (x, y in plane strain)", &a);
          d.region = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>(), a[3].get<double>()};
          if (!(d.region[1] > d.region[0] && d.region[3] > d.region[2]))
            bc.fail("region", "rmax > rmin and zmax > zmin", &a);
          d.velocity = bc.vec2("velocity", std::nullopt, Bounds::range(-1e5, 1e5));
        }
        bd.boundaries.push_back(d);
      }
    }
    sc.bodies.push_back(bd);
  }
  if (sc.geometry == Geometry::axisymmetric) {
    for (std::size_t k = 0; k < sc.bodies.size(); ++k) {
      const auto& s = sc.bodies[k].shape;
      const std::string where = file + ": bodies[" + std::to_string(k) + "].shape";
      if (s.type != "box" && s.center[0] != 0.0)
        throw SceneError(where + ".center: expected r = 0 for a " + s.type +
                         " in axisymmetric geometry (it is centred on the axis), got r = " +
                         std::to_string(s.center[0]));
      if (s.type == "box" && s.min[0] < 0.0)
        throw SceneError(where + ".min: expected r >= 0 in axisymmetric geometry, got r = " +
                         std::to_string(s.min[0]));
      for (std::size_t q = 0; q < s.points.size(); ++q)
        if (s.points[q][0] < 0.0)
          throw SceneError(where + ".points[" + std::to_string(q) +
                           "]: expected r >= 0 in axisymmetric geometry (the polygon is a meridian section), got r = " +
                           std::to_string(s.points[q][0]));
    }
  }

  if (auto probes = root.child("probes")) {
    if (!probes->is_array()) root.fail("probes", "an array", nullptr);
    for (std::size_t k = 0; k < probes->size(); ++k) {
      const JsonNode p = (*probes)[k];
      ProbeDesc pd;
      pd.name = p.string("name", std::nullopt);
      if (pd.name.empty() || pd.name.find_first_of(" ,.\"") != std::string::npos)
        p.fail("name", "a non-empty name without spaces, commas, dots or quotes", nullptr);
      pd.position = p.vec2("position", std::nullopt, Bounds::range(-1e3, 1e3));
      if (p.has("body")) {
        const std::string bn = p.string("body", std::nullopt);
        for (std::size_t b = 0; b < sc.bodies.size(); ++b)
          if (sc.bodies[b].name == bn) pd.body = int(b);
        if (pd.body < 0) p.fail("body", "the name of a body", nullptr);
      }
      sc.probes.push_back(pd);
    }
  }

  if (auto walls = root.child("walls")) {
    if (!walls->is_array()) root.fail("walls", "an array", nullptr);
    for (std::size_t k = 0; k < walls->size(); ++k) {
      const JsonNode w = (*walls)[k];
      WallDesc wd;
      wd.name = w.string("name", "wall" + std::to_string(k));
      wd.point = w.vec2("point", std::nullopt, Bounds::range(-1e3, 1e3));
      wd.normal = w.vec2("normal", std::nullopt, Bounds::range(-1e3, 1e3));
      if (!(wd.normal.norm() > 0)) w.fail("normal", "a non-zero vector", nullptr);
      wd.normal.normalize();
      wd.method = w.string("method", "mirror", {"mirror", "projection"});
      if (sc.geometry == Geometry::axisymmetric && std::abs(wd.normal[0]) > 1e-12)
        w.fail("normal", "an axial normal [0, ±1] in axisymmetric geometry (a wall is a plane z = const)", nullptr);
      wd.friction = w.number("friction", sc.contact.friction, Bounds::range(0.0, kMaxFriction));
      if (wd.method == "mirror" && wd.friction > 0.0) {
        const json inherited = sc.contact.friction;  // shown as the value refused when not given here
        w.fail("friction",
               std::string("0 for a \"mirror\" wall (friction needs method \"projection\": the mirror wall's "
                           "normal force is spread through the ghosts' kernel sums and not separable per particle)") +
                   (w.has("friction") ? "" : "; the wall inherits contact.friction, set this wall's \"friction\": 0 "
                                             "to keep it frictionless"),
               w.has("friction") ? nullptr : &inherited);
      }
      sc.walls.push_back(wd);
    }
  }

  if (auto checks = root.child("checks")) {
    if (!checks->is_array()) root.fail("checks", "an array", nullptr);
    for (std::size_t k = 0; k < checks->size(); ++k) sc.checks.push_back(parse_check((*checks)[k], sc));
  }
  if (time.has("end_after_perforation_s") && !time.is_null("end_after_perforation_s")) {  // null: to end_s
    sc.end_after_perforation_s = time.number("end_after_perforation_s", std::nullopt, Bounds::range(0.0, 1e3));
    const bool pairs = std::any_of(sc.checks.begin(), sc.checks.end(), [](const CheckDesc& c) { return !c.target.empty(); });
    if (!pairs)
      time.fail("end_after_perforation_s",
                "a scene whose checks name a projectile and its target (metric \"perforated\" or "
                "\"residual_velocity_mps\" with \"target\"): the run ends once they have perforated",
                nullptr);
  }

  const JsonNode out = root.at("output");
  sc.output.history_interval_s =
      out.number("history_interval_s", sc.end_s / 1000.0, Bounds::positive(kHuge));
  sc.output.frame_interval_s = out.number("frame_interval_s", sc.end_s / 20.0, Bounds::positive(kHuge));
  sc.output.fields = out.strings("fields", std::vector<std::string>{});
  for (const auto& f : sc.output.fields) {
    static const std::vector<std::string> known{
        "velocity", "pressure", "stress", "density", "internal_energy", "smoothing_length", "mass",
        "sound_speed", "von_mises_stress", "plastic_strain", "failed", "boundary", "colour", "normal",
        "contact_force", "penetration", "overlap", "temperature", "damage"};
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      throw SceneError(file + ": output.fields: expected field names among " + names + ", got \"" + f + "\"");
    }
  }
  sc.output.checkpoint_every_steps = out.integer("checkpoint_every_steps", 0, 0, 1L << 40);
  if (auto r = out.child("render")) {
    RenderRequest& rq = sc.output.render;
    rq.enabled = r->boolean("enabled", true);
    rq.fields = r->strings("fields", rq.fields);
    rq.width = int(r->integer("width", 1280, 16, 8192));
    rq.height = int(r->integer("height", 720, 16, 8192));
    rq.mirror_axis = r->boolean("mirror_axis", true);
    if (auto ranges = r->child("ranges")) {
      for (const auto& f : ranges->keys()) {
        const Vec2 mm = ranges->vec2(f, std::nullopt);
        if (!(mm[1] > mm[0])) ranges->fail(f, "[min, max] with max > min", nullptr);
        rq.ranges[f] = {mm[0], mm[1]};
      }
    }
    if (r->has("region")) {
      const JsonNode reg = r->at("region", "an array");
      if (reg.size() != 4) r->fail("region", "[xmin, xmax, ymin, ymax] in m", &reg.raw());
      const auto& a = reg.raw();
      for (const auto& v : a)
        if (!v.is_number()) r->fail("region", "[xmin, xmax, ymin, ymax] in m", &a);
      rq.region = std::array<double, 4>{a[0].get<double>(), a[1].get<double>(), a[2].get<double>(),
                                        a[3].get<double>()};
      if (!((*rq.region)[1] > (*rq.region)[0] && (*rq.region)[3] > (*rq.region)[2]))
        r->fail("region", "xmax > xmin and ymax > ymin", &a);
    }
  }

  reader.check_all_read();
  sc.resolved = reader.resolved();
  sc.input_warnings = input_warnings(sc);
  return sc;
}

// Johnson–Cook damage whose failure strain can go negative where the scene can take it: the
// stress term D1 + D2 exp(D3 σ*) crosses zero at σ* = ln(−D1/D2)/D3 (when −D1/D2 > 0), and the
// log rate term 1 + D4 ln ε̇* at ε̇* = exp(−1/D4) (D4 < 0). Past either the law has no failure
// strain: ε_f is floored (min_failure_strain, else 1e-12) and the particle fails at its first
// plastic step, which is the law's range ending, not the material failing. Triaxiality reaches
// any value under hydrostatic tension (a reflected wave, a clamped rim), so only a
// max_triaxiality below the crossing keeps the law inside its range.
std::vector<std::string> input_warnings(const SceneDesc& sc) {
  std::vector<std::string> out;
  for (const auto& m : sc.materials) {
    const FractureDesc& f = m.fracture;
    if (f.type != "johnson_cook") continue;
    const std::string where = sc.file + ": materials." + m.name + ".fracture";
    if ((f.D2 == 0.0 || f.D3 == 0.0) && f.D1 + f.D2 <= 0.0) {
      out.push_back(where + ": the Johnson-Cook failure strain D1 + D2 exp(D3 sigma*) = " +
                    std::to_string(f.D1 + f.D2) + " is not positive at any triaxiality: every particle fails at "
                    "its first plastic step. Check D1 and D2.");
    } else if (f.D2 != 0.0 && f.D3 != 0.0 && -f.D1 / f.D2 > 0.0) {
      const double cross = std::log(-f.D1 / f.D2) / f.D3;
      // Sign of the stress term just above the crossing (σ* > cross): D2 D3 exp(...) decides.
      const bool negative_above = f.D2 * f.D3 < 0.0;
      // Below the crossing: any σ* is reached under enough pressure; above it: unless capped.
      const bool reached = !negative_above || !f.max_triaxiality || *f.max_triaxiality > cross;
      if (reached) {
        char fix[160];
        if (negative_above)
          std::snprintf(fix, sizeof fix, "Set max_triaxiality below %.3g (the fit's tested range) or min_failure_strain.", cross);
        else
          std::snprintf(fix, sizeof fix, "Set min_failure_strain.");
        char w[700];
        std::snprintf(w, sizeof w,
                      "%s: the Johnson-Cook failure strain D1 + D2 exp(D3 sigma*) = %.3g + %.3g exp(%.3g sigma*) "
                      "is negative %s a triaxiality sigma* = %.3g; there the law has no failure strain and "
                      "a particle fails at its first plastic step (its epsilon_f floored at %.3g). %s",
                      where.c_str(), f.D1, f.D2, f.D3, negative_above ? "above" : "below", cross,
                      std::max(f.min_failure_strain, 1e-12), fix);
        out.push_back(w);
      }
    }
    if (f.D4 < 0.0 && f.rate_form == "log") {
      char w[500];
      std::snprintf(w, sizeof w,
                    "%s: the Johnson-Cook rate term 1 + D4 ln(rate/reference) with D4 = %.3g is negative above "
                    "a strain rate of %.3g 1/s: there the failure strain is floored and a particle fails at once.",
                    where.c_str(), f.D4, f.reference_strain_rate * std::exp(-1.0 / f.D4));
      out.push_back(w);
    }
  }
  return out;
}

SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SceneError(path + ": expected a readable scene file, got " +
                     (std::filesystem::exists(path, ec) ? "something that is not a regular file"
                                                        : "no such file"));
  const auto size = std::filesystem::file_size(path, ec);
  if (size > 16u * 1024u * 1024u)
    throw SceneError(path + ": expected a scene file of at most 16 MiB, got " + std::to_string(size) +
                     " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": expected a readable scene file, got a file that cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  json doc = parse_json_text(ss.str(), path);
  if (!doc.is_object())
    throw SceneError(path + ": (top level): expected an object, got " + doc.dump().substr(0, 40));
  for (const auto& o : overrides) apply_override(doc, o, path);
  return parse_scene(doc, path);
}

}  // namespace csph
