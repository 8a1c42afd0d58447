// Small scenes written inline for the whole-scene tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scene/scene.h"

namespace csph::test {

inline nlohmann::json steel() {
  return nlohmann::json::parse(R"({
    "density": 7850, "shear_modulus": 80e9, "youngs_modulus": 189.6e9,
    "eos": {"type": "mie_gruneisen", "c0": 3574, "s": 1.92, "gamma0": 1.69},
    "strength": {"type": "elastic"}})");
}

// A scene with the given geometry and bodies; h = 0.2 mm, NPH 1.65, CFL steps.
inline nlohmann::json base_scene(const std::string& geometry, const nlohmann::json& bodies,
                                 const std::string& method = "csph", double end_s = 1e-6) {
  nlohmann::json j;
  j["geometry"] = geometry;
  j["resolution"] = {{"h", 2e-4}, {"nph", 1.65}};
  j["time"] = {{"end_s", end_s}, {"dt_s", 8e-9}};
  j["contact"] = {{"method", method}};
  j["materials"] = {{"steel", steel()}};
  j["bodies"] = bodies;
  j["output"] = nlohmann::json::object();
  return j;
}

inline nlohmann::json body(const std::string& name, const nlohmann::json& shape, double vx = 0, double vy = 0) {
  return {{"name", name}, {"material", "steel"}, {"shape", shape}, {"velocity", {vx, vy}}};
}

// The numerics the inline scenes' figures were measured with, unless a test sets its own: the
// "paper" preset (ring kernel at 2h or the cubic spline, plain sums, α = β = 1) with the signed
// gap, the contact formulation that was the scene default before presets.
inline nlohmann::json measured_numerics(nlohmann::json j) {
  if (!j.contains("preset")) j["preset"] = "paper";
  if (j["preset"] == "paper" && (!j.contains("contact") || j["contact"].is_object()) &&
      !j["contact"].contains("formulation"))
    j["contact"]["formulation"] = "signed_gap";
  return j;
}

inline SceneDesc scene(const nlohmann::json& j) { return parse_scene(measured_numerics(j), "inline-scene.json"); }

}  // namespace csph::test
