// The run-health verdict `csph study` writes into study.csv (src/run/study_health.h), on
// hand-written summary.json objects with the keys the driver writes.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "run/study_health.h"

using namespace csph;
using nlohmann::json;

namespace {

// A healthy completed run as the driver writes its summary (the keys the health reads).
json healthy() {
  return json::parse(R"({
    "status": "completed",
    "escaped_particles": {"final": 0, "max": 0, "first_time_s": null},
    "contact": {"max_overlap_spacings": 0.41},
    "energy": {"relative_error": 0.001, "max_relative_error": 0.004}
  })");
}

}  // namespace

TEST_CASE("run health: the figures and the verdict of a summary", "[unit][health]") {
  SECTION("healthy: ok, the figures read, the newer keys empty") {
    const RunHealth h = run_health(healthy(), "completed");
    CHECK(h.health == "ok");
    REQUIRE(h.escaped_max);
    CHECK(*h.escaped_max == 0.0);
    CHECK(*h.overlap_max_spacings == 0.41);
    CHECK(*h.energy_error_max == 0.004);
    CHECK_FALSE(h.debris_max);
    CHECK_FALSE(h.energy_created);
    CHECK(h.warnings == 0);
  }
  SECTION("each threshold fails the run, with its reason; at the threshold is ok") {
    json s = healthy();
    s["escaped_particles"]["max"] = 3;
    s["warnings"] = {"3 particles left their body"};
    RunHealth h = run_health(s, "completed");
    CHECK(h.health == "fail: escaped_max 3 > 0");
    CHECK(h.warnings == 1);

    s = healthy();
    s["contact"]["max_overlap_spacings"] = kHealthMaxOverlapSpacings;
    s["energy"]["max_relative_error"] = kHealthMaxEnergyError;
    s["energy"]["created_relative"] = kHealthMaxEnergyCreated;
    CHECK(run_health(s, "completed").health == "ok");

    s["contact"]["max_overlap_spacings"] = 1.42;
    s["energy"]["max_relative_error"] = 0.023;
    s["energy"]["created_relative"] = 0.015;
    s["failed_debris"] = {{"max", 12}};
    h = run_health(s, "completed");
    CHECK(h.health == "fail: overlap_max_spacings 1.42 > 1; energy_error_max 0.023 > 0.01; energy_created 0.015 > 0.01");
    REQUIRE(h.debris_max);
    CHECK(*h.debris_max == 12.0);  // reported, not judged
    REQUIRE(h.energy_created);
    CHECK(*h.energy_created == 0.015);
  }
  SECTION("debris alone does not fail a run") {
    json s = healthy();
    s["failed_debris"] = {{"max", 40}};
    CHECK(run_health(s, "completed").health == "ok");
  }
  SECTION("no contact: no overlap figure, no failure from it") {
    json s = healthy();
    s.erase("contact");
    const RunHealth h = run_health(s, "completed");
    CHECK_FALSE(h.overlap_max_spacings);
    CHECK(h.health == "ok");
  }
  SECTION("a run not completed: figures kept, health empty") {
    json s = healthy();
    s["escaped_particles"]["max"] = 7;
    const RunHealth h = run_health(s, "unstable");
    CHECK(*h.escaped_max == 7.0);
    CHECK(h.health.empty());
    CHECK(run_health(json(), "killed").health.empty());
  }
  SECTION("malformed or missing keys are empty figures") {
    const json s = json::parse(R"({"escaped_particles": 3, "energy": {"max_relative_error": "x"}, "warnings": null})");
    const RunHealth h = run_health(s, "completed");
    CHECK_FALSE(h.escaped_max);
    CHECK_FALSE(h.energy_error_max);
    CHECK(h.warnings == 0);
    CHECK(h.health == "ok");
    CHECK(run_health(json::array(), "completed").health == "ok");
  }
}
