// Numerical presets (scene key "preset"; scene.cpp preset_options): a preset sets every
// numerical option, a key the scene gives wins, DIR/scene.json (SceneDesc::resolved) shows what
// was run, and an unknown preset is refused naming the file and the key.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "scene/scene.h"

using namespace csph;
using nlohmann::json;

namespace {

json rods(const json& extra = json::object()) {
  json j = {{"geometry", "axisymmetric"},
            {"resolution", {{"h", 4e-4}}},
            {"time", {{"end_s", 1e-6}}},
            {"contact", {{"method", "csph"}}},
            {"materials",
             {{"iron",
               {{"density", 7850}, {"shear_modulus", 80e9}, {"youngs_modulus", 189.6e9},
                {"eos", {{"type", "mie_gruneisen"}, {"c0", 3574}, {"s", 1.92}, {"gamma0", 1.69}}}}}}},
            {"bodies",
             {{{"name", "rod"}, {"material", "iron"},
               {"shape", {{"type", "cylinder"}, {"radius", 1e-3}, {"length", 4e-3}, {"center", {0.0, 0.0}}}}}}},
            {"output", json::object()}};
  j.update(extra, true);
  return j;
}

}  // namespace

TEST_CASE("presets: each sets the numerical options of its table (docs/scene.md)", "[unit][scene]") {
  const SceneDesc paper = parse_scene(rods({{"preset", "paper"}}), "p.json");
  CHECK(paper.preset == "paper");
  CHECK(paper.kernel == "gaussian_ring");
  CHECK(paper.kernel_cutoff == 2.0);
  CHECK(paper.gradient_correction == "none");
  CHECK(paper.contact.formulation == "paper");
  CHECK(paper.visc_failed_shear_correction == "none");
  CHECK(paper.cfl == 0.3);
  const SceneDesc accurate = parse_scene(rods({{"preset", "accurate"}}), "a.json");
  CHECK(accurate.kernel == "wendland_c2");
  CHECK(accurate.gradient_correction == "normalized");
  CHECK(accurate.contact.formulation == "signed_gap");
  CHECK(accurate.visc_failed_shear_correction == "balsara");
  const SceneDesc robust = parse_scene(rods({{"preset", "robust"}}), "r.json");
  CHECK(robust.kernel == "gaussian_ring");
  CHECK(robust.kernel_cutoff == 2.0);
  CHECK(robust.gradient_correction == "normalized");
  CHECK(robust.axis_correction == "none");
  CHECK(robust.contact.formulation == "colour_potential");
  // With friction the colour potential (frictionless) gives way to the signed gap.
  CHECK(parse_scene(rods({{"preset", "robust"}, {"contact", {{"friction", 0.2}}}}), "r.json").contact.formulation ==
        "signed_gap");
  // On a compact kernel the scene chose, no ring-kernel options.
  const SceneDesc compact = parse_scene(rods({{"preset", "paper"}, {"kernel", {{"type", "wendland_c2"}}}}), "r.json");
  CHECK(compact.axis_correction == "none");
  CHECK(compact.resolved["kernel"].value("axis_correction", std::string("none")) == "none");
  const SceneDesc fast = parse_scene(rods({{"preset", "fast"}}), "f.json");
  CHECK(fast.kernel == "gaussian_ring");
  CHECK(fast.contact.formulation == "signed_gap");
  CHECK(fast.cfl == 0.6);
  // Plane strain has no ring kernel: the paper's there is the cubic spline.
  CHECK(parse_scene(rods({{"preset", "paper"}, {"geometry", "plane_strain"}}), "p.json").kernel == "cubic_spline");
  // Without a key, the default preset.
  CHECK(parse_scene(rods(), "d.json").preset == kDefaultPreset);
}

TEST_CASE("presets: a key the scene gives wins, and scene.json shows every value run", "[unit][scene]") {
  const SceneDesc sc = parse_scene(
      rods({{"preset", "accurate"}, {"kernel", {{"type", "gaussian_ring"}}}, {"contact", {{"formulation", "paper"}}}}),
      "w.json");
  CHECK(sc.kernel == "gaussian_ring");             // the scene's
  CHECK(sc.gradient_correction == "normalized");  // the preset's
  CHECK(sc.contact.formulation == "paper");        // the scene's
  CHECK(sc.resolved["preset"] == "accurate");
  CHECK(sc.resolved["kernel"]["gradient_correction"] == "normalized");
  CHECK(sc.resolved["viscosity"]["failed_shear_correction"] == "balsara");
  // A fixed time step keeps the preset's CFL factor out (the reader refuses both).
  const SceneDesc fixed = parse_scene(rods({{"preset", "fast"}, {"time", {{"end_s", 1e-6}, {"dt_s", 1e-9}}}}), "t.json");
  CHECK(fixed.dt_s.has_value());
  CHECK_FALSE(fixed.resolved["time"].contains("cfl"));
}

TEST_CASE("presets: an unknown preset is refused naming the file and the key", "[unit][scene]") {
  try {
    (void)parse_scene(rods({{"preset", "precise"}}), "u.json");
    FAIL("accepted an unknown preset");
  } catch (const SceneError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("u.json: preset: expected one of") != std::string::npos);
    CHECK(m.find("\"precise\"") != std::string::npos);
  }
}
