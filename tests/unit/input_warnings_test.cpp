// The scene reader's input warnings (scene.cpp, input_warnings): a Johnson–Cook failure strain
// that goes negative within the triaxiality range a scene can reach is named, with the material
// and the triaxiality where it crosses zero.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "scene/scene.h"

using namespace csph;
using nlohmann::json;

namespace {

// A plate of Al 6061-T6 with Johnson–Cook strength and damage (the published constants of
// Lesuer et al. 2001, D1 = −0.77, D2 = 1.45, D3 = −0.47), and `fracture` merged over them.
json aluminium_scene(const json& fracture) {
  json frac = {{"type", "johnson_cook"}, {"D1", -0.77}, {"D2", 1.45}, {"D3", -0.47}, {"D4", 0.0}, {"D5", 1.6}};
  frac.update(fracture);
  const json al = {{"density", 2700},
                   {"shear_modulus", 26e9},
                   {"youngs_modulus", 69e9},
                   {"specific_heat", 896},
                   {"eos", {{"type", "mie_gruneisen"}, {"c0", 5240}, {"s", 1.4}, {"gamma0", 1.97}}},
                   {"strength",
                    {{"type", "johnson_cook"}, {"A", 324e6}, {"B", 114e6}, {"n", 0.42}, {"C", 0.002}, {"m", 1.34},
                     {"room_temperature", 293}, {"melt_temperature", 925}, {"reference_strain_rate", 1.0}}},
                   {"fracture", frac}};
  return {{"geometry", "axisymmetric"},
          {"resolution", {{"h", 4e-4}}},
          {"time", {{"end_s", 1e-6}}},
          {"contact", {{"method", "csph"}}},
          {"materials", {{"al6061", al}}},
          {"bodies",
           {{{"name", "plate"}, {"material", "al6061"},
             {"shape", {{"type", "plate"}, {"radius", 0.01}, {"thickness", 0.003}, {"center", {0.0, 0.0}}}},
             {"velocity", {0.0, 0.0}}}}},
          {"output", json::object()}};
}

}  // namespace

TEST_CASE("input warnings: a Johnson-Cook failure strain negative past a triaxiality is named", "[unit][scene]") {
  // D1 + D2 exp(D3 σ*) = 0 at σ* = ln(0.77/1.45)/(−0.47) = 1.347 (exact to the digits shown).
  const SceneDesc sc = parse_scene(aluminium_scene(json::object()), "sphere_al.json");
  REQUIRE(sc.input_warnings.size() == 1);
  const std::string& w = sc.input_warnings[0];
  INFO(w);
  CHECK(w.find("sphere_al.json: materials.al6061.fracture") != std::string::npos);
  CHECK(w.find("above a triaxiality sigma* = 1.35") != std::string::npos);
  CHECK(w.find("max_triaxiality") != std::string::npos);
}

TEST_CASE("input warnings: none once max_triaxiality keeps the law in its range", "[unit][scene]") {
  CHECK(parse_scene(aluminium_scene({{"max_triaxiality", 1.2}}), "a.json").input_warnings.empty());
  // A cap above the crossing does not.
  CHECK(parse_scene(aluminium_scene({{"max_triaxiality", 1.5}}), "a.json").input_warnings.size() == 1);
  // Weldox 460 E (Børvik 2001: D1 = 0.0705, D2 = 1.732, D3 = −0.54): positive everywhere.
  CHECK(parse_scene(aluminium_scene({{"D1", 0.0705}, {"D2", 1.732}, {"D3", -0.54}}), "a.json").input_warnings.empty());
}

TEST_CASE("input warnings: a negative log-rate term and a failure strain never positive", "[unit][scene]") {
  // 1 + D4 ln ε̇* < 0 above ε̇* = exp(1/0.05) = 4.85e8 (reference rate 1/s).
  const auto rate = parse_scene(aluminium_scene({{"D1", 0.1}, {"D4", -0.05}}), "a.json").input_warnings;
  REQUIRE(rate.size() == 1);
  INFO(rate[0]);
  CHECK(rate[0].find("4.85e+08 1/s") != std::string::npos);
  const auto never = parse_scene(aluminium_scene({{"D1", -0.5}, {"D2", 0.4}, {"D3", 0.0}}), "a.json").input_warnings;
  REQUIRE(never.size() == 1);
  CHECK(never[0].find("not positive at any triaxiality") != std::string::npos);
}
