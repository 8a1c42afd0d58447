// Simulation: module set-up from the scene, rate evaluation and the leapfrog step.
#include "sim/simulation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/ordered_sum.h"
#include "physics/contact.h"
#include "physics/friction.h"
#include "physics/nonlocal_average.h"
#include "scene/build.h"
#include "scene/laws.h"

namespace csph {

namespace {

double now() { return omp_get_wtime(); }

}  // namespace

Simulation::Simulation(SceneDesc scene) : scene_(std::move(scene)) {
  if (scene_.threads > 0) omp_set_num_threads(scene_.threads);
  ps_ = build_particles(scene_);

  // Materials per body; each module is added only if some body needs it.
  bool any_strength = false, any_plastic = false, any_fracture = false, any_damage = false;
  for (const auto& b : scene_.bodies) {
    const MaterialDesc& m = scene_.materials[b.material_index];
    BodyModel bm;
    bm.eos = MieGruneisen{m.density, m.eos.c0, m.eos.s, m.eos.gamma0};
    bm.rho0 = m.density;
    bm.G = m.shear_modulus;
    bm.E = m.youngs_modulus > 0.0 ? m.youngs_modulus
                                  : 9.0 * m.density * m.eos.c0 * m.eos.c0 * m.shear_modulus /
                                        (3.0 * m.density * m.eos.c0 * m.eos.c0 + m.shear_modulus);
    bm.strength = m.strength.type != "none";
    bm.plastic = m.strength.type == "von_mises_power_law" || m.strength.type == "johnson_cook";
    bm.hardening = {m.strength.yield_stress, m.strength.hardening_modulus,
                    m.strength.hardening_exponent};
    if (m.strength.type == "johnson_cook") {
      const StrengthDesc& st = m.strength;
      bm.johnson_cook = true;
      bm.jc = JohnsonCook{st.jc_A, st.jc_B, st.jc_n, st.jc_C, st.jc_m,
                          st.reference_strain_rate, st.room_temperature, st.melt_temperature};
      bm.jc.power_rate = st.rate_form == "power";
      bm.jc_plastic_rate = st.rate_measure == "plastic";
      bm.specific_heat = m.specific_heat;
      bm.taylor_quinney = m.taylor_quinney;
      any_jc_ = true;
    }
    bm.fracture = m.fracture.type != "none";
    bm.fracture_pmin = m.fracture.pmin.has_value();
    bm.pmin = m.fracture.pmin.value_or(0.0);
    if (m.fracture.type == "johnson_cook") {
      const FractureDesc& f = m.fracture;
      bm.damage = true;
      bm.jcd = JohnsonCookDamage{f.D1, f.D2, f.D3, f.D4, f.D5, f.reference_strain_rate, f.rate_form == "power",
                                 f.min_failure_strain};
      bm.jcd_coupling = f.critical_damage;
      if (f.max_triaxiality) bm.jcd.max_triaxiality = *f.max_triaxiality;
      bm.jcd_nonlocal_radius = f.nonlocal_radius.value_or(0.0);
      any_nonlocal_ = any_nonlocal_ || bm.jcd_nonlocal_radius > 0.0;
      any_damage = true;
    }
    bm.failed_keeps_deviatoric = m.fracture.failed_keeps_deviatoric;
    bm.failed_keeps_tension = m.fracture.failed_keeps_tension;
    bm.debris_rho_min = m.fracture.debris_min_density * m.density;
    any_strength |= bm.strength;
    any_plastic |= bm.plastic;
    any_fracture |= bm.fracture_pmin;
    models_.push_back(bm);
  }

  continuum_.geometry = scene_.geometry;
  continuum_.kernel = kernel_type_from_name(scene_.kernel);
  continuum_.h = scene_.h;
  continuum_.cutoff = scene_.kernel_cutoff;
  continuum_.alpha = scene_.visc_alpha;
  continuum_.beta = scene_.visc_beta;
  continuum_.balsara = scene_.visc_shear_correction == "balsara";
  continuum_.balsara_failed = scene_.visc_failed_shear_correction == "balsara";
  continuum_.art_epsilon = scene_.art_epsilon;
  continuum_.art_exponent = scene_.art_exponent;
  continuum_.art_spacing = scene_.h / scene_.nph;
  continuum_.energy = true;
  continuum_.correct_gradient = scene_.gradient_correction == "normalized";
  continuum_.axis_correction = scene_.axis_correction == "uniform_stress" && continuum_.kernel == KernelType::gaussian_ring;

  const bool axi = scene_.geometry == Geometry::axisymmetric;
  filter_.include_self = axi;  // the ring kernel's self term; the area form's self image
  const bool multi = scene_.bodies.size() > 1;
  filter_.same_body_only = scene_.contact.method != "rsph";
  skin_ = 0.1 * scene_.h;

  if (!axi) modules_.push_back(std::string("continuum_") + to_string(continuum_.kernel));
  else if (area_weighted(continuum_)) modules_.push_back(std::string("continuum_area_weighted_") + to_string(continuum_.kernel));
  else modules_.push_back("continuum_ring_kernel");
  if (continuum_.correct_gradient) modules_.push_back("gradient_correction");
  if (continuum_.axis_correction) modules_.push_back("axis_correction");
  if (continuum_.art_epsilon > 0.0) modules_.push_back("artificial_stress");
  modules_.push_back("eos_mie_gruneisen");
  if (any_strength) modules_.push_back("elasticity_jaumann");
  if (any_plastic) modules_.push_back("plasticity_von_mises");
  if (any_jc_) modules_.push_back("strength_johnson_cook");
  if (any_jc_) modules_.push_back("temperature_plastic_heating");
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    const BodyModel& bm = models_[ps_.body[i]];
    ps_.temperature[i] = bm.johnson_cook ? bm.jc.T_room : 0.0;
  }
  if (any_fracture) modules_.push_back("fracture_pmin");
  if (any_damage) modules_.push_back("fracture_johnson_cook");
  if (any_nonlocal_) {
    modules_.push_back("damage_nonlocal");
    for (const BodyModel& bm : models_) nonlocal_radius_.push_back(bm.jcd_nonlocal_radius);
  }
  if (scene_.visc_alpha > 0.0 || scene_.visc_beta > 0.0) modules_.push_back("artificial_viscosity");
  modules_.push_back("energy_equation");
  if (multi && scene_.contact.method == "csph") {
    contact_ = std::make_unique<Contact>(contact_setup(scene_), models_);
    modules_.push_back("contact_csph");
  } else if (multi && scene_.contact.method == "rsph") {
    modules_.push_back("contact_rsph_kernel");
  }
  for (const WallDesc& w : scene_.walls) ghosts_ = ghosts_ || w.method == "mirror";
  if (!scene_.walls.empty()) modules_.push_back(ghosts_ ? "rigid_wall_mirror" : "rigid_wall");
  need_real_list_ = !ghosts_ || contact_ != nullptr;
  bool clamped = false;
  for (std::size_t i = 0; i < ps_.size(); ++i) clamped = clamped || ps_.fixed[i];
  if (clamped) modules_.push_back("clamped_boundary");

  for (std::size_t i = 0; i < ps_.size(); ++i)
    max_initial_speed_ = std::max(max_initial_speed_, ps_.v[i].norm());

  // Paper Eq. 13: m_i = V_i Σ_j ρ_j W_ij V_j (the kernel-smoothed density times the volume).
  if (scene_.mass == "eq13") {
    cells_.build(ps_.x, kernel_support(continuum_) + skin_);
    cells_.neighbors(ps_.x, ps_.body, filter_, nl_);
    std::vector<double> vol(ps_.size()), smooth;
    ParticleSet tmp = ps_;
    for (std::size_t i = 0; i < ps_.size(); ++i) vol[i] = ps_.m[i] / ps_.rho[i];
    for (std::size_t i = 0; i < ps_.size(); ++i) tmp.m[i] = ps_.rho[i] * vol[i];
    summation_density(tmp, nl_, continuum_, smooth);  // Σ_j ρ_j V_j W_ij
    for (std::size_t i = 0; i < ps_.size(); ++i) ps_.m[i] = vol[i] * smooth[i];
  }

  evaluate();
  update_material(true);
  if (contact_) {
    contact_power_ = contact_->damping_power();
    spring_energy0_ = contact_->spring_energy();
  }
}

Simulation::~Simulation() = default;

void Simulation::update_material(bool end_of_step) {
  const int n = int(ps_.size());
  long beyond = 0;
#pragma omp parallel for schedule(static) reduction(+ : beyond)
  for (int i = 0; i < n; ++i) {
    const BodyModel& bm = models_[ps_.body[i]];
    const auto r = bm.eos.eval(ps_.rho[i], ps_.e[i]);
    if (!r.valid) ++beyond;
    double p = r.p;
    if (bm.fracture) {
      if (end_of_step && bm.fracture_pmin && p < bm.pmin) ps_.failed[i] = 1;
      if (ps_.failed[i]) {
        if (!bm.failed_keeps_tension && p < 0.0) p = 0.0;
        if (!bm.failed_keeps_deviatoric) ps_.S[i] = Sym4{};
      }
    }
    ps_.p[i] = p;
    // The longitudinal speed: the bulk's, plus the shear modulus's 4G/(3ρ) where the particle
    // carries a deviatoric stress. A failed particle that has lost it (debris) has the bulk speed
    // only: its density can fall far below ρ0 as it flies apart, and 4G/(3ρ) would then set the
    // whole run's time step (a debris particle at ρ = 3 kg/m³ read c = 1.7e5 m/s).
    const bool shear = bm.strength && !(ps_.failed[i] && !bm.failed_keeps_deviatoric);
    ps_.cs[i] = std::sqrt(r.c2 + (shear ? 4.0 * bm.G / (3.0 * ps_.rho[i]) : 0.0));
  }
  eos_beyond_ = beyond;
}

// fracture.debris_min_density (Autodyn's "minimum density factor" of its SPH solver, for debris
// only): a failed particle's continuity equation, ρ' = −ρ ∇·v, is an explicit update that
// drives ρ through zero once a lone debris particle's velocity divergence times the step passes
// 1. Its pressure is already clipped at 0 in tension, so the floor changes only the volume m/ρ
// its neighbours' sums give it, which would otherwise grow without bound.
void Simulation::floor_debris_density(const BodyModel& bm, int i) {
  if (bm.debris_rho_min > 0.0 && ps_.failed[i] && ps_.rho[i] < bm.debris_rho_min) ps_.rho[i] = bm.debris_rho_min;
}

void Simulation::mirror_point(const WallDesc& w, Vec2& x) const {
  x -= 2.0 * (x - w.point).dot(w.normal) * w.normal;
}

void Simulation::build_neighbors(const std::vector<Vec2>& x) {
  const double reach = kernel_support(continuum_) + skin_;
  if (need_real_list_) {
    cells_.build(x, reach);
    cells_.neighbors(x, ps_.body, filter_, nl_);
    if (contact_) contact_->set_candidates(ps_, cells_, x, skin_);
  }
  if (!ghosts_) return;
  // Ghosts of every particle within the kernel's reach (plus the skin) of a mirror wall: until
  // the next build no particle moves more than half the skin, so none that comes within reach
  // of the plane can be missing one.
  const int n = int(ps_.size());
  ghost_parent_.clear();
  ghost_wall_.clear();
  for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
    const WallDesc& wd = scene_.walls[w];
    if (wd.method != "mirror") continue;
    for (int i = 0; i < n; ++i)
      if ((x[i] - wd.point).dot(wd.normal) < reach) {
        ghost_parent_.push_back(i);
        ghost_wall_.push_back(int(w));
      }
  }
  with_ghosts_.resize(n + ghost_parent_.size());
  std::vector<Vec2> xa(x);
  std::vector<int> body(ps_.body);
  for (std::size_t g = 0; g < ghost_parent_.size(); ++g) {
    Vec2 p = x[ghost_parent_[g]];
    mirror_point(scene_.walls[ghost_wall_[g]], p);
    xa.push_back(p);
    body.push_back(ps_.body[ghost_parent_[g]]);
  }
  ghost_cells_.build(xa, reach);
  ghost_cells_.neighbors(xa, body, filter_, ghost_list_);
}

void Simulation::rebuild_neighbors() {
  build_neighbors(ps_.x);
  x_at_build_ = ps_.x;
}

Simulation::MemoryUse Simulation::memory_use() const {
  MemoryUse m;
  m.particles = ps_.capacity_bytes() + with_ghosts_.capacity_bytes() + capacity_bytes(ghost_parent_) +
                capacity_bytes(ghost_wall_);
  m.neighbor_lists = nl_.capacity_bytes() + ghost_list_.capacity_bytes() + cells_.capacity_bytes() +
                     ghost_cells_.capacity_bytes() + capacity_bytes(x_at_build_);
  if (contact_) m.contact = contact_->capacity_bytes() + capacity_bytes(contact_force_old_);
  m.integrator = capacity_bytes(vh_) + capacity_bytes(rhoh_) + capacity_bytes(eh_) + capacity_bytes(Sh_) +
                 capacity_bytes(v_old_) + capacity_bytes(dep_) + capacity_bytes(ef_) + capacity_bytes(dep_avg_) +
                 capacity_bytes(volume_) + capacity_bytes(nonlocal_targets_) + capacity_bytes(intact_) +
                 nonlocal_cells_.capacity_bytes();
  return m;
}

void Simulation::refresh_ghosts() {
  // Real particles first, as they are; then each ghost: its parent reflected in the wall —
  // position and velocity mirrored, the in-plane stress reflected (S' = R S Rᵀ, R = I − 2nnᵀ),
  // the scalars copied.
  const int n = int(ps_.size());
  auto copy_real = [n](auto& dst, const auto& src) { std::copy(src.begin(), src.begin() + n, dst.begin()); };
  copy_real(with_ghosts_.x, ps_.x); copy_real(with_ghosts_.v, ps_.v); copy_real(with_ghosts_.rho, ps_.rho);
  copy_real(with_ghosts_.e, ps_.e); copy_real(with_ghosts_.S, ps_.S); copy_real(with_ghosts_.m, ps_.m);
  copy_real(with_ghosts_.spacing, ps_.spacing); copy_real(with_ghosts_.body, ps_.body);
  copy_real(with_ghosts_.p, ps_.p); copy_real(with_ghosts_.cs, ps_.cs); copy_real(with_ghosts_.failed, ps_.failed);
  const int ng = int(ghost_parent_.size());
#pragma omp parallel for schedule(static)
  for (int g = 0; g < ng; ++g) {
    const int i = ghost_parent_[g], k = n + g;
    const WallDesc& w = scene_.walls[ghost_wall_[g]];
    Vec2 x = ps_.x[i];
    mirror_point(w, x);
    with_ghosts_.x[k] = x;
    const Vec2 nn = w.normal;
    with_ghosts_.v[k] = ps_.v[i] - 2.0 * ps_.v[i].dot(nn) * nn;
    // R S Rᵀ for the in-plane block [[rr, rz], [rz, zz]]; the hoop component is unchanged.
    const double a = 1.0 - 2.0 * nn[0] * nn[0], b = -2.0 * nn[0] * nn[1], d = 1.0 - 2.0 * nn[1] * nn[1];
    const Sym4& S = ps_.S[i];
    Sym4 Sg;
    Sg.rr = a * a * S.rr + 2.0 * a * b * S.rz + b * b * S.zz;
    Sg.zz = b * b * S.rr + 2.0 * b * d * S.rz + d * d * S.zz;
    Sg.rz = a * b * S.rr + (a * d + b * b) * S.rz + b * d * S.zz;
    Sg.tt = S.tt;
    with_ghosts_.S[k] = Sg;
    // A symmetry plane: the ghost always acts, so the wall carries tension as the plane between
    // two welded RSPH bodies does (a body does not rebound from it; "projection" lets go).
    // Switching ghosts off while a particle pulls away was tried: the rod on the anvil then
    // gained 9 % energy and chattered on and off the plane (tests/cases/wall_test.cpp).
    with_ghosts_.rho[k] = ps_.rho[i]; with_ghosts_.e[k] = ps_.e[i]; with_ghosts_.m[k] = ps_.m[i];
    with_ghosts_.spacing[k] = ps_.spacing[i]; with_ghosts_.body[k] = ps_.body[i];
    with_ghosts_.p[k] = ps_.p[i]; with_ghosts_.cs[k] = ps_.cs[i]; with_ghosts_.failed[k] = ps_.failed[i];
  }
}

void Simulation::evaluate() {
  double t0 = now();
  // Rebuild the neighbour list only when some particle has moved half the skin since the last
  // build (then no pair within the kernel's reach can be missing from the list).
  double drift2 = x_at_build_.size() == ps_.size() ? 0.0 : 1e300;
  if (drift2 == 0.0) {
    const int n = int(ps_.size());
#pragma omp parallel for reduction(max : drift2) schedule(static)
    for (int i = 0; i < n; ++i) drift2 = std::max(drift2, (ps_.x[i] - x_at_build_[i]).squaredNorm());
  }
  if (drift2 > 0.25 * skin_ * skin_) {
    build_neighbors(ps_.x);
    x_at_build_ = ps_.x;
    drift2 = 0.0;
  }
  cells_.set_drift(std::sqrt(drift2));
  ghost_cells_.set_drift(std::sqrt(drift2));
  double t1 = now();
  timers_.neighbors += t1 - t0;
  update_material(false);
  double t2 = now();
  timers_.material += t2 - t1;
  const int n = int(ps_.size());
  if (ghosts_) {
    // The continuum sums over the real particles and the walls' ghosts; the rates of the real
    // ones are kept.
    refresh_ghosts();
    continuum_rates(with_ghosts_, ghost_list_, continuum_);
    auto back = [n](auto& dst, const auto& src) { std::copy(src.begin(), src.begin() + n, dst.begin()); };
    back(ps_.dv, with_ghosts_.dv); back(ps_.drho, with_ghosts_.drho); back(ps_.de, with_ghosts_.de);
    back(ps_.D, with_ghosts_.D); back(ps_.spin, with_ghosts_.spin); back(ps_.mu_max, with_ghosts_.mu_max);
  } else {
    continuum_rates(ps_, nl_, continuum_);
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const BodyModel& bm = models_[ps_.body[i]];
    const bool frozen = !bm.strength || (ps_.failed[i] && !bm.failed_keeps_deviatoric);
    ps_.dS[i] = frozen ? Sym4{} : jaumann_rate(ps_.S[i], ps_.D[i], ps_.spin[i], bm.G);
  }
  double t3 = now();
  timers_.continuum += t3 - t2;
  if (contact_) {
    contact_->compute(ps_, nl_);
    timers_.contact += now() - t3;
  }
  apply_boundary_conditions();
}

void Simulation::apply_walls() {
  const int n = int(ps_.size());
  double taken = 0.0;
  for (const WallDesc& w : scene_.walls) {
    if (w.method == "mirror") {
      // The plane is a symmetry plane: a particle that crossed it is its mirror image's partner
      // coming the other way, so it is reflected back, velocity and all (no energy taken).
#pragma omp parallel for schedule(static)
      for (int i = 0; i < n; ++i) {
        const double dist = (ps_.x[i] - w.point).dot(w.normal);
        if (dist >= 0.0) continue;
        ps_.x[i] -= 2.0 * dist * w.normal;
        ps_.v[i] -= 2.0 * ps_.v[i].dot(w.normal) * w.normal;
        ps_.dv[i] -= 2.0 * ps_.dv[i].dot(w.normal) * w.normal;
      }
      continue;
    }
    // "projection": a particle closer than half its spacing to the plane is put back on that
    // distance and loses the velocity component into the wall (the wall takes the momentum and
    // that kinetic energy, which is tallied as the wall's).
    const Vec2 nn = w.normal;
    const double mu = w.friction;
    const double hdt = 0.5 * limit_.dt;  // the next step's first half-kick (the same step when dt is fixed)
    taken += ordered_sum<1, 512>(n, [&](int i, std::array<double, 1>& acc) {
      double& taken = acc[0];  // in a fixed order (core/ordered_sum.h)
      const double dist = (ps_.x[i] - w.point).dot(nn);
      const double R = 0.5 * ps_.spacing[i];
      if (dist >= R * (1.0 + 1e-9)) return;  // not touching (to round-off of the last projection)
      if (dist < R) ps_.x[i] += (R - dist) * nn;
      const double vn = ps_.v[i].dot(nn);
      double dvn = 0.0;  // the normal velocity the wall takes, m/s
      if (vn < 0.0) {
        ps_.v[i] -= vn * nn;
        dvn = -vn;
        // The kinetic energy the stop takes is that of the approach, the mid-step velocity the
        // drift and the energy equation used: a pressed particle's own kick into the wall
        // (hdt·a, from forces whose work the energy equation never booked) is not energy lost.
        const double vh = std::min(0.0, vh_[i].dot(nn));
        taken += 0.5 * ps_.m[i] * vh * vh;
      }
      // While pressed against the wall the wall holds it: drop the acceleration into the wall,
      // so that the next drift does not move it in. Else every step of contact would move it in
      // and project it out again, and the projection would take the work done on it (a rod on
      // an anvil lost 70 % of its energy at dt = 8 ns, tests/cases/wall_test.cpp).
      const double an = ps_.dv[i].dot(nn);
      double dan = 0.0;  // the normal acceleration the wall takes, m/s²
      if (an < 0.0 && vn <= 0.0) {
        ps_.dv[i] -= an * nn;
        dan = -an;
      }
      if (mu > 0.0 && (dvn > 0.0 || dan > 0.0)) {
        // Coulomb friction in impulse form (physics/friction.h, coulomb_velocity_change): the
        // wall's normal impulse this step is m·dvn now plus m·hdt·dan over the next half-kick,
        // and with each goes a tangential one of at most μ times it, stopping the slip when it
        // can (stick) and opposing it at the bound when it cannot (slide). The slip the second
        // part acts on is that of the next drift, v_t + hdt·a_t. No regularisation parameter:
        // the step's impulse is the regulariser (Moreau's time stepping).
        const Vec2 dv_now = coulomb_velocity_change(mu, dvn, tangential_part(ps_.v[i], nn));
        ps_.v[i] += dv_now;
        const Vec2 slip_next = tangential_part(ps_.v[i] + hdt * ps_.dv[i], nn);
        const Vec2 dv_next = coulomb_velocity_change(mu, hdt * dan, slip_next);
        ps_.dv[i] += dv_next / hdt;
        // The work friction takes: its velocity change times the slip it acts over, the drift
        // velocity either side of this instant (the step's mid-step velocity before, the next
        // one's after): the tangential force times the slip distance, ≥ 0. Booked with the
        // wall's (wall_J), so the energy balance closes.
        const Vec2 slip_mid = 0.5 * (tangential_part(vh_[i], nn) + slip_next + dv_next);
        taken -= ps_.m[i] * (dv_now + dv_next).dot(slip_mid);
      }
    })[0];
  }
  wall_energy_ += taken;
}

void Simulation::apply_boundary_conditions() {
  // A held particle (clamped or prescribed_velocity) keeps its velocity: the grip supplies the
  // force −m a that cancels what the body and the contact exert on it, and so does work on the
  // bodies at the rate −Σ m a·v (0 where clamped). Summed in the particles' order.
  const int n = int(ps_.size());
  double power = 0.0;
  for (int i = 0; i < n; ++i)
    if (ps_.fixed[i]) {
      power -= ps_.m[i] * ps_.dv[i].dot(ps_.v[i]);
      ps_.dv[i] = Vec2(0, 0);
    }
  grip_power_ = power;
}

StepLimit Simulation::choose_dt() const {
  if (scene_.dt_s) {
    if (contact_ && *scene_.dt_s > contact_->stable_dt()) ++fixed_dt_over_contact_;
    return {*scene_.dt_s, "fixed", -1};
  }
  const double h = scene_.h;
  StepLimit best{std::numeric_limits<double>::infinity(), "sound", -1};
  const int n = int(ps_.size());
  for (int i = 0; i < n; ++i) {
    const double c = ps_.cs[i];
    const double sound = h / (c + ps_.v[i].norm());
    // Failed particles without viscous shear (viscosity.failed_shear_correction "balsara") do not
    // set the step through the viscosity: debris closing fast had collapsed it (issue 33).
    const bool debris = continuum_.balsara_failed && ps_.failed[i];
    const double visc = debris ? std::numeric_limits<double>::infinity()
                               : h / (c + 1.2 * (scene_.visc_alpha * c + scene_.visc_beta * ps_.mu_max[i]));
    const double a = ps_.dv[i].norm();
    const double acc = a > 0.0 ? std::sqrt(h / a) : std::numeric_limits<double>::infinity();
    if (sound < best.dt) best = {sound, "sound", i};
    if (visc < best.dt) best = {visc, "viscosity", i};
    if (acc < best.dt) best = {acc, "acceleration", i};
  }
  best.dt *= scene_.cfl;
  // The penalty's own stability limit (Contact::stable_dt), from the pairs of the last evaluation
  // and those about to act. It is its damped spring's exact bound for this integrator, where
  // h/(c + |v|) lies a factor 1.6 under the measured bound (docs/stability.md), so time.cfl's
  // factor on it is capped at kContactCfl: the paper's rods at penalty_scale 30, h = 0.4 mm, with
  // contact-limited steps at 0.9 of the bound completed with 14-29 % energy error, at 0.5 with
  // 0.3-1.1 %, at 0.3 (the default CFL, so the default is unchanged) 0.03-0.35 % (paper, signed
  // gap; docs/stability.md, "A stiff penalty").
  if (contact_) {
    const double dc = contact_->stable_dt() * std::min(scene_.cfl, kContactCfl);
    if (dc < best.dt) best = {dc, "contact", contact_->stable_dt_particle()};
  }
  return best;
}

const StepLimit& Simulation::advance() {
  limit_ = choose_dt();
  const double dt = limit_.dt, hdt = 0.5 * dt;
  const int n = int(ps_.size());
  const bool axi = scene_.geometry == Geometry::axisymmetric;
  vh_.resize(n);
  rhoh_.resize(n);
  eh_.resize(n);
  Sh_.resize(n);
  if (contact_) {  // the start of the step's velocities and contact forces, for the contact work
    v_old_ = ps_.v;
    contact_force_old_ = contact_->force();
  }
  const double power_old = contact_power_, grip_power_old = grip_power_;
  double t0 = now();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    vh_[i] = ps_.v[i] + hdt * ps_.dv[i];
    rhoh_[i] = ps_.rho[i] + hdt * ps_.drho[i];
    eh_[i] = ps_.e[i] + hdt * ps_.de[i];
    Sh_[i] = ps_.S[i] + hdt * ps_.dS[i];
    ps_.x[i] += dt * vh_[i];  // a held particle's vh is its prescribed velocity (0 when clamped)
    if (axi && ps_.x[i][0] < 0.0) {  // a ring pushed through the axis comes out the other side
      ps_.x[i][0] = -ps_.x[i][0];
      vh_[i][0] = -vh_[i][0];
    }
    // predicted end-of-step state for the rate evaluation (the velocity increment of a ring that
    // came through the axis is not mirrored: mirroring it made the ±1000 m/s RSPH rods of
    // stability_test.cpp go unstable at 18.6 µs; left as it was, see docs/stability.md)
    ps_.v[i] = vh_[i] + hdt * ps_.dv[i];
    ps_.rho[i] = rhoh_[i] + hdt * ps_.drho[i];
    ps_.e[i] = eh_[i] + hdt * ps_.de[i];
    ps_.S[i] = Sh_[i] + hdt * ps_.dS[i];
    const BodyModel& bm = models_[ps_.body[i]];
    floor_debris_density(bm, i);
    // The predicted deviatoric stress is returned to the yield surface (without adding to ε̄p),
    // so the rates of a plastic step see a stress on the yield surface, not the elastic trial.
    if (bm.plastic && !(ps_.failed[i] && !bm.failed_keeps_deviatoric)) {
      double ep = ps_.plastic_strain[i];
      radial_return(ps_.S[i], ep, bm.G, hardening_of(bm, i));
    }
  }
  timers_.update += now() - t0;
  t_ += dt;
  evaluate();
  t0 = now();
  const bool tally = contact_ != nullptr;
  const std::vector<Vec2>* fc = tally ? &contact_->force() : nullptr;
  if (any_nonlocal_) {  // this step's Δε̄p and ε_f, for apply_nonlocal_damage
    dep_.assign(n, 0.0);
    ef_.assign(n, 0.0);
  }
  // The tallies in a fixed order (core/ordered_sum.h): acc[0] the plastic work, acc[1] the
  // contact forces' kick term.
  const auto [wp, wc] = ordered_sum<2, 512>(n, [&](int i, std::array<double, 2>& acc) {
    double& wp = acc[0];
    double& wc = acc[1];
    ps_.v[i] = vh_[i] + hdt * ps_.dv[i];
    // The contact forces' share of the kick's kinetic-energy change, exactly:
    // ΔKE_i = ¼ dt (v_i^n + v_i^{n+1})·(F_i^n + F_i^{n+1}) for the leapfrog's two half kicks.
    if (tally) wc += (v_old_[i] + ps_.v[i]).dot(contact_force_old_[i] + (*fc)[i]);
    ps_.rho[i] = rhoh_[i] + hdt * ps_.drho[i];
    ps_.e[i] = eh_[i] + hdt * ps_.de[i];
    ps_.S[i] = Sh_[i] + hdt * ps_.dS[i];
    const BodyModel& bm = models_[ps_.body[i]];
    floor_debris_density(bm, i);
    if (bm.plastic && !(ps_.failed[i] && !bm.failed_keeps_deviatoric)) {
      const double ep0 = ps_.plastic_strain[i];
      const PowerLawHardening hl = hardening_of(bm, i);
      if (radial_return(ps_.S[i], ps_.plastic_strain[i], bm.G, hl).yielded) {
        const double dep = ps_.plastic_strain[i] - ep0;
        const double sy = hl.yield(ps_.plastic_strain[i]);
        // Plastic work σ_y·Δε̄p·V (it is already in e through σ:D; tallied for the balance).
        wp += sy * dep * ps_.m[i] / ps_.rho[i];
        // Johnson–Cook: the share χ of the plastic work per unit mass heats the particle.
        if (bm.johnson_cook) ps_.temperature[i] += bm.taylor_quinney * sy * dep / (ps_.rho[i] * bm.specific_heat);
        // Johnson–Cook damage, at the triaxiality of the returned stress and the pressure of
        // the step's rate evaluation; failure (D ≥ 1) takes the stress away in update_material.
        if (bm.damage) {
          const double rate = bm.jc_plastic_rate ? dep / dt : equivalent_strain_rate(ps_.D[i]);
          const double ts = bm.johnson_cook ? bm.jc.homologous(ps_.temperature[i]) : 0.0;
          const double ef = bm.jcd.failure_strain(triaxiality(ps_.p[i], ps_.S[i]), rate, ts);
          if (bm.jcd_nonlocal_radius > 0.0) {  // averaged over the neighbourhood once all have returned
            dep_[i] = dep;
            ef_[i] = ef;
          } else {
            add_damage(i, dep / ef);
          }
        }
        if (bm.jc_plastic_rate) ps_.plastic_rate[i] = dep / dt;
      } else if (bm.jc_plastic_rate) {
        ps_.plastic_rate[i] = 0.0;
      }
    }
  });
  plastic_work_ += wp;
  contact_work_ -= 0.25 * dt * wc;
  if (any_nonlocal_) apply_nonlocal_damage();
  if (!scene_.walls.empty()) apply_walls();
  update_material(true);
  timers_.update += now() - t0;
  if (contact_) {
    contact_power_ = contact_->damping_power();
    damped_energy_ += hdt * (power_old + contact_power_);
  }
  grip_work_ += hdt * (grip_power_old + grip_power_);  // the trapezoid of the two evaluations
  ++step_;
  return limit_;
}

// Nonlocal damage: each intact particle that flowed this step gains ΔD = Δε̄p_avg / ε_f, its own
// ε_f and the average of the step's Δε̄p over the intact particles of its body within R (the
// elastic ones adding 0; physics/nonlocal_average.h). A band narrower than R then needs more
// strain to fail than the law's ε_f, in proportion to R over its width: the strain to cut a
// band of 2h grows as h falls, so the displacement across it, and the work, do not fall with h.
// Only flowing particles gain damage (the average does not spread it into elastic ones), and
// failed particles are left out of the average (they no longer flow). Every ΔD is formed before
// any is applied, so the result does not depend on the particles' order or the threads.
void Simulation::apply_nonlocal_damage() {
  const int n = int(ps_.size());
  nonlocal_targets_.clear();
  for (int i = 0; i < n; ++i)
    if (dep_[i] > 0.0 && !ps_.failed[i] && models_[ps_.body[i]].jcd_nonlocal_radius > 0.0)
      nonlocal_targets_.push_back(i);
  if (nonlocal_targets_.empty()) return;
  double rmax = 0.0;
  for (double r : nonlocal_radius_) rmax = std::max(rmax, r);
  intact_.resize(n);
  volume_.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    intact_[i] = !ps_.failed[i];
    volume_[i] = ps_.m[i] / ps_.rho[i];
  }
  // Cells of R/2: the search visits 5 × 5 cells, 25 (R/2)² = 6.25 R², against 9 R² with cells
  // of R, for the disc's π R².
  nonlocal_cells_.build(ps_.x, 0.5 * rmax);
  nonlocal_average(nonlocal_cells_, ps_.x, ps_.body, volume_, intact_, dep_, nonlocal_radius_,
                   nonlocal_targets_, dep_avg_);
  for (std::size_t k = 0; k < nonlocal_targets_.size(); ++k) {
    const int i = nonlocal_targets_[k];
    add_damage(i, dep_avg_[k] / ef_[i]);
  }
}

PowerLawHardening Simulation::hardening_of(const BodyModel& bm, int i) const {
  PowerLawHardening hl = bm.hardening;
  if (bm.johnson_cook) {
    const double rate = bm.jc_plastic_rate ? ps_.plastic_rate[i] : equivalent_strain_rate(ps_.D[i]);
    hl = bm.jc.at(rate, ps_.temperature[i]);
  }
  // Coupled damage (fracture.critical_damage D_c > 0): the flow stress is (1 − D_c·D) times
  // the undamaged one, as in the damage of Børvik et al. (2001) with their D = D_c·D here.
  if (bm.damage && bm.jcd_coupling > 0.0) {
    const double f = 1.0 - bm.jcd_coupling * std::min(ps_.damage[i], 1.0);
    hl = {hl.Y0 * f, hl.A * f, hl.n};
  }
  return hl;
}

int Simulation::probe_particle(const ProbeDesc& p) const {
  int best = -1;
  double bd = 1e300;
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    if (p.body >= 0 && ps_.body[i] != p.body) continue;
    const double d = (ps_.x[i] - p.position).squaredNorm();
    if (d < bd) {
      bd = d;
      best = int(i);
    }
  }
  return best;
}

std::optional<Instability> Simulation::check() const {
  const int n = int(ps_.size());
  double cmax = 0.0;
  for (const auto& m : models_) cmax = std::max(cmax, m.eos.c0 + std::sqrt(4.0 * m.G / (3.0 * m.rho0)));
  const double vmax = 10.0 * (max_initial_speed_ + cmax);
  for (int i = 0; i < n; ++i) {
    const bool finite = std::isfinite(ps_.x[i][0]) && std::isfinite(ps_.x[i][1]) &&
                        std::isfinite(ps_.v[i][0]) && std::isfinite(ps_.v[i][1]) &&
                        std::isfinite(ps_.rho[i]) && std::isfinite(ps_.e[i]) &&
                        std::isfinite(ps_.p[i]);
    if (!finite) return Instability{step_, t_, i, "a field became NaN or infinite"};
    if (!(ps_.rho[i] > 0.0))
      return Instability{step_, t_, i,
                         ps_.failed[i] ? "density fell to zero or below (a failed particle: debris; "
                                         "fracture.debris_min_density holds it up)"
                                       : "density fell to zero or below"};
    if (eos_beyond_ > 0 && !models_[ps_.body[i]].eos.eval(ps_.rho[i], ps_.e[i]).valid)
      return Instability{step_, t_, i,
                         "compressed past the Mie-Gruneisen Hugoniot's limit (1 - (S-1) mu <= 0.05, "
                         "rho/rho0 = " + std::to_string(ps_.rho[i] / models_[ps_.body[i]].rho0) +
                         "), where the EOS has no meaning"};
    if (ps_.v[i].norm() > vmax)
      return Instability{step_, t_, i, "speed exceeded 10x (impact speed + sound speed)"};
  }
  return std::nullopt;
}

Simulation::Escapees Simulation::escapees() const {
  Escapees r;
  r.speed_limit = kFastFactor * max_initial_speed_;
  const NeighborList& nl = ghosts_ ? ghost_list_ : nl_;
  const ParticleSet& ps = ghosts_ ? with_ghosts_ : ps_;  // positions as the list knows them
  const int n = int(ps_.size());
  const double rc2 = kernel_support(continuum_) * kernel_support(continuum_);
  long iso = 0, fast = 0, total = 0, debris = 0;
#pragma omp parallel for schedule(static) reduction(+ : iso, fast, total, debris)
  for (int i = 0; i < n; ++i) {
    bool alone = true;
    for (int k = nl.offset[i]; k < nl.offset[i + 1] && alone; ++k) {
      const int j = nl.index[k];
      if (j == i || j >= n || ps.body[j] != ps.body[i]) continue;
      if ((ps_.x[i] - ps_.x[j]).squaredNorm() < rc2) alone = false;
    }
    const bool quick = r.speed_limit > 0.0 && ps_.v[i].norm() > r.speed_limit;
    if (ps_.failed[i]) {
      debris += alone || quick;
      continue;
    }
    iso += alone;
    fast += quick;
    total += alone || quick;
  }
  r.debris = debris;
  r.isolated = iso;
  r.fast = fast;
  r.total = total;
  return r;
}

void Simulation::save_state(CheckpointData& ck) const {
  ck.put_value("sim.particles", std::uint64_t(ps_.size()));
  ck.put_value("sim.step", std::int64_t(step_));
  ck.put_value("sim.time", t_);
  ck.put_value("sim.damped_energy", damped_energy_);
  ck.put_value("sim.plastic_work", plastic_work_);
  ck.put_value("sim.wall_energy", wall_energy_);
  ck.put_value("sim.grip_work", grip_work_);
  ck.put_value("sim.grip_power", grip_power_);
  if (contact_) {  // the contact work's tally and the forces of the state the step starts from
    ck.put_value("sim.contact_work", contact_work_);
    ck.put_value("sim.contact_power", contact_power_);
    ck.put_value("sim.contact_spring_energy", contact_->spring_energy());
    ck.put_value("sim.contact_spring_energy0", spring_energy0_);
    ck.put_array("sim.contact_force", contact_->force());
    ck.put_value("sim.contact_stable_dt", contact_->stable_dt());
    ck.put_value("sim.contact_stable_dt_particle", std::int64_t(contact_->stable_dt_particle()));
  }
  ck.put_array("sim.x_at_build", x_at_build_);
  ps_.for_each_array([&ck](const char* name, const auto& a) { ck.put_array(std::string("particles.") + name, a); });
}

void Simulation::restore_state(const CheckpointData& ck) {
  const auto n = ck.get_value<std::uint64_t>("sim.particles");
  if (n != ps_.size())
    throw CheckpointError("holds " + std::to_string(n) + " particles, the scene lays out " +
                          std::to_string(ps_.size()));
  ps_.for_each_array([&ck, n](const char* name, auto& a) {
    const std::string key = std::string("particles.") + name;
    if (key == "particles.damage" && !ck.has(key)) {  // written before the damage model: none
      a.assign(n, {});
      return;
    }
    ck.get_array(key, a, n);
  });
  step_ = long(ck.get_value<std::int64_t>("sim.step"));
  t_ = ck.get_value<double>("sim.time");
  damped_energy_ = ck.get_value<double>("sim.damped_energy");
  plastic_work_ = ck.get_value<double>("sim.plastic_work");
  wall_energy_ = ck.get_value<double>("sim.wall_energy");
  // The grips' work (added after the checkpoint format's first version: absent means none done).
  grip_work_ = ck.has("sim.grip_work") ? ck.get_value<double>("sim.grip_work") : 0.0;
  grip_power_ = ck.has("sim.grip_power") ? ck.get_value<double>("sim.grip_power") : 0.0;
  if (!std::isfinite(grip_work_) || !std::isfinite(grip_power_))
    throw CheckpointError("sim.grip_work / sim.grip_power: expected finite numbers");
  if (contact_) {
    contact_work_ = ck.get_value<double>("sim.contact_work");
    contact_power_ = ck.get_value<double>("sim.contact_power");
    ck.get_array("sim.contact_force", contact_->force(), n);
    const double sdt = ck.get_value<double>("sim.contact_stable_dt");
    const auto sdp = ck.get_value<std::int64_t>("sim.contact_stable_dt_particle");
    if (!(sdt > 0.0) || sdp < -1 || sdp >= std::int64_t(n))
      throw CheckpointError("sim.contact_stable_dt: expected a positive step and a particle index");
    contact_->restore_stable_dt(sdt, int(sdp));
    const double se = ck.has("sim.contact_spring_energy") ? ck.get_value<double>("sim.contact_spring_energy") : 0.0;
    if (!std::isfinite(se) || se < 0.0)
      throw CheckpointError("sim.contact_spring_energy: expected a finite energy >= 0");
    contact_->restore_spring_energy(se);
    spring_energy0_ = ck.has("sim.contact_spring_energy0") ? ck.get_value<double>("sim.contact_spring_energy0") : 0.0;
    if (!std::isfinite(spring_energy0_) || spring_energy0_ < 0.0)
      throw CheckpointError("sim.contact_spring_energy0: expected a finite energy >= 0");
  }
  ck.get_array("sim.x_at_build", x_at_build_, n);
  check_restored_state();
  // The list the interrupted run was using, rebuilt from the same positions.
  build_neighbors(x_at_build_);
}

void Simulation::check_restored_state() const {
  // A checkpoint that passed its checksum can still be forged or from a broken writer: the
  // indices and flags the loops trust, and every number, are checked before they are used.
  if (step_ < 0) throw CheckpointError("sim.step: expected a step count >= 0, got " + std::to_string(step_));
  if (!std::isfinite(t_) || t_ < 0) throw CheckpointError("sim.time: expected a finite time >= 0");
  if (!std::isfinite(damped_energy_) || !std::isfinite(plastic_work_))
    throw CheckpointError("sim.damped_energy / sim.plastic_work: expected finite numbers");
  const auto bad = [](const char* name, std::size_t i, const char* what) {
    return CheckpointError(std::string("particles.") + name + ": particle " + std::to_string(i) + " " + what);
  };
  const auto finite = [](double v) { return std::isfinite(v); };
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    if (ps_.body[i] < 0 || ps_.body[i] >= int(models_.size()))
      throw bad("body", i, "has a body index the scene does not have");
    if (ps_.failed[i] > 1) throw bad("failed", i, "has a flag other than 0 or 1");
    if (ps_.fixed[i] > 1) throw bad("fixed", i, "has a flag other than 0 or 1");
    if (!(ps_.m[i] > 0 && finite(ps_.m[i]))) throw bad("m", i, "has a mass that is not a positive number");
    if (!(ps_.spacing[i] > 0 && finite(ps_.spacing[i])))
      throw bad("spacing", i, "has a spacing that is not a positive number");
    if (!(ps_.rho[i] > 0 && finite(ps_.rho[i]))) throw bad("rho", i, "has a density that is not a positive number");
    if (!finite(ps_.x[i][0]) || !finite(ps_.x[i][1])) throw bad("x", i, "has a position that is not finite");
    if (!finite(x_at_build_[i][0]) || !finite(x_at_build_[i][1]))
      throw CheckpointError("sim.x_at_build: particle " + std::to_string(i) + " has a position that is not finite");
    if (!finite(ps_.v[i][0]) || !finite(ps_.v[i][1])) throw bad("v", i, "has a velocity that is not finite");
    if (!finite(ps_.damage[i]) || ps_.damage[i] < 0.0) throw bad("damage", i, "is not a finite number >= 0");
    if (!finite(ps_.e[i]) || !finite(ps_.p[i]) || !finite(ps_.cs[i]) || !finite(ps_.plastic_strain[i]))
      throw bad("e/p/cs/plastic_strain", i, "has a value that is not finite");
  }
}

Energies Simulation::energies() const {
  Energies en;
  const int n = int(ps_.size());
  const auto [ke, ie, se] = ordered_sum<3, 512>(n, [&](int i, std::array<double, 3>& acc) {
    acc[0] += 0.5 * ps_.m[i] * ps_.v[i].squaredNorm();
    acc[1] += ps_.m[i] * ps_.e[i];
    const double G = models_[ps_.body[i]].G;
    if (G > 0.0) acc[2] += ps_.m[i] / ps_.rho[i] * ps_.S[i].ddot(ps_.S[i]) / (4.0 * G);
  });
  en.kinetic = ke;
  en.internal = ie;
  en.shear_elastic = se;
  if (contact_) {
    en.contact = contact_->spring_energy();
    en.contact_work = contact_work_;
    en.contact_initial = spring_energy0_;
  }
  en.damped = damped_energy_;
  en.plastic = plastic_work_;
  en.wall = wall_energy_;
  en.grip = grip_work_;
  return en;
}

double Simulation::momentum_z() const {
  double s = 0.0;
  for (std::size_t i = 0; i < ps_.size(); ++i) s += ps_.m[i] * ps_.v[i][1];
  return s;
}

double Simulation::abs_momentum_z() const {
  double s = 0.0;
  for (std::size_t i = 0; i < ps_.size(); ++i) s += std::abs(ps_.m[i] * ps_.v[i][1]);
  return s;
}

}  // namespace csph
