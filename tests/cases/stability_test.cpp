// Stability at the extremes (issue 6, item 4): a strong shock against the Mie–Grüneisen
// Hugoniot, the paper's rods at ±1,000 m/s, very coarse against finer resolution, the CFL
// stability limit and the detection of a run above it (through the csph executable), a long
// run of a body at rest, and the axis rows under strong radial compression. The limits
// measured here are written up in docs/stability.md.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <omp.h>

#include "cases/plate_support.h"
#include "cases/run_support.h"
#include "cases/scene_support.h"
#include "material/eos_mie_gruneisen.h"
#include "run/driver.h"
#include "sim/fields.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The iron of the paper's rods, as configs/rod_impact.json gives it.
json rod_iron() {
  std::ifstream in(test::config("rod_impact.json"));
  return json::parse(in).at("materials").at("iron");
}

// "key=value" for load_scene's overrides, the value in JSON (round-trip precision).
std::string set(const std::string& key, double value) { return key + "=" + json(value).dump(); }

// The rod scene of the paper at the given smoothing length and NPH, CFL steps; without the
// scene's checks (their contact metrics would refuse RSPH, and these tests check for themselves).
SceneDesc rods(double h, double nph, double speed, const std::string& method, double end_s) {
  return load_scene(test::config("rod_impact.json"),
                    {"checks=[]", set("resolution.h", h), set("resolution.nph", nph), "time.dt_s=null", "time.cfl=0.3",
                     set("time.end_s", end_s), "bodies.0.velocity=[0, " + json(speed).dump() + "]",
                     "bodies.1.velocity=[0, " + json(-speed).dump() + "]", "contact.method=\"" + method + "\"",
                     "output.render.enabled=false"});
}

// The first registered output field (every module's) with a non-finite value, or "".
std::string non_finite_field(const Simulation& sim) {
  std::vector<double> values;
  for (const FieldSpec& f : registered_fields(sim)) {
    values.clear();
    f.fill(sim, values);
    for (double v : values)
      if (!std::isfinite(v)) return f.name;
  }
  return "";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) return "";
  const auto q = tag.find('"', p + key.size());
  return tag.substr(p + key.size(), q - p - key.size());
}

// Checks a .vtp written by csph: the XML before the appended block is well formed (every
// element closed, in order, under one VTKFile root), and the raw appended block holds, at each
// DataArray's offset, a UInt64 byte count equal to NumberOfPoints × components × the type's
// size, the blocks back to back, followed by the closing tags. Returns "" or what is wrong.
std::string vtp_defect(const fs::path& file) {
  const std::string text = read_text(file);
  const std::string marker = "<AppendedData encoding=\"raw\">\n   _";
  const auto data = text.find(marker);
  if (data == std::string::npos) return "no raw AppendedData";
  const std::string head = text.substr(0, data);
  std::vector<std::string> open;
  std::vector<std::string> arrays;
  long points = -1;
  for (auto p = head.find('<'); p != std::string::npos; p = head.find('<', p + 1)) {
    const auto q = head.find('>', p);
    if (q == std::string::npos) return "unterminated tag";
    const std::string tag = head.substr(p, q - p + 1);
    if (tag.rfind("<?", 0) == 0) continue;
    if (tag[1] == '/') {
      const std::string name = tag.substr(2, tag.find_first_of(" >", 2) - 2);
      if (open.empty() || open.back() != name) return "closing tag " + name + " does not match";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(1, tag.find_first_of(" />", 1) - 1);
    if (open.empty() && name != "VTKFile") return "root element is " + name;
    if (name == "Piece") points = std::stol(attribute(tag, "NumberOfPoints"));
    if (name == "DataArray" && attribute(tag, "format") == "appended") arrays.push_back(tag);
    if (tag[tag.size() - 2] != '/') open.push_back(name);
  }
  if (open != std::vector<std::string>{"VTKFile"}) return "elements left open before AppendedData";
  if (points < 0) return "no Piece";
  std::size_t expected_offset = 0;
  const std::size_t base = data + marker.size();
  for (const std::string& tag : arrays) {
    const std::string type = attribute(tag, "type");
    const std::size_t size = type == "Int32" ? 4 : 8;  // Float64, Int64
    const std::string comps = attribute(tag, "NumberOfComponents");
    const std::size_t bytes = std::size_t(points) * (comps.empty() ? 1 : std::stoul(comps)) * size;
    const std::size_t offset = std::stoul(attribute(tag, "offset"));
    if (offset != expected_offset) return attribute(tag, "Name") + ": offset not after the previous block";
    if (base + offset + 8 + bytes > text.size()) return attribute(tag, "Name") + ": block runs past the end";
    std::uint64_t count = 0;
    std::memcpy(&count, text.data() + base + offset, 8);
    if (count != bytes) return attribute(tag, "Name") + ": byte count " + std::to_string(count) + " != " + std::to_string(bytes);
    expected_offset = offset + 8 + bytes;
  }
  if (text.substr(base + expected_offset) != "\n  </AppendedData>\n</VTKFile>\n") return "bad tail after the data";
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. Strong shock.

namespace {

// Two plates of the rod iron, ±1,000 m/s, 3 mm thick, 4 mm radius, h = 0.1 mm, 3h cut-off,
// probes 1 mm behind the impact face, 1 mm off the axis and on it. The shock (Us − up ≈ 4.5
// km/s into each plate) passes the probes at 0.22 µs; its overshoot rings down by 0.34 µs; the
// release from the rim (3.2 mm away, ≈ 6.3 km/s in the shocked iron) arrives after 0.50 µs and
// the one from the back face later. The plateau is read over 0.34–0.50 µs.
constexpr double kPlateSpeed = 1000.0, kProbeDepth = 1e-3, kPlateEnd = 0.5e-6;

std::vector<test::ProbeTrace> strong_shock(const json& material) {
  return test::run_plate_impact({material, kPlateSpeed, 4e-3, 3e-3, 1e-4, 1.5, 3.0, kPlateEnd},
                                {Vec2(1e-3, -kProbeDepth), Vec2(0.0, -kProbeDepth)});
}

MieGruneisen eos_of(const json& m) {
  return {m.at("density").get<double>(), m["eos"].at("c0").get<double>(), m["eos"].at("s").get<double>(),
          m["eos"].at("gamma0").get<double>()};
}

}  // namespace

TEST_CASE("strong shock: plates at ±1000 m/s, pressure behind the shock on the Mie–Grüneisen Hugoniot",
          "[case][stability]") {
  // The Hugoniot Us = C0 + S·up is the hydrodynamic one: it holds for the rod iron without
  // strength (the rod case's iron is purely elastic, with no yield, and at 18 % compression would
  // carry (4/3)G·ln(ρ/ρ0) ≈ 18 GPa of deviatoric stress on top; that case is the [long] test
  // below). Symmetric impact at ±1,000 m/s: the interface is at rest, up = 1,000 m/s.
  json iron = rod_iron();
  iron["strength"] = {{"type", "none"}};
  const MieGruneisen eos = eos_of(iron);
  const double up = kPlateSpeed, Us = eos.c0 + eos.s * up, p_hugoniot = eos.rho0 * Us * up;
  // The reference is on the EOS: at the Hugoniot state ρ = ρ0·Us/(Us − up), e = up²/2, the
  // Mie–Grüneisen form gives back ρ0·Us·up exactly (≈ 43.1 GPa, issue 6).
  REQUIRE(eos.eval(eos.rho0 * Us / (Us - up), 0.5 * up * up).p == Approx(p_hugoniot).epsilon(1e-9));
  REQUIRE(Us == Approx(5494.0).epsilon(1e-6));

  const auto probes = strong_shock(iron);
  const double t0 = kProbeDepth / (Us - up) + 0.12e-6;  // shock passage plus its ring-down
  const double off_axis = probes[0].mean(probes[0].pressure, t0, kPlateEnd);
  const double on_axis = probes[1].mean(probes[1].pressure, t0, kPlateEnd);
  INFO("Hugoniot: Us = " << Us << " m/s, P = " << p_hugoniot / 1e9 << " GPa; behind the shock, "
                         << t0 * 1e6 << "–" << kPlateEnd * 1e6 << " µs: P = " << off_axis / 1e9
                         << " GPa at r = 1 mm, " << on_axis / 1e9 << " GPa on the axis");
  // Off the axis, where the ring kernel balances a uniform stress (docs/accuracy.md, flyer
  // plate: the axis rows do not, and read low; that gap is the flyer-plate test's [!mayfail]).
  // Measured: 42.5 GPa (−1.5 %) at r = 1 mm; 37.2 GPa (−14 %) on the axis. Issue 6: ±10 %.
  CHECK(off_axis == Approx(p_hugoniot).epsilon(0.10));
}

TEST_CASE("strong shock in the rod case's elastic iron: axial stress and pressure from the jump conditions",
          "[long][stability]") {
  // The same plates of the rod iron as the scene gives it (elastic, no yield). Jump conditions
  // for a shock from rest: ρ = ρ0·U/(U − up), σ = ρ0·U·up, e = up²/2, with the material's
  // σ = P(ρ, e) + (4/3)G·ln(ρ/ρ0) in uniaxial strain (Jaumann rate, no rotation), solved for U
  // by bisection: U = 6526 m/s, σ = 51.2 GPa, P = 33.5 GPa. Measured at r = 1 mm: σ 50.9 GPa,
  // P 32.9 GPa. Tolerance: the 10 %.
  const json iron = rod_iron();
  const MieGruneisen eos = eos_of(iron);
  const double G = iron.at("shear_modulus").get<double>(), up = kPlateSpeed;
  auto material_stress = [&](double U) {
    const double rho = eos.rho0 * U / (U - up);
    return eos.eval(rho, 0.5 * up * up).p + 4.0 / 3.0 * G * std::log(rho / eos.rho0);
  };
  double lo = up + eos.c0, hi = 4 * eos.c0 + up;
  for (int it = 0; it < 200; ++it) {
    const double U = 0.5 * (lo + hi);
    (eos.rho0 * U * up > material_stress(U) ? hi : lo) = U;  // a faster shock compresses less
  }
  const double U = 0.5 * (lo + hi), sigma = eos.rho0 * U * up;
  const double p_jump = eos.eval(eos.rho0 * U / (U - up), 0.5 * up * up).p;
  const auto probes = strong_shock(iron);
  const double t0 = kProbeDepth / (U - up) + 0.12e-6;
  const double axial = probes[0].mean(probes[0].axial, t0, kPlateEnd);
  const double pressure = probes[0].mean(probes[0].pressure, t0, kPlateEnd);
  INFO("jump: U = " << U << " m/s, σ = " << sigma / 1e9 << " GPa, P = " << p_jump / 1e9
                    << " GPa; simulated at r = 1 mm: σ = " << axial / 1e9 << " GPa, P = " << pressure / 1e9 << " GPa");
  CHECK(axial == Approx(sigma).epsilon(0.10));
  CHECK(pressure == Approx(p_jump).epsilon(0.10));
}

// ---------------------------------------------------------------------------------------------
// 2. The paper's rods at ±1,000 m/s.

namespace {

// Runs the rods through the run driver (outputs in the test build directory) and returns the
// status; every registered field is checked finite at the end.
RunResult run_rods_1000(const std::string& method, const std::string& dir_name) {
  Simulation sim(rods(2e-4, 1.65, 1000.0, method, 2e-5));
  const RunResult r = test::run_driver(sim, dir_name);
  INFO(r.message);
  CHECK(non_finite_field(sim) == "");
  return r;
}

}  // namespace

TEST_CASE("the paper's rods at ±1000 m/s welded (RSPH) run 20 µs with every field finite",
          "[case][stability]") {
  // configs/rod_impact.json at ±1,000 m/s (interface stress ≈ 40 GPa, elastic), h = 0.2 mm
  // (2,640 particles; the paper's 0.1 mm is 11,220) for CI, CFL 0.3. Measured: completed,
  // 5,079 steps, energy error 0.16 %.
  const RunResult r = run_rods_1000("rsph", "rods_1000_rsph");
  INFO(r.message);
  CHECK(r.status == "completed");
}

TEST_CASE("the paper's rods at ±1000 m/s with CSPH contact run 20 µs with every field finite",
          "[long][known_gap][stability][!mayfail]") {
  // Known gap, measured at h = 0.2 mm, CFL 0.3: the penalty contact does not hold a 2,000 m/s
  // closing speed. The interfaces interpenetrate from 0.2 µs (left rod's face at z = +52 µm,
  // the right's at −52 µm; by 0.3 µs the overlap exceeds a spacing), particles of one rod are
  // driven through the other (v_z ≈ 7.6 km/s at 2 µs), the step collapses (viscosity limit,
  // 0.27 ns) and the run stops unstable at step 2,053, t = 2.38 µs (a particle faster than
  // 10 × (impact speed + sound speed)). docs/stability.md.
  const RunResult r = run_rods_1000("csph", "rods_1000_csph");
  INFO(r.message);
  CHECK(r.status == "completed");
}

// ---------------------------------------------------------------------------------------------
// 3. Very coarse against finer resolution.

TEST_CASE("the rods at NPH 1.0, 4 particles across the radius, and at h = 0.2 mm: both complete, coarse errs more",
          "[case][stability]") {
  // ±10 m/s, CSPH, CFL 0.3. 1D elastic wave theory from the scene's iron (validation.md):
  // c = sqrt(E/ρ0), contact time 2L/c, mid-rod stress −ρ0·c·v between L/2c and 3L/2c (read over
  // 3–5 µs). Coarse: h = 0.25 mm, NPH 1.0 (spacing 0.25 mm, 4 particles across the 1 mm
  // radius); finer: h = 0.2 mm, NPH 1.65 (8 across). Both must complete; the coarse run's
  // relative errors must exceed the finer run's. Measured: coarse contact 10.38 µs (+27.5 %),
  // σzz −430 MPa (+11.5 %); finer 9.87 µs (+21.3 %), −422 MPa (+9.3 %); 2L/c = 8.14 µs.
  struct Errors { double contact, stress; };
  auto errors = [](double h, double nph) {
    const SceneDesc sc = rods(h, nph, 10.0, "csph", 1.2e-5);
    const MaterialDesc& iron = sc.materials.at(0);
    const double c = std::sqrt(iron.youngs_modulus / iron.density);
    const double L = sc.bodies.at(0).shape.length;
    const test::Series r = test::run(sc);  // throws if unstable
    const double duration = r.last_contact - r.first_contact;
    const double stress = r.mean(3e-6, 5e-6, &test::Sample::szz_left_mid);
    INFO("h = " << h << ", NPH " << nph << ": contact " << duration * 1e6 << " µs (2L/c = " << 2 * L / c * 1e6
                << "), mid-rod σzz " << stress / 1e6 << " MPa (−ρ0·c·v = " << -iron.density * c * 10.0 / 1e6 << ")");
    REQUIRE(r.first_contact > 0);
    REQUIRE(r.last_contact < sc.end_s * 0.999);  // the rods separated
    return Errors{std::abs(duration / (2 * L / c) - 1), std::abs(stress / (-iron.density * c * 10.0) - 1)};
  };
  const Errors coarse = errors(2.5e-4, 1.0), fine = errors(2e-4, 1.65);
  INFO("relative errors: coarse contact " << coarse.contact << ", stress " << coarse.stress << "; fine contact "
                                          << fine.contact << ", stress " << fine.stress);
  CHECK(coarse.contact > fine.contact);
  CHECK(coarse.stress > fine.stress);
}

// ---------------------------------------------------------------------------------------------
// 4. The CFL limit, and a run above it through the csph executable.

namespace {

// Measured by bisection on the rod of configs/rod_impact.json at h = 0.2 mm, 20 µs, CSPH
// (docs/stability.md): the largest time.cfl whose run completes with the energy balance within
// 1 %. time.cfl = 1.5: 0.10 %; 1.625: 0.15 %; 1.75: completes, but 1.2 % and growing (0.37 % at
// 12 µs); 1.8125: energy +52 % at 9.6 µs, stopped unstable; 2.0: at 3.0 µs.
constexpr double kCflLimit = 1.625;

struct CliRun {
  int exit_code;
  std::string err;
  fs::path dir;
};

// `step`: "time.cfl=C" (CFL steps) or "time.dt_s=DT" (a fixed step).
CliRun csph_run_rod(const std::string& step, const std::string& dir_name) {
  const fs::path dir = fs::path(CSPH_BINARY_DIR) / dir_name;
  fs::remove_all(dir);
  const fs::path err = fs::path(CSPH_BINARY_DIR) / (dir_name + ".stderr");
  const std::string cmd = std::string("\"") + CSPH_EXECUTABLE + "\" run \"" + test::config("rod_impact.json") +
                          "\" --out \"" + dir.string() +
                          "\" --quiet --no-render --set resolution.h=2e-4 --set time.dt_s=null --set " + step +
                          " --set time.end_s=2e-5 2> \"" + err.string() + "\"";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(err), dir};
}

}  // namespace

TEST_CASE("CFL: 0.9 of the measured limit completes, above it is refused; 3x the limit's step stops as unstable "
          "with its outputs intact",
          "[case][stability]") {
  CHECK(kMaxCfl == kCflLimit);  // the scene reader refuses what this measurement says is unstable
  const CliRun ok = csph_run_rod("time.cfl=" + json(0.9 * kCflLimit).dump(), "cfl_below_limit");
  INFO(ok.err);
  CHECK(ok.exit_code == 0);
  const json ok_summary = json::parse(read_text(ok.dir / "summary.json"));
  CHECK(ok_summary["status"] == "completed");
  CHECK(ok_summary["energy"]["relative_error"].get<double>() < 0.01);
  // What the frames cost the solver's thread is reported, against the time of a step.
  const json& out = ok_summary["output"];
  CHECK(out["frames_this_run"] == ok_summary["frames"]);
  CHECK(out["longest_frame_stall_s"].get<double>() > 0.0);
  CHECK(out["mean_frame_stall_s"].get<double>() <= out["longest_frame_stall_s"].get<double>());
  CHECK(out["longest_frame_stall_cpu_s"].get<double>() > 0.0);
  CHECK(out["mean_step_s"].get<double>() > 0.0);
  // The time the solver's thread was descheduled (wall less CPU) is reported for the frames'
  // hand-overs (within their wall time) and, for comparison, for ordinary steps.
  REQUIRE(out.contains("longest_frame_stall_descheduled_s"));
  REQUIRE(out.contains("longest_step_descheduled_s"));
  CHECK(out["longest_frame_stall_descheduled_s"].get<double>() <= out["longest_frame_stall_s"].get<double>());

  // A time.cfl above the limit is refused (exit 2, naming the key, the limit and where it was
  // measured), and so writes nothing.
  const CliRun refused = csph_run_rod("time.cfl=" + json(1.01 * kCflLimit).dump(), "cfl_above_limit_refused");
  INFO(refused.err);
  CHECK(refused.exit_code == 2);
  for (const char* word : {"rod_impact.json", "time.cfl", "at most 1.625", "docs/stability.md"})
    CHECK(refused.err.find(word) != std::string::npos);
  CHECK_FALSE(fs::exists(refused.dir / "summary.json"));
  // A run above the limit, as a fixed step: 3x the step CFL 1.625 takes at h = 0.2 mm (2.85e-8 s,
  // limited by viscosity; CFL 4.875 took 8.54e-8 s and stopped at step 4, as this one does).
  const CliRun bad = csph_run_rod("time.dt_s=8.5e-8", "cfl_above_limit");
  INFO(bad.err);
  CHECK(bad.exit_code == 3);
  // The message names the step, the time and the particle that went wrong (on stderr and in
  // the summary).
  const json summary = json::parse(read_text(bad.dir / "summary.json"));  // throws if not JSON
  CHECK(summary["status"] == "unstable");
  const std::string message = summary.value("message", "");
  for (const char* word : {"unstable at step", "t = ", "particle"}) {
    CHECK(message.find(word) != std::string::npos);
    CHECK(bad.err.find(word) != std::string::npos);
  }
  // Every frame already written is intact and listed in frames.pvd.
  const std::string pvd = read_text(bad.dir / "frames.pvd");
  int listed = 0;
  for (auto p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1)) ++listed;
  int frames = 0;
  for (const auto& e : fs::directory_iterator(bad.dir / "vtp")) {
    if (e.path().extension() != ".vtp") continue;
    ++frames;
    INFO(e.path().filename().string());
    CHECK(vtp_defect(e.path()) == "");
    CHECK(pvd.find("file=\"vtp/" + e.path().filename().string() + "\"") != std::string::npos);
  }
  CHECK(frames >= 1);
  CHECK(listed == frames);
  // Every frame the run made before the stop is on disk (the writer drained on the way out).
  CHECK(frames == summary["frames"].get<int>());
  // The checker itself: a frame cut short is reported.
  const std::string first = read_text(bad.dir / "vtp" / "frame_00000.vtp");
  const fs::path cut = fs::path(CSPH_BINARY_DIR) / "cfl_cut_frame.vtp";
  std::ofstream(cut, std::ios::binary) << first.substr(0, first.size() - 100);
  CHECK(vtp_defect(cut) != "");
}

// ---------------------------------------------------------------------------------------------
// 5. A long run of a body at rest.

namespace {

struct Drift {
  double max_speed_deviation = 0, energy_change = 0, t = 0;
  double speed_bound = 0;  // the round-off bound derived below
};

// Bounds. At rest every rate is exactly zero (zero stress, ρ = ρ0, no velocity differences),
// so a speed can come only from round-off, ε·c ≈ 2.2e-16 × 5,000 m/s ≈ 1e-12 m/s. In rigid
// translation the drift x += dt·v rounds each position by up to ε·|x| a step; summed over N
// steps with the worst (systematic) sign, that is a strain N·ε·|x|max/d0 and a speed c_L times
// it (about 3e-6 m/s for N = 1e5 here). The energy, all kinetic (½Mv²), then changes by at most
// 2·δv/v relative.
//
// A cylinder of the test iron (1.5 mm radius, 3 mm long, h = 0.2 mm, 300 particles), CFL
// 0.3, moving rigidly at `speed` along the axis, advanced `steps` steps on one thread (a few
// hundred particles: the threads' barriers would cost more than they save).
Drift rigid_body_drift(double speed, long steps) {
  const json shape = {{"type", "cylinder"}, {"radius", 1.5e-3}, {"length", 3e-3}, {"center", {0, 0}}};
  json sc = test::base_scene("axisymmetric", json::array({test::body("block", shape, 0, speed)}));
  sc["time"] = {{"end_s", 1.0}, {"cfl", 0.3}};
  sc["threads"] = 1;
  const int threads_before = omp_get_max_threads();
  Simulation sim(test::scene(sc));
  const double e0 = sim.energies().total();
  Drift d;
  for (long k = 0; k < steps; ++k) {
    sim.advance();
    if (k % 1000 == 999 || k == steps - 1) {
      REQUIRE(!sim.check());
      for (const Vec2& v : sim.particles().v) d.max_speed_deviation = std::max(d.max_speed_deviation, (v - Vec2(0, speed)).norm());
      d.energy_change = std::max(d.energy_change, std::abs(sim.energies().total() - e0));
    }
  }
  omp_set_num_threads(threads_before);  // the scene's thread count is process-wide
  d.t = sim.time();
  if (e0 > 0) d.energy_change /= e0;
  double x_max = 0;
  for (const Vec2& x : sim.particles().x) x_max = std::max(x_max, x.norm());
  const BodyModel& m = sim.body_models().at(0);
  const double c_l = std::sqrt(m.eos.c0 * m.eos.c0 + 4.0 * m.G / (3.0 * m.rho0));
  d.speed_bound = speed == 0.0 ? std::numeric_limits<double>::epsilon() * c_l
                               : steps * std::numeric_limits<double>::epsilon() * x_max / sim.scene().spacing() * c_l;
  return d;
}

void check_no_drift(long steps) {
  const Drift rest = rigid_body_drift(0.0, steps);
  INFO(steps << " steps (" << rest.t * 1e3 << " ms) at rest: max speed " << rest.max_speed_deviation
             << " m/s (bound " << rest.speed_bound << ")");
  CHECK(rest.max_speed_deviation < rest.speed_bound);
  const Drift moving = rigid_body_drift(10.0, steps);
  INFO(steps << " steps at 10 m/s: max |v − v0| " << moving.max_speed_deviation << " m/s (bound " << moving.speed_bound
             << "), relative energy change " << moving.energy_change);
  CHECK(moving.max_speed_deviation < moving.speed_bound);
  CHECK(moving.energy_change < 2 * moving.speed_bound / 10.0);
}

}  // namespace

TEST_CASE("1e4 steps of a body at rest, and in rigid translation: no drift", "[case][stability]") {
  check_no_drift(10000);
}

TEST_CASE("1e5 steps of a body at rest, and in rigid translation: no drift", "[long][stability]") {
  check_no_drift(100000);
}

// ---------------------------------------------------------------------------------------------
// 6. The axis under strong radial compression.

TEST_CASE("strong radial compression: particles on and next to the axis stay finite and at r >= 0",
          "[case][stability]") {
  // A cylinder of the test iron (2 mm radius, 2 mm long, h = 0.2 mm) given the converging
  // velocity field v_r = −V·r/R, V = 400 m/s (a radial stress of order ρ0·c·V ≈ 15 GPa,
  // converging on the axis). 3 µs: the compression, its focus on the axis and the rebound.
  // Every step: no non-finite or runaway particle (Simulation::check) and every r ≥ 0; at the
  // end every output field finite.
  const double R = 2e-3, V = 400.0;
  const json shape = {{"type", "cylinder"}, {"radius", R}, {"length", 2e-3}, {"center", {0, 0}}};
  json j = test::base_scene("axisymmetric", json::array({test::body("core", shape)}));
  j["time"] = {{"end_s", 3e-6}, {"cfl", 0.3}};
  Simulation sim(test::scene(j));
  auto& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i) ps.v[i] = Vec2(-V * ps.x[i][0] / R, 0.0);
  double axis_row = 1e300;  // the first row's radius, d0/2
  for (const Vec2& x : ps.x) axis_row = std::min(axis_row, x[0]);
  double min_r = 1e300, peak_p = 0, axis_peak_p = 0;
  while (sim.time() < 3e-6) {
    sim.advance();
    const auto bad = sim.check();
    INFO("step " << sim.step() << ": " << (bad ? bad->what : ""));
    REQUIRE(!bad);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      min_r = std::min(min_r, ps.x[i][0]);
      peak_p = std::max(peak_p, ps.p[i]);
      if (ps.x[i][0] < 2 * axis_row) axis_peak_p = std::max(axis_peak_p, ps.p[i]);
    }
    REQUIRE(min_r >= 0.0);
  }
  INFO("smallest r " << min_r << " m, peak pressure " << peak_p / 1e9 << " GPa (axis rows " << axis_peak_p / 1e9 << ")");
  CHECK(non_finite_field(sim) == "");
  CHECK(min_r >= 0.0);
  // A sanity bound that the compression did reach the axis, not a reference: measured, the
  // body's peak pressure is ρ0·c0·V (11.26 GPa against 11.22) and the axis rows' 8.0 GPa, low as
  // the axis rows read in the flyer plate (docs/accuracy.md).
  const MaterialDesc& m = sim.scene().materials.at(0);
  CHECK(axis_peak_p > 0.5 * m.density * m.eos.c0 * V);
}
