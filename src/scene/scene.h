// SceneDesc: the fully validated description of a run, read from a JSON scene file.
//
// Plain structs only; SI units throughout. docs/scene.md lists every key with its default.
// Parsing is strict: a key the program does not read is an error, and every value read (or
// the default used) is written to the resolved scene, DIR/scene.json.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "io/render_request.h"
#include "io/snapshot.h"

namespace csph {

struct EosDesc {
  std::string type = "mie_gruneisen";
  double c0 = 0.0;      // bulk sound speed, m/s
  double s = 0.0;       // Hugoniot slope Us = c0 + s·up
  double gamma0 = 0.0;  // Grüneisen coefficient
};

struct StrengthDesc {
  std::string type = "elastic";  // "elastic" | "von_mises_power_law" | "johnson_cook" | "none" (fluid)
  double yield_stress = 0.0;     // Y0, Pa
  double hardening_modulus = 0.0;   // A, Pa   (σ_y = Y0 + A·ε̄pⁿ)
  double hardening_exponent = 1.0;  // n
  // johnson_cook: σ_y = (A + B ε̄pⁿ)(1 + C ln ε̇*)(1 − T*ᵐ)
  double jc_A = 0.0, jc_B = 0.0, jc_n = 1.0, jc_C = 0.0, jc_m = 1.0;  // Pa, Pa, 1, 1, 1
  double reference_strain_rate = 1.0;  // ε̇0, 1/s
  double room_temperature = 293.0;     // T_room (and the initial temperature), K
  double melt_temperature = 0.0;       // T_melt, K
  std::string rate_measure = "total";  // ε̇ of ε̇*: "total" (sqrt(2/3 D':D')) | "plastic" (dε̄p/dt)
  std::string rate_form = "log";       // "log": 1 + C ln ε̇* (JC 1983) | "power": (1 + ε̇*)^C (Børvik 2001)
};

struct FractureDesc {
  std::string type = "none";  // "none" | "pmin" | "johnson_cook" (damage; with "pmin" also P_min)
  std::optional<double> pmin;  // Pa (negative: tension); required by "pmin", optional with "johnson_cook"
  bool failed_keeps_deviatoric = false;
  bool failed_keeps_tension = false;
  double debris_min_density = 0.0;  // ρ/ρ0 below which a failed particle's density is not let fall (0: none)
  // johnson_cook: ε_f = (D1 + D2 exp(D3 σ*))(1 + D4 ln ε̇*)(1 + D5 T*) (material/damage.h)
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;
  double reference_strain_rate = 1.0;  // ε̇0 of ε̇*, 1/s (default: the Johnson–Cook strength's)
  std::string rate_form = "log";       // "log" | "power" (default: the Johnson–Cook strength's)
  double min_failure_strain = 0.0;     // floor of ε_f (LS-DYNA's EFMIN)
  std::optional<double> max_triaxiality;  // σ* used in ε_f capped at it (default: none)
  double critical_damage = 0.0;        // D_c: flow stress × (1 − D_c·D) (Børvik 2001's coupling; 0: uncoupled)
  std::optional<double> nonlocal_radius;  // m: D grows by the plastic strain increment averaged over
                                          // this radius (physics/nonlocal_average.h); default: local
};

struct MaterialDesc {
  std::string name;
  double density = 0.0;         // ρ0, kg/m³
  double shear_modulus = 0.0;   // G, Pa
  double youngs_modulus = 0.0;  // E, Pa (contact stiffness, bar speed)
  double specific_heat = 0.0;   // c_p, J/(kg K) (temperature from plastic work; Johnson–Cook)
  double taylor_quinney = 0.9;  // χ: share of plastic work turned into heat
  EosDesc eos;
  StrengthDesc strength;
  FractureDesc fracture;
};

// A rod's nose: the cylinder's end shaped (its length counts in the rod's length).
struct NoseDesc {
  std::string type = "flat";  // "flat" (a plain cylinder) | "conical" | "ogive" | "hemispherical"
  double length = 0.0;        // along z (y), m: given (conical) or from the radius (ogive, hemispherical)
  double crh = 0.0;           // ogive: calibre-radius-head ψ, ogive radius R = ψ·2a (tangent ogive)
  std::string end = "-z";     // "+z" | "-z": the end carrying the nose (the second coordinate's sign)
};

struct ShapeDesc {
  std::string type;  // "cylinder" (alias "rod"), "sphere", "plate" (alias "disc"), "box", "tube", "polygon"
  double radius = 0.0;     // cylinder, sphere, plate
  double length = 0.0;     // cylinder (nose included), tube, along z (y)
  double thickness = 0.0;  // plate, along z (y)
  Vec2 center{0.0, 0.0};   // cylinder, sphere, plate, tube
  Vec2 min{0.0, 0.0}, max{0.0, 0.0};  // box corners in the meridian plane
  std::string layout = "polar";        // sphere: "polar" (concentric arcs) | "lattice"
  NoseDesc nose;                       // cylinder
  double inner_radius = 0.0, outer_radius = 0.0;  // tube (plane strain: the walls' distances from center)
  std::vector<Vec2> points;            // polygon vertices (r, z) or (x, y), counter-clockwise or not
};

struct BoundaryDesc {
  std::string type;       // "clamped_rim" (plate) | "prescribed_velocity" (a grip)
  double width = 0.0;     // clamped_rim: radial width held fixed, m
  // prescribed_velocity: the body's particles in the meridian-plane box [rmin, rmax] × [zmin, zmax]
  // (x, y in plane strain) move at `velocity` for the whole run, whatever the forces on them.
  std::array<double, 4> region{0, 0, 0, 0};
  Vec2 velocity{0.0, 0.0};
};

struct BodyDesc {
  std::string name;
  std::string material;
  int material_index = -1;
  ShapeDesc shape;
  Vec2 velocity{0.0, 0.0};
  std::vector<BoundaryDesc> boundaries;
};

struct ProbeDesc {
  std::string name;
  Vec2 position{0.0, 0.0};
  int body = -1;  // restrict to one body (index), or -1: nearest particle of any body
};

// A rigid planar wall (frictionless unless `friction` > 0): particles may not cross the plane through `point` with
// outward unit normal `normal` (pointing into the half-space the bodies occupy).
//   method "mirror" (default): ghost particles, each the mirror image of a real particle within
//     the kernel's reach of the plane (velocity and shear stress reflected), enter the continuum
//     sums, so the plane is a symmetry plane: the same problem as two mirror-image bodies meeting
//     there (tests/cases/wall_test.cpp), tension included: a body does not rebound from it (use
//     "projection" for that); a particle that crosses the plane is reflected back.
//   method "projection": the kernel is cut at the plane; a particle is held half its spacing off
//     it and loses its velocity and acceleration into it (the kinetic energy taken is tallied);
//     with friction μ > 0 also tangential velocity and acceleration up to μ times those normal
//     changes (Coulomb, sticking when the bound allows; Simulation::apply_walls).
struct WallDesc {
  std::string name;
  Vec2 point{0.0, 0.0};
  Vec2 normal{0.0, 1.0};
  std::string method = "mirror";  // "mirror" | "projection"
  double friction = 0.0;          // Coulomb μ (default contact.friction); "projection" only
};

struct ContactDesc {
  std::string method = "csph";      // "csph" | "rsph" | "none"
  std::string formulation = "signed_gap";  // "paper" (Eqs. 16, 21, 24) | "signed_gap" | "colour_potential" (contact.h)
  std::string boundary_search = "near";  // colour sums: "near" (within reach of another body) | "all"
  double boundary_threshold = 0.99; // s_b: colour sum below it marks a boundary particle (paper: 0.88)
  double critical_angle_deg = 70.0; // θc of Eq. 22
  std::string stiffness_coefficient = "p_wave"; // Eq. 16 λ2 term: "youngs" E*, "p_wave" (ρc²)*, or "none" (paper: youngs)
  std::string colour_volume = "smaller";  // Eq. 19 V_j: "smaller" of the two | "mass_density" | "spacing_squared" (paper)
  double penalty_scale = 1.0;       // multiplies both terms of Eq. 16
  std::string damping = "paper";    // Eq. 16 rate term: "paper" (signed, total ≥ 0) | "approach_only"
  double friction = 0.0;            // Coulomb μ body–body, and the walls' default (0: the paper)
  std::string debris = "boundary";  // failed particles near another body: "boundary" (always flagged) | "colour"
};

// An accuracy check: a metric of the finished run against a reference value with its source
// (src/run/checks.h evaluates it into summary.json "checks"; docs/scene.md lists the metrics).
struct CheckDesc {
  std::string name;
  std::string metric;     // contact_duration_s, mean_contact_force_N, final_mean_velocity_mps,
                          // history_mean, first_crossing_s, residual_velocity_mps, perforated, ... (src/run/checks.h)
  std::optional<double> reference;  // absent: the value is reported, with no error
  std::string source;     // where the reference comes from (or what the value is, without one)
  std::optional<double> tolerance;  // relative; absent: the check reports, never fails
  std::string body;       // final_mean_velocity_mps, residual_velocity_mps, perforated: the projectile
  std::string target;     // perforated (required), residual_velocity_mps (optional): the target body
  std::string column;     // history_mean, first_crossing_s: a history.csv column
  Vec2 window_s{0.0, 0.0};  // history_mean: [t0, t1], s
  double level = 0.0;       // first_crossing_s: the value crossed
};

struct OutputDesc {
  double history_interval_s = 0.0;
  double frame_interval_s = 0.0;
  std::vector<std::string> fields;  // empty = all registered fields
  RenderRequest render;
  long checkpoint_every_steps = 0;
};

// The preset a scene without a "preset" key runs: the one the validation matrix recommends, the
// smallest worst-case error at no more than twice the paper preset's cost (docs/accuracy.md;
// docs/validation_matrix.md: "robust", healthy in all 8 cases, worst error 45.8 % on the flyer
// plate's axis, at 1.01x the paper's particle-steps).
inline constexpr const char* kDefaultPreset = "robust";

// The largest time.cfl the reader accepts: the measured stability limit of the CFL factor
// (docs/stability.md, "Time step: the CFL limit"; bisected on configs/rod_impact.json at
// h = 0.2 mm over 20 µs: 1.625 completes with the energy balance within 0.15 %, 1.75 errs 1.2 %
// and grows, 1.8125 goes unstable). tests/cases/stability_test.cpp runs 0.9 of it.
inline constexpr double kMaxCfl = 1.625;

struct SceneDesc {
  std::string file;  // path it was read from (for messages)
  std::string preset;  // the numerical preset its defaults came from (preset_options)
  std::string name;
  std::string description;
  Geometry geometry = Geometry::axisymmetric;

  // resolution
  double h = 0.0;    // smoothing length, m
  double nph = 0.0;  // particles per smoothing length: spacing d0 = h / nph
  std::string mass = "volume";  // "volume": m = ρ0 V;  "eq13": paper Eq. 13

  // kernel
  std::string kernel = "gaussian_ring";  // | "cubic_spline" | "wendland_c2" (plane strain: not the ring)
  double kernel_cutoff = 2.0;             // Gaussian cut-off radius in units of h
  std::string gradient_correction = "none";  // "none" (paper) | "normalized" (see continuum.h)
  std::string axis_correction = "none";      // ring kernel: "none" (paper) | "uniform_stress" (continuum.h)

  // time
  double end_s = 0.0;
  std::optional<double> dt_s;  // fixed step, or
  double cfl = 0.3;            // CFL factor when dt_s is absent
  long max_steps = 0;          // 0: unlimited
  // time.end_after_perforation_s: the run ends this long after every projectile–target pair of
  // the checks has perforated with no contact active (the checks' verdicts are then settled);
  // absent: the run goes to end_s.
  std::optional<double> end_after_perforation_s;

  // artificial viscosity (Monaghan & Gingold)
  double visc_alpha = 1.0;
  double visc_beta = 1.0;
  std::string visc_shear_correction = "none";  // "none" (paper) | "balsara" (ContinuumParams::balsara)
  // Between failed particles: "balsara" (Balsara's factor on the failed ones whatever
  // shear_correction says: failed material carries no viscous shear) | "none" (as intact)
  std::string visc_failed_shear_correction = "balsara";
  // artificial stress (Monaghan 2000; ContinuumParams::art_epsilon): 0 = off (the paper)
  double art_epsilon = 0.0;
  double art_exponent = 4.0;

  int threads = 0;  // 0: OpenMP default

  ContactDesc contact;
  std::vector<MaterialDesc> materials;
  std::vector<BodyDesc> bodies;
  std::vector<ProbeDesc> probes;
  std::vector<WallDesc> walls;
  std::vector<CheckDesc> checks;
  OutputDesc output;

  nlohmann::json resolved;  // the scene as run, every default filled in
  // Warnings about the input itself (input_warnings): printed when a run starts, kept in its
  // summary.json's warnings.
  std::vector<std::string> input_warnings;

  double spacing() const { return h / nph; }
};

// The numerical presets ("paper", "accurate", "fast") and the options each sets, as scene JSON
// (kernel, viscosity, contact.formulation, time.cfl) for the given geometry.
const std::vector<std::string>& preset_names();
nlohmann::json preset_options(const std::string& preset, bool axisymmetric);

// Reads and validates a scene file; `overrides` are "--set key.path=JSON" assignments.
// Throws SceneError with a message naming the file, the key and what was expected.
SceneDesc load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
SceneDesc parse_scene(const nlohmann::json& doc, const std::string& file);
// What in a valid scene is likely not what its author meant (parse_scene fills
// SceneDesc::input_warnings with them): a Johnson–Cook failure strain that goes negative within
// the triaxiality or strain-rate range the scene can reach.
std::vector<std::string> input_warnings(const SceneDesc& sc);

}  // namespace csph
