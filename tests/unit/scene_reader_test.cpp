// The scene reader at unit level (issue 34, item 6): parse_scene (scene/scene.cpp) on a valid
// minimal scene gives the values written and the documented defaults (docs/scene.md); a value of
// the wrong type, an unknown key and a value out of range each throw a SceneError whose message
// is "<file>: <key.path>: expected <what>, got <value>" (io/json_reader.h), and the strict
// JSON reader's pieces (bounds, integers, paths into arrays, the resolved document, the syntax
// error's line and column, --set) do what json_reader.h says. tests/cli/cli_tests.cmake checks
// through `csph run` that such scenes exit 2 with a message naming file and key (by substring);
// here the whole message and the parsed values are checked, without a process.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "io/json_reader.h"
#include "scene/scene.h"

using namespace csph;
using nlohmann::json;

namespace {

// A valid minimal scene: two bodies, one material, the required blocks (resolution.h, time.end_s,
// materials, bodies, output) and little else.
const char* kMinimal = R"({
  "geometry": "plane_strain",
  "resolution": {"h": 2e-4, "nph": 2.0},
  "time": {"end_s": 3e-6, "dt_s": 1e-9},
  "materials": {
    "al": {"density": 2700, "shear_modulus": 26e9, "youngs_modulus": 70e9,
           "eos": {"c0": 5350, "s": 1.34, "gamma0": 2.0}}
  },
  "bodies": [
    {"name": "ball", "material": "al", "velocity": [0, -150],
     "shape": {"type": "cylinder", "radius": 1e-3, "length": 2e-3, "center": [0, 2e-3]}},
    {"name": "plate", "material": "al",
     "shape": {"type": "box", "min": [-4e-3, -1e-3], "max": [4e-3, 0]}}
  ],
  "output": {}
})";

json minimal() { return parse_json_text(kMinimal, "minimal.json"); }

// The message of the SceneError that parsing `j` as `file` throws ("" if it parses).
std::string error_of(const json& j, const std::string& file = "bad.json") {
  try {
    parse_scene(j, file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("scene reader: a valid minimal scene parses to the values written and the documented defaults",
          "[unit][scene]") {
  const SceneDesc sc = parse_scene(minimal(), "configs/minimal.json");
  // As written.
  CHECK(sc.file == "configs/minimal.json");
  CHECK(sc.geometry == Geometry::plane_strain);
  CHECK(sc.h == 2e-4);
  CHECK(sc.nph == 2.0);
  CHECK(sc.spacing() == 1e-4);  // d0 = h/nph (scene.h), exact here: 2e-4/2
  CHECK(sc.end_s == 3e-6);
  REQUIRE(sc.dt_s.has_value());
  CHECK(*sc.dt_s == 1e-9);
  REQUIRE(sc.materials.size() == 1);
  const MaterialDesc& m = sc.materials[0];
  CHECK(m.name == "al");
  CHECK(m.density == 2700.0);
  CHECK(m.shear_modulus == 26e9);
  CHECK(m.youngs_modulus == 70e9);
  CHECK(m.eos.c0 == 5350.0);
  CHECK(m.eos.s == 1.34);
  CHECK(m.eos.gamma0 == 2.0);
  REQUIRE(sc.bodies.size() == 2);
  CHECK(sc.bodies[0].name == "ball");
  CHECK(sc.bodies[0].material_index == 0);
  CHECK(sc.bodies[0].velocity == Vec2(0, -150));
  CHECK(sc.bodies[0].shape.type == "cylinder");
  CHECK(sc.bodies[0].shape.radius == 1e-3);
  CHECK(sc.bodies[0].shape.length == 2e-3);
  CHECK(sc.bodies[0].shape.center == Vec2(0, 2e-3));
  CHECK(sc.bodies[1].shape.type == "box");
  CHECK(sc.bodies[1].shape.min == Vec2(-4e-3, -1e-3));
  CHECK(sc.bodies[1].shape.max == Vec2(4e-3, 0));
  CHECK(sc.bodies[1].velocity == Vec2(0, 0));  // the default velocity (docs/scene.md)
  // Defaults (docs/scene.md; scene.h kDefaultPreset): the name from the file's stem, the
  // recommended preset, the plane-strain kernel, volume masses, the material's default
  // Taylor–Quinney share and strength, contact "csph", outputs at end/1000 and end/20.
  CHECK(sc.name == "minimal");
  CHECK(sc.preset == kDefaultPreset);
  const json preset = preset_options(kDefaultPreset, false);  // the preset's own options
  CHECK(sc.kernel == preset["kernel"]["type"]);
  CHECK(sc.gradient_correction == preset["kernel"]["gradient_correction"]);
  CHECK(sc.contact.formulation == preset["contact"]["formulation"]);
  CHECK(sc.visc_alpha == preset["viscosity"]["alpha"]);
  CHECK(sc.mass == "volume");
  CHECK(m.taylor_quinney == 0.9);
  CHECK(m.strength.type == "elastic");
  CHECK(m.fracture.type == "none");
  CHECK(sc.contact.method == "csph");
  CHECK(sc.max_steps == 0);
  CHECK(sc.output.history_interval_s == Approx(3e-9).epsilon(1e-15));
  CHECK(sc.output.frame_interval_s == Approx(1.5e-7).epsilon(1e-15));
  CHECK(sc.input_warnings.empty());
  // The resolved document holds every value read, defaults included (json_reader.h), and reads
  // back to the same scene.
  CHECK(sc.resolved.at("resolution").at("h") == 2e-4);
  CHECK(sc.resolved.at("resolution").at("mass") == "volume");
  CHECK(sc.resolved.at("bodies").at(1).at("velocity") == json::array({0.0, 0.0}));
  CHECK(sc.resolved.at("preset") == kDefaultPreset);
  const SceneDesc again = parse_scene(sc.resolved, "configs/minimal.json");
  CHECK(again.resolved == sc.resolved);
  CHECK(again.kernel == sc.kernel);
  CHECK(again.contact.formulation == sc.contact.formulation);
}

TEST_CASE("scene reader: a wrong type, an unknown key, an out-of-range value each name the file, the key and what "
          "was expected", "[unit][scene]") {
  // The whole message, in the form json_reader.h documents: "<file>: <key.path>: expected
  // <what>, got <value>" (the value as JSON, a string or array said so).
  SECTION("wrong type") {
    json j = minimal();
    j["resolution"]["h"] = "0.2mm";
    CHECK(error_of(j, "scenes/rod.json") == "scenes/rod.json: resolution.h: expected a number, got a string \"0.2mm\"");
    j = minimal();
    j["bodies"][0]["velocity"] = json::array({-150});
    CHECK(error_of(j) == "bad.json: bodies[0].velocity: expected an array of two numbers, got an array [-150]");
    j = minimal();
    j["time"]["max_steps"] = 2.5;
    CHECK(error_of(j) == "bad.json: time.max_steps: expected an integer, got 2.5");
    j = minimal();
    j["output"]["render"] = {{"enabled", "yes"}};
    CHECK(error_of(j) == "bad.json: output.render.enabled: expected true or false, got a string \"yes\"");
    j = minimal();
    j["materials"]["al"]["eos"] = 5350;
    CHECK(error_of(j) == "bad.json: materials.al.eos: expected an object, got 5350");
    j = minimal();
    j["geometry"] = "spherical";  // a string, but not one of those allowed
    CHECK(error_of(j) == "bad.json: geometry: expected one of \"axisymmetric\", \"plane_strain\", got a string "
                         "\"spherical\"");
  }
  SECTION("unknown key") {
    json j = minimal();
    j["bodies"][1]["shape"]["radius"] = 1e-3;  // a box has no radius
    CHECK(error_of(j) == "bad.json: bodies[1].shape.radius: expected a known key, got an unknown key; see "
                         "docs/scene.md for the keys a scene may have");
    j = minimal();
    j["resolution"]["hh"] = 1e-4;
    j["colour"] = "red";
    // Every unknown key listed (the first, then the others), in the document's key order (nlohmann
    // keeps an object's keys sorted).
    CHECK(error_of(j) == "bad.json: colour: expected a known key, got an unknown key (also unknown: resolution.hh); "
                         "see docs/scene.md for the keys a scene may have");
  }
  SECTION("out of range") {
    json j = minimal();
    j["resolution"]["nph"] = 5;
    CHECK(error_of(j) == "bad.json: resolution.nph: expected a number in [0.5, 4], got 5");
    j["resolution"]["nph"] = 0.5;  // the bounds themselves are inside (Bounds::range: closed)
    CHECK(error_of(j) == "");
    j["resolution"]["nph"] = 4.0;
    CHECK(error_of(j) == "");
    j = minimal();
    j["resolution"]["h"] = 0;  // Bounds::positive: 0 is out (open below)
    CHECK(error_of(j) == "bad.json: resolution.h: expected a number in (0, 1], got 0");
    j = minimal();
    j["materials"]["al"]["density"] = -2700;
    CHECK(error_of(j) == "bad.json: materials.al.density: expected a number in [0.001, 1e+06], got -2700");
    j = minimal();
    j["output"]["render"] = {{"width", 8193}};
    CHECK(error_of(j) == "bad.json: output.render.width: expected an integer in [16, 8192], got 8193");
  }
  SECTION("a required key missing") {
    json j = minimal();
    j["time"].erase("end_s");
    CHECK(error_of(j) == "bad.json: time.end_s: expected a number, got nothing (the key is missing)");
  }
}

TEST_CASE("json reader: bounds, defaults, paths and the resolved document", "[unit][scene]") {
  JsonReader r(json::parse(R"({"a": 1.5, "b": {"n": 3, "list": [{"x": true}, {"x": 2}]}, "s": null})"), "r.json");
  JsonNode root = r.root();
  CHECK(root.number("a", std::nullopt, Bounds::range(1.5, 2.0)) == 1.5);  // closed at the bound
  CHECK_THROWS_WITH(root.number("a", std::nullopt, Bounds{1.5, 2.0, true}), "r.json: a: expected a number in (1.5, 2], got 1.5");
  CHECK_THROWS_WITH(root.number("a", std::nullopt, Bounds::positive(1.0)), "r.json: a: expected a number in (0, 1], got 1.5");
  CHECK(root.number("missing", 7.0) == 7.0);  // a default is used, and recorded
  const JsonNode b = root.at("b");
  CHECK(b.integer("n", std::nullopt, 0, 3) == 3);
  CHECK_THROWS_WITH(b.integer("n", std::nullopt, 4, 9), "r.json: b.n: expected an integer in [4, 9], got 3");
  const JsonNode list = b.at("list", "an array");
  CHECK(list[0].boolean("x") == true);
  CHECK_THROWS_WITH(list[1].boolean("x"), "r.json: b.list[1].x: expected true or false, got 2");
  CHECK_THROWS_WITH(list[2], "r.json: b.list: expected an array of more elements, got an array [{\"x\":true},{\"x\":2}]");
  CHECK(root.is_null("s"));
  r.check_all_read();  // every key was read: no throw
  CHECK(r.resolved() == json::parse(R"({"a": 1.5, "missing": 7.0, "b": {"n": 3, "list": [{"x": true}, {}]}})"));

  // Unread keys are listed by path (json_reader.h: pbrt-v4's ReportUnused, in spirit).
  JsonReader r2(json::parse(R"({"a": 1, "b": {"c": [0, {"d": 1}]}})"), "r2.json");
  CHECK(r2.root().integer("a", std::nullopt, 0, 1) == 1);
  CHECK_THROWS_WITH(r2.check_all_read(), "r2.json: b: expected a known key, got an unknown key; see docs/scene.md for "
                                         "the keys a scene may have");
  // The top level must be an object.
  CHECK_THROWS_WITH(JsonReader(json::array({1}), "t.json"), "t.json: (top level): expected an object, got an array [1]");
}

TEST_CASE("json reader: a syntax error names the file, line and column; --set reaches keys by path", "[unit][scene]") {
  // Line 3, column 8: the ']' where a value was expected (json_reader.cpp line_col: nlohmann's
  // 1-based error byte, made 0-based).
  try {
    parse_json_text("{\n  \"a\": 1,\n  \"b\": ]\n}", "syntax.json");
    FAIL("no error for a syntax error");
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.rfind("syntax.json:3:8: expected valid JSON, got a syntax error", 0) == 0);
  }
  json doc = minimal();
  apply_override(doc, "resolution.h=1e-4", "m.json");
  apply_override(doc, "bodies.1.velocity=[0, 5]", "m.json");
  apply_override(doc, "time.dt_s=null", "m.json");  // null: back to CFL steps (json_reader.h is_null)
  CHECK(doc["resolution"]["h"] == 1e-4);
  CHECK(doc["bodies"][1]["velocity"] == json::array({0, 5}));
  const SceneDesc sc = parse_scene(doc, "m.json");
  CHECK(sc.h == 1e-4);
  CHECK(sc.bodies[1].velocity == Vec2(0, 5));
  CHECK(!sc.dt_s.has_value());
  CHECK_THROWS_WITH(apply_override(doc, "bodies.2.velocity=[0, 1]", "m.json"),
                    "m.json: --set bodies.2: expected an index below 2, got 2");
  CHECK_THROWS_WITH(apply_override(doc, "resolution.h", "m.json"), "m.json: --set resolution.h: expected KEY=VALUE, got no '='");
  // A new key is created, and the strict reader then refuses it by name.
  apply_override(doc, "resolution.hh=1", "m.json");
  CHECK(error_of(doc, "m.json").rfind("m.json: resolution.hh: expected a known key, got an unknown key", 0) == 0);
}
