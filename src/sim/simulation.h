// Simulation: a ParticleSet and the modules its scene asks for, advanced in time.
//
// The time integrator is a kick–drift–kick leapfrog (velocity Verlet) with one rate evaluation
// per step: half kick of every evolved variable (v, ρ, e, S) with the old rates, drift of the
// positions with the half-step velocity, a predicted end-of-step state, rates at that state,
// then the second half kick. It is second order, time-reversible for the conservative part,
// conserves linear momentum exactly (the pair forces are antisymmetric), and costs one pair
// loop a step — the cheapest scheme with these properties, which matters when the paper's fixed
// 1 ns step makes runs tens of thousands of steps long.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/particles.h"
#include "io/checkpoint.h"
#include "material/body_model.h"
#include "neighbor/cell_list.h"
#include "physics/continuum.h"
#include "scene/scene.h"

namespace csph {

class Contact;

struct StepLimit {
  double dt = 0.0;
  std::string reason;  // "fixed", "sound", "viscosity", "acceleration", "contact"
  int particle = -1;   // the particle that sets it
};

// The energy balance. Every term that can move energy in or out of the bodies has its own
// figure, measured from what it is, not inferred from the balance:
//   total = kinetic + internal + contact (springs) + damped + wall − grip,
// constant but for the integrator's error and the energy a term creates: the contact's
// `contact_created()` (its work on the bodies beyond what its springs hold and its dashpot took)
// and a wall's (negative `wall`). So `total` − its initial value sees both (docs/stability.md,
// "The energy balance").
struct Energies {
  double kinetic = 0.0, internal = 0.0;
  double contact = 0.0;       // held in the penalty springs now (Contact::spring_energy)
  double damped = 0.0;        // dissipated by the contact's rate (dashpot) term and friction so far
  double contact_work = 0.0;  // the work the contact forces have taken from the bodies so far
                              // (tallied step by step from the leapfrog's kicks, exactly)
  double contact_initial = 0.0;  // the springs' energy at t = 0 (part of the initial total)
  double wall = 0.0;     // kinetic energy taken by "projection" walls so far (≥ 0; < 0: created)
  double grip = 0.0;     // work the held particles' grips (prescribed_velocity) did on the bodies
  double plastic = 0.0;  // plastic work so far (part of `internal`)
  double shear_elastic = 0.0;  // Σ V S:S/(4G): recoverable deviatoric strain energy (part of `internal`)
  double total() const { return kinetic + internal + contact + damped + wall - grip; }
  // The same with the contact's tallied work in place of its springs and dashpot: constant but
  // for the integrator's error (total() − closed_total() = contact_created()).
  double closed_total() const { return kinetic + internal + contact_initial + contact_work + wall - grip; }
  // The energy the contact has made (> 0) or lost without its dashpot (< 0), J.
  double contact_created() const { return contact - contact_initial + damped - contact_work; }
  // Energy created by the contact and the walls (their positive parts), J: what warns.
  double created() const { return std::max(0.0, contact_created()) + std::max(0.0, -wall); }
};

struct Instability {
  long step;
  double time;
  int particle;
  std::string what;
};

class Simulation {
 public:
  explicit Simulation(SceneDesc scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const SceneDesc& scene() const { return scene_; }
  const ParticleSet& particles() const { return ps_; }
  ParticleSet& particles() { return ps_; }
  const std::vector<BodyModel>& body_models() const { return models_; }
  double time() const { return t_; }
  long step() const { return step_; }
  const StepLimit& last_limit() const { return limit_; }
  const std::vector<std::string>& modules() const { return modules_; }
  const Contact* contact() const { return contact_.get(); }
  std::size_t neighbor_pairs() const { return nl_.pairs(); }
  // Steps whose fixed time.dt_s was above the contact's stability limit (a warning).
  long fixed_dt_over_contact() const { return fixed_dt_over_contact_; }

  // Advances one step; returns the step's limit. Never throws on instability: call check().
  const StepLimit& advance();
  // The particle a probe follows: nearest to its position at t = 0 (within its body, if named).
  int probe_particle(const ProbeDesc& p) const;
  // First non-finite or runaway particle, if any.
  std::optional<Instability> check() const;

  // Intact particles that have left their body (run health, docs/stability.md): `isolated` have
  // no neighbour of their own body within the kernel's support, `fast` move faster than
  // kFastFactor × the largest initial speed (0 if nothing moved at t = 0). Failed particles that
  // do either are fracture debris, doing what debris does: counted apart (`debris`), not escapes.
  static constexpr double kFastFactor = 3.0;
  // The largest factor time.cfl may put on the contact's own limit (Contact::stable_dt, choose_dt).
  static constexpr double kContactCfl = 0.3;
  struct Escapees {
    long isolated = 0, fast = 0, total = 0;  // intact only; total: isolated or fast (once each)
    long debris = 0;                         // failed particles isolated or fast
    double speed_limit = 0.0;                // m/s
  };
  Escapees escapees() const;
  // Particles held by a boundary condition (clamped or prescribed_velocity).
  std::size_t held_particles() const { return std::size_t(std::count(ps_.fixed.begin(), ps_.fixed.end(), 1)); }
  // Ghost (mirror) particles of the walls at the last evaluation.
  std::size_t ghost_particles() const { return ghost_parent_.size(); }

  // Checkpoints: the complete state — every particle array, time, step, the integrator's
  // tallies and the positions the neighbour list was built at (so a restored run rebuilds the
  // same list and continues bit-identically). restore_state expects a Simulation constructed
  // from the same scene; it throws CheckpointError when the checkpoint does not fit it.
  void save_state(CheckpointData& ck) const;
  void restore_state(const CheckpointData& ck);

  Energies energies() const;
  double momentum_z() const;      // Σ m v_z, kg·m/s
  double abs_momentum_z() const;  // Σ |m v_z|

  // Time spent in each phase since start, seconds (for benchmarks).
  struct Timers {
    double neighbors = 0, material = 0, continuum = 0, contact = 0, update = 0;
  };
  const Timers& timers() const { return timers_; }

  // Memory the simulation holds, bytes (allocated capacities; benchmarks): the particle store
  // (with the walls' ghost copy), the neighbour lists and cell lists, the contact's data, and
  // the integrator's half-step and start-of-step copies. Transient buffers of one evaluation
  // (the pair loops' per-particle tables) are not counted: peak RSS has them.
  struct MemoryUse {
    std::size_t particles = 0, neighbor_lists = 0, contact = 0, integrator = 0;
    std::size_t total() const { return particles + neighbor_lists + contact + integrator; }
  };
  MemoryUse memory_use() const;

  // What the continuum pair loop reads (benchmarks count its pairs): the particles and list it
  // sums over (with mirror walls, the real particles and their ghosts), and its parameters.
  const ParticleSet& continuum_particles() const { return ghosts_ ? with_ghosts_ : ps_; }
  const NeighborList& continuum_list() const { return ghosts_ ? ghost_list_ : nl_; }
  const ContinuumParams& continuum_params() const { return continuum_; }
  // Rebuilds the lists at the current positions, as a step does once the skin is used up
  // (benchmarks time it). The sums do not change: the list keeps every pair within reach.
  void rebuild_neighbors();

 private:
  void evaluate();          // neighbours, material state, rates at the current state
  // EOS (P, c) at the current state; fracture is decided (and set for good) only at the end of
  // a step (`end_of_step`), never at the predicted state.
  void update_material(bool end_of_step);
  void build_neighbors(const std::vector<Vec2>& x);  // the lists, from positions x
  void refresh_ghosts();    // ghost state from their parents (mirror walls)
  void floor_debris_density(const BodyModel& bm, int i);
  void mirror_point(const WallDesc& w, Vec2& x) const;
  // The hardening curve of particle i this step (Johnson–Cook: at its rate and temperature).
  PowerLawHardening hardening_of(const BodyModel& bm, int i) const;
  StepLimit choose_dt() const;
  void check_restored_state() const;  // CheckpointError if a restored value cannot be run
  void apply_boundary_conditions();

  SceneDesc scene_;
  ParticleSet ps_;
  std::vector<BodyModel> models_;
  std::vector<std::string> modules_;
  ContinuumParams continuum_;
  CellList cells_;
  NeighborList nl_;
  NeighborFilter filter_;
  double skin_ = 0.0;              // Verlet skin of the neighbour list, m
  std::vector<Vec2> x_at_build_;   // positions when the list was built
  std::unique_ptr<Contact> contact_;
  StepLimit limit_;
  double t_ = 0.0;
  long step_ = 0;
  double max_initial_speed_ = 0.0;
  double damped_energy_ = 0.0;
  double contact_work_ = 0.0;         // Σ over steps of −∫ F_contact·v dt, J
  std::vector<Vec2> v_old_;           // v at the start of the step (contact work)
  std::vector<Vec2> contact_force_old_;  // the contact forces of the step's start
  double contact_power_ = 0.0;        // the rate term's dissipation at the current state, W
  mutable long fixed_dt_over_contact_ = 0;  // steps whose fixed dt exceeded Contact::stable_dt
  double plastic_work_ = 0.0;
  double wall_energy_ = 0.0;
  double grip_work_ = 0.0;   // Σ over steps of the grips' work on the bodies, J
  double spring_energy0_ = 0.0;  // the contact springs' energy at t = 0 (bodies placed overlapping)
  double grip_power_ = 0.0;  // the grips' power at the last evaluation, W
  bool any_jc_ = false;
  long eos_beyond_ = 0;  // particles past the EOS's valid range at the last material update
  // Mirror walls: ghost particles (in `with_ghosts_`, after the real ones) and their list.
  bool ghosts_ = false;
  std::vector<int> ghost_parent_, ghost_wall_;
  ParticleSet with_ghosts_;
  CellList ghost_cells_;
  NeighborList ghost_list_;
  bool need_real_list_ = true;  // the real-particle list nl_ (contact, or no ghosts)
  void apply_walls();
  Timers timers_;
  // half-step state
  std::vector<Vec2> vh_;
  std::vector<double> rhoh_, eh_;
  std::vector<Sym4> Sh_;
  // Nonlocal damage (fracture.nonlocal_radius): the step's Δε̄p and ε_f of each particle, averaged
  // and applied after the return (apply_nonlocal_damage), over a cell list of its own radius.
  bool any_nonlocal_ = false;
  std::vector<double> dep_, ef_, nonlocal_radius_, dep_avg_, volume_;
  std::vector<int> nonlocal_targets_;
  std::vector<unsigned char> intact_;
  CellList nonlocal_cells_;
  void apply_nonlocal_damage();
  // D += dD, bounded at 1: a particle fails at D = 1 and stays failed (its D no longer grows, so
  // a failure strain near its floor cannot drive D to 1e9 and the colour bar with it).
  void add_damage(int i, double dD) {
    ps_.damage[i] = std::min(1.0, ps_.damage[i] + dD);
    if (ps_.damage[i] >= 1.0) ps_.failed[i] = 1;
  }
};

}  // namespace csph
