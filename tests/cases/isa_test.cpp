// The optimised pair loops (src/physics/pair_kernels.h) give the rod impact's checks of the
// scalar code they replaced, and the portable path gives those of the CPU-specific one.
//
// The paper's rod at h = 0.2 mm, 8 ns steps, to 12 µs (1,500 steps; the contact is over by
// 10 µs), CSPH contact, with the paper's ring kernel and with the area-weighted Wendland C2.
// Reference figures: the same run (`csph run configs/rod_impact.json --set resolution.h=2e-4
// --set time.dt_s=8e-9 --set time.end_s=1.2e-5 [--set kernel.type="wendland_c2"]`) with the code
// before the vectorised loops (commit 53645f2: scalar loops, std::exp, the asymptotic Bessel
// series); its summary.json gave the values below. Tolerance 1e-4 relative (issue 14): the
// loops differ from that code at round-off (1e-15 to 7e-14 of each rate, tests/unit/
// pair_kernels_test.cpp), which 1,500 steps grow but not to 1e-4; measured on this machine:
// all three checks identical to 9 digits on every path. The contact time is a multiple of the
// step (8 ns = 8e-4 of it): a round-off change that moved the last contact step would show.
#include <catch2/catch.hpp>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cases/run_support.h"
#include "physics/pair_kernels.h"

using namespace csph;

namespace {

std::map<std::string, double> rod_checks(const std::string& kernel, Isa isa) {
  set_isa(isa);
  SceneDesc sc = load_scene(test::config("rod_impact.json"),
                            {"resolution.h=2e-4", "time.dt_s=8e-9", "time.end_s=1.2e-5",
                             "kernel.type=\"" + kernel + "\""});
  Simulation sim(sc);
  const std::string name = "isa_rod_" + kernel + "_" + to_string(isa);
  const RunResult res = test::run_driver(sim, name);
  REQUIRE(res.status == "completed");
  std::ifstream in(std::string(CSPH_BINARY_DIR) + "/" + name + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  std::map<std::string, double> out;
  for (const auto& c : summary["checks"]) out[c["name"].get<std::string>()] = c["value"].get<double>();
  return out;
}

void check_kernel(const std::string& kernel, const std::map<std::string, double>& before) {
  const Isa initial = active_isa();
  // The portable path and the one a run takes on this CPU (the unit test covers every path's
  // rates; two runs a kernel keep this test at seconds).
  set_isa(Isa::x86_64_v4);  // falls back to the widest the CPU has
  std::vector<Isa> paths{Isa::portable};
  if (active_isa() != Isa::portable) paths.push_back(active_isa());
  std::map<std::string, double> portable;
  for (Isa isa : paths) {
    const auto got = rod_checks(kernel, isa);
    if (isa == Isa::portable) portable = got;
    for (const auto& [name, ref] : before) {
      INFO(kernel << ", " << to_string(isa) << ", " << name << ": " << std::setprecision(10) << got.at(name) << " (before the vectorised loops "
                  << ref << ", portable path " << portable.at(name) << ")");
      CHECK(got.at(name) == Approx(ref).epsilon(1e-4));
      CHECK(got.at(name) == Approx(portable.at(name)).epsilon(1e-4));
    }
  }
  set_isa(initial);
}

}  // namespace

TEST_CASE("rod impact, ring kernel: every instruction set gives the checks of the scalar code", "[case][isa]") {
  check_kernel("gaussian_ring", {{"contact_time", 9.864e-06}, {"contact_force", 986.764044}, {"mid_stress", -421456104.3}});
}

TEST_CASE("rod impact, Wendland C2: every instruction set gives the checks of the scalar code", "[case][isa]") {
  check_kernel("wendland_c2", {{"contact_time", 9.056e-06}, {"contact_force", 1073.486176}, {"mid_stress", -409592593.3}});
}
