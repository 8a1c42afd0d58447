// The run driver (see driver.h).
#include "run/driver.h"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/files.h"
#include "io/frame_writer.h"
#include "io/run_files.h"
#include "io/paraview_script.h"
#include "physics/contact.h"
#include "physics/pair_kernels.h"
#include "run/checks.h"
#include "scene/history_columns.h"
#include "run/dt_watch.h"
#include "run/perforation.h"
#include "io/json_reader.h"
#include "sim/fields.h"
#include "sim/simulation.h"

namespace csph {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::atomic<int> g_signal{0};

void on_signal(int sig) {
  if (g_signal.load() != 0) std::_Exit(128 + sig);  // second signal: leave at once
  g_signal.store(sig);
}


std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = long(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

// Mid-contact, the signed gap's and the paper's springs' energy is an estimate good to this
// share of itself (measured 10 % in Hertz; created_counted).
constexpr double kSpringEstimate = 0.25;

// Energy created by the contact or a wall past this share of the initial energy warns.
constexpr double kCreatedWarn = 0.01;

// What to try when the contact the run used (`formulation`) let the bodies through, or made
// energy: the options measured to do better (docs/stability.md).
std::string overlap_advice(const std::string& formulation) {
  if (formulation == "paper")
    return "Try contact.formulation \"colour_potential\" or \"signed_gap\", which keep pushing past one spacing.";
  if (formulation == "signed_gap")
    return "Try contact.formulation \"colour_potential\" (the rods at +-1000 m/s: 0.36 spacings against the "
           "signed gap's 2.0), a finer resolution.h or a larger contact.penalty_scale.";
  return "Try a finer resolution.h or a larger contact.penalty_scale (and a smaller time.cfl with it).";
}
std::string created_advice(const std::string& formulation) {
  if (formulation == "colour_potential")
    return "The colour potential's energy is exact only while its parameters hold still: its K = rho c^2 "
           "and the volumes m/rho move as the bodies deform (docs/stability.md, the energy balance).";
  return "A pressed slide makes energy with contact.formulation \"" + formulation +
         "\" (switching pair normals): try \"colour_potential\", whose forces are the gradient of an energy.";
}

class History {
 public:
  // A fresh history, or (resume_step ≥ 0) the one of a restarted run: its rows after that step
  // and any incomplete last line (a killed run) are cut, and rows are appended after them.
  // `x0`: the probes' positions at t = 0 (their uz is measured from there).
  History(const std::string& path, const Simulation& sim, const std::vector<int>& probes,
          const std::vector<Vec2>& x0, long resume_step)
      : sim_(sim), probes_(probes), x0_(x0) {
    const auto& mods = sim.modules();
    const auto has = [&](const char* name) { return std::find(mods.begin(), mods.end(), name) != mods.end(); };
    HistoryModules& m = modules_;
    m.contact = sim.contact() != nullptr;
    m.walls = std::any_of(sim.scene().walls.begin(), sim.scene().walls.end(),
                          [](const WallDesc& w) { return w.method != "mirror"; });
    m.grips = sim.held_particles() > 0;
    m.plastic = has("plasticity_von_mises");
    m.damage = has("fracture_johnson_cook");
    m.fracture = m.damage || has("fracture_pmin");
    m.thermal = has("temperature_plastic_heating");
    const std::vector<std::string> columns = history_columns(sim.scene(), m);
    columns_ = columns.size();
    std::ostringstream h;
    for (std::size_t k = 0; k < columns.size(); ++k) h << (k ? "," : "") << columns[k];
    if (resume_step >= 0) {
      write_file_atomic(path, history_rows_up_to(read_regular_file(path, kMaxTextFileBytes, "history"), h.str(),
                                                 resume_step, path));
      out_.open(path, std::ios::out | std::ios::app);
      if (!out_) throw IoError(path + ": cannot append");
      return;
    }
    out_.open(path, std::ios::out | std::ios::trunc);
    if (!out_) throw IoError(path + ": cannot write");
    out_ << h.str() << "\n";
    out_.flush();
  }

  // Writes one row; returns the run-health count it wrote (Simulation::escapees).
  Simulation::Escapees row(const Energies& en) {
    const auto& ps = sim_.particles();
    const auto& sc = sim_.scene();
    std::ostringstream r;
    r << fmt17(sim_.time()) << "," << sim_.step() << "," << fmt17(sim_.last_limit().dt) << ","
      << fmt17(en.kinetic) << "," << fmt17(en.internal) << "," << fmt17(en.contact) << ","
      << fmt17(en.damped) << "," << fmt17(en.total()) << "," << fmt17(sim_.momentum_z()) << ","
      << fmt17(sim_.abs_momentum_z());
    const std::size_t nb = sc.bodies.size();
    std::vector<double> mass(nb, 0.0), mom(nb, 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      mass[ps.body[i]] += ps.m[i];
      mom[ps.body[i]] += ps.m[i] * ps.v[i][1];
    }
    for (std::size_t b = 0; b < nb; ++b) r << "," << fmt17(mom[b] / mass[b]) << "," << fmt17(mom[b]);
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      const int i = probes_[k];
      r << "," << fmt17(ps.v[i][1]) << "," << fmt17(ps.v[i][0]) << "," << fmt17(-ps.p[i] + ps.S[i].zz)
        << "," << fmt17(ps.p[i]) << "," << fmt17(ps.x[i][1] - x0_[k][1]);
    }
    if (sim_.contact())
      r << "," << fmt17(nb > 1 ? sim_.contact()->axial_force_on(1) : 0.0) << ","
        << sim_.contact()->active_pairs() << "," << fmt17(sim_.contact()->max_overlap_m()) << ","
        << fmt17(sim_.contact()->max_overlap_spacings()) << "," << fmt17(en.contact_work) << ","
        << fmt17(en.contact_created());
    if (modules_.walls) r << "," << fmt17(en.wall);
    if (modules_.grips) r << "," << fmt17(en.grip);
    if (modules_.plastic)
      r << "," << fmt17(en.plastic) << ","
        << fmt17(*std::max_element(ps.plastic_strain.begin(), ps.plastic_strain.end()));
    const Simulation::Escapees esc = sim_.escapees();
    if (modules_.fracture) r << "," << std::count(ps.failed.begin(), ps.failed.end(), 1) << "," << esc.debris;
    if (modules_.damage) r << "," << fmt17(*std::max_element(ps.damage.begin(), ps.damage.end()));
    if (modules_.thermal) r << "," << fmt17(*std::max_element(ps.temperature.begin(), ps.temperature.end()));
    r << "," << esc.total;
    // Each body's extent: axial length (highest − lowest particle plus one spacing, so a
    // lattice body at t = 0 reads its nominal length) and largest radius (|r|/|x| plus half a
    // spacing): a Taylor bar's final length and foot radius.
    std::vector<double> zlo(nb, 1e300), zhi(nb, -1e300), rmax(nb, 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const int b = ps.body[i];
      const double half = 0.5 * ps.spacing[i];
      zlo[b] = std::min(zlo[b], ps.x[i][1] - half);
      zhi[b] = std::max(zhi[b], ps.x[i][1] + half);
      rmax[b] = std::max(rmax[b], std::abs(ps.x[i][0]) + half);
    }
    for (std::size_t b = 0; b < nb; ++b) r << "," << fmt17(zhi[b] - zlo[b]) << "," << fmt17(rmax[b]);
    const std::string line = r.str();
    if (std::size_t(std::count(line.begin(), line.end(), ',')) + 1 != columns_)
      throw std::logic_error("history.csv: a row of " + std::to_string(std::count(line.begin(), line.end(), ',') + 1) +
                             " values under " + std::to_string(columns_) + " columns (scene/history_columns.cpp)");
    out_ << line << "\n";
    out_.flush();
    if (!out_) throw IoError("history.csv: write failed (disk full?)");
    return esc;
  }

 private:
  const Simulation& sim_;
  std::vector<int> probes_;
  std::vector<Vec2> x0_;
  HistoryModules modules_;  // which optional column groups this run writes
  std::size_t columns_ = 0;  // the header's (scene/history_columns.h)
  std::ofstream out_;
};

// DIR/profile_<body>.csv: the body's deformed outline as an upper and a lower surface, z of the
// highest and lowest particle in each radial bin one spacing wide (r, z in mm) — for a plate,
// its outer and inner surfaces, ready for `csph compare --profile`.
void write_profiles(const Simulation& sim, const fs::path& dir) {
  const auto& ps = sim.particles();
  for (std::size_t b = 0; b < sim.scene().bodies.size(); ++b) {
    double dmax = 0, xmin = 1e300, xmax = -1e300;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.body[i] == int(b)) {
        dmax = std::max(dmax, ps.spacing[i]);
        xmin = std::min(xmin, ps.x[i][0]);
        xmax = std::max(xmax, ps.x[i][0]);
      }
    if (dmax <= 0) continue;
    const int nbin = int((xmax - xmin) / dmax) + 1;
    std::vector<double> hi(nbin, -1e300), lo(nbin, 1e300), rsum(nbin, 0.0);
    std::vector<int> cnt(nbin, 0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.body[i] != int(b)) continue;
      const int k = std::min(nbin - 1, int((ps.x[i][0] - xmin) / dmax));
      hi[k] = std::max(hi[k], ps.x[i][1]);
      lo[k] = std::min(lo[k], ps.x[i][1]);
      rsum[k] += ps.x[i][0];
      ++cnt[k];
    }
    std::ostringstream o;
    o << "r_mm,z_upper_mm,z_lower_mm\n";
    for (int k = 0; k < nbin; ++k)
      if (cnt[k]) o << fmt17(1e3 * rsum[k] / cnt[k]) << "," << fmt17(1e3 * hi[k]) << "," << fmt17(1e3 * lo[k]) << "\n";
    write_file_atomic((dir / ("profile_" + sim.scene().bodies[b].name + ".csv")).string(), o.str());
  }
}

// What the frames cost the solver's thread: the time from a frame's snapshot to its hand-over
// (the snapshot, the frame consumer's copy, a wait on a full queue), the longest and the mean,
// against the mean wall time of a step of the run. Also the thread's CPU time for it: on a
// shared machine the wall time includes the solver being descheduled, which the CPU time does
// not. For comparison, the longest time the same thread lost to descheduling (wall less CPU
// time) within one step's advance: what the machine takes from any stretch of the run, frame
// or not.
struct OutputStall {
  double longest_s = 0.0, total_s = 0.0, longest_cpu_s = 0.0, total_cpu_s = 0.0;
  double longest_descheduled_s = 0.0, longest_step_descheduled_s = 0.0;
  long frames = 0, longest_step = -1;
  long yielded_steps = 0;  // steps run on one thread fewer, the frame consumer at work

  static double thread_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
  void add(double seconds, double cpu_seconds, long step) {
    total_s += seconds;
    ++frames;
    if (seconds > longest_s) longest_s = seconds, longest_step = step;
    longest_cpu_s = std::max(longest_cpu_s, cpu_seconds);
    total_cpu_s += cpu_seconds;
    longest_descheduled_s = std::max(longest_descheduled_s, seconds - cpu_seconds);
  }
  void add_step(double seconds, double cpu_seconds) {
    longest_step_descheduled_s = std::max(longest_step_descheduled_s, seconds - cpu_seconds);
  }
  json to_json(double loop_wall_s, long steps) const {
    return {{"frames_this_run", frames},
            {"longest_frame_stall_s", longest_s},
            {"longest_frame_stall_step", longest_step},
            {"mean_frame_stall_s", frames > 0 ? total_s / double(frames) : 0.0},
            {"longest_frame_stall_cpu_s", longest_cpu_s},
            {"mean_frame_stall_cpu_s", frames > 0 ? total_cpu_s / double(frames) : 0.0},
            {"longest_frame_stall_descheduled_s", longest_descheduled_s},
            {"longest_step_descheduled_s", longest_step_descheduled_s},
            {"mean_step_s", steps > 0 ? loop_wall_s / double(steps) : 0.0},
            {"steps_with_a_thread_yielded", yielded_steps}};
  }
};

// Kinetic plus internal energy of particle i, J.
double particle_energy(const ParticleSet& ps, std::size_t i) {
  return ps.m[i] * (0.5 * ps.v[i].squaredNorm() + ps.e[i]);
}

constexpr int kCheckpointsKept = 2;

std::vector<fs::path> checkpoint_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "checkpoint", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("step_", 0) == 0 && e.path().extension() == ".ckpt") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // zero-padded step numbers: oldest first
  return files;
}

// DIR/checkpoint/step_NNNNNNNNNN.ckpt, written atomically; the older ones beyond the newest
// kCheckpointsKept are removed once the new one is in place.
void write_run_checkpoint(const Simulation& sim, const fs::path& dir, const json& driver_state) {
  CheckpointData ck;
  ck.put("scene", sim.scene().resolved.dump());
  ck.put("driver", driver_state.dump());
  sim.save_state(ck);
  std::error_code ec;
  fs::create_directories(dir / "checkpoint", ec);
  char name[64];
  std::snprintf(name, sizeof name, "step_%010ld.ckpt", sim.step());
  write_checkpoint((dir / "checkpoint" / name).string(), ck);
  auto files = checkpoint_files(dir);
  for (int k = 0; k + kCheckpointsKept < int(files.size()); ++k) fs::remove(files[k], ec);
}

// Temporary files a killed process left behind (write_file_atomic's *.tmp.<pid>, the renderer's .*.png.tmp*).
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (const char* sub : {"", "vtp", "png", "checkpoint"})
    for (const auto& e : fs::directory_iterator(dir / sub, ec))
      if (e.path().filename().string().find(".tmp") != std::string::npos) fs::remove(e.path(), ec);
}

// The body indices of a check's projectile (`body`) and target (-1 where the check names none).
struct BodyPair {
  int projectile = -1, target = -1;
};
BodyPair check_bodies(const SceneDesc& scene, const CheckDesc& c) {
  BodyPair p;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    if (scene.bodies[b].name == c.body) p.projectile = int(b);
    if (!c.target.empty() && scene.bodies[b].name == c.target) p.target = int(b);
  }
  return p;
}

}  // namespace

json DriverState::to_json() const {
  json f = json::array();
  for (const auto& [t, name] : frames) f.push_back({t, name});
  return json{{"frames", f},
              {"next_history_s", next_history_s},
              {"next_frame_s", next_frame_s},
              {"first_contact_s", first_contact_s},
              {"last_contact_s", last_contact_s},
              {"max_energy_error", max_energy_error},
              {"max_escaped", max_escaped},
              {"max_debris", max_debris},
              {"max_created_J", max_created_J},
              {"first_escape_s", first_escape_s},
              {"max_overlap_m", max_overlap_m},
              {"max_overlap_spacings", max_overlap_spacings},
              {"max_overlap_time_s", max_overlap_time_s},
              {"first_deep_overlap_s", first_deep_overlap_s},
              {"max_overlap_at", {max_overlap_at[0], max_overlap_at[1]}},
              {"max_overlap_body", max_overlap_body},
              {"initial_energy_J", initial_energy_J},
              {"energy_scale_J", energy_scale_J},
              {"limited_by", limited_by},
              {"wall_seconds", wall_seconds}};
}

DriverState DriverState::parse(const std::string& text) {
  DriverState d;
  json j;
  try {
    j = parse_json_document(text, "driver record");
  } catch (const RunFileError& e) {
    throw CheckpointError(std::string("its driver record is unreadable: ") + e.what());
  }
  const auto number = [&j](const char* key) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()))
      throw CheckpointError(std::string("its driver record is unreadable: ") + key + ": expected a finite number");
    return j[key].get<double>();
  };
  d.next_history_s = number("next_history_s");
  d.next_frame_s = number("next_frame_s");
  d.first_contact_s = number("first_contact_s");
  d.last_contact_s = number("last_contact_s");
  d.max_energy_error = number("max_energy_error");
  d.initial_energy_J = number("initial_energy_J");
  d.energy_scale_J = number("energy_scale_J");
  d.wall_seconds = number("wall_seconds");
  // Run health (added after the checkpoint format's first version: absent means none seen).
  if (j.contains("max_escaped")) d.max_escaped = long(number("max_escaped"));
  if (j.contains("first_escape_s")) d.first_escape_s = number("first_escape_s");
  if (j.contains("max_debris")) d.max_debris = long(number("max_debris"));
  if (j.contains("max_created_J")) d.max_created_J = number("max_created_J");
  if (j.contains("max_overlap_m")) {
    d.max_overlap_m = number("max_overlap_m");
    d.max_overlap_spacings = number("max_overlap_spacings");
    d.max_overlap_time_s = number("max_overlap_time_s");
    d.first_deep_overlap_s = number("first_deep_overlap_s");
    const json& at = j.contains("max_overlap_at") ? j["max_overlap_at"] : json();
    if (!at.is_array() || at.size() != 2 || !at[0].is_number() || !at[1].is_number() ||
        !std::isfinite(at[0].get<double>()) || !std::isfinite(at[1].get<double>()))
      throw CheckpointError("its driver record is unreadable: max_overlap_at: expected [r, z]");
    d.max_overlap_at = Vec2(at[0].get<double>(), at[1].get<double>());
    d.max_overlap_body = int(number("max_overlap_body"));
  }
  const json& f = j.contains("frames") ? j["frames"] : json();
  if (!f.is_array()) throw CheckpointError("its driver record is unreadable: frames: expected an array");
  for (const auto& e : f) {
    char name[64];
    std::snprintf(name, sizeof name, "vtp/frame_%05zu.vtp", d.frames.size());
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !std::isfinite(e[0].get<double>()) ||
        !e[1].is_string() || e[1].get<std::string>() != name)
      throw CheckpointError("its driver record is unreadable: frames." + std::to_string(d.frames.size()) +
                            ": expected [time, \"" + name + "\"]");
    d.frames.emplace_back(e[0].get<double>(), name);
  }
  const json& r = j.contains("limited_by") ? j["limited_by"] : json();
  if (!r.is_object()) throw CheckpointError("its driver record is unreadable: limited_by: expected an object");
  for (const auto& [k, v] : r.items()) {
    if (!v.is_number_integer() || v.get<long>() < 0)
      throw CheckpointError("its driver record is unreadable: limited_by." + k + ": expected a step count");
    d.limited_by[k] = v.get<long>();
  }
  return d;
}

CheckpointData find_restart_checkpoint(const std::string& dir, std::string& file, std::string& log) {
  const auto files = checkpoint_files(dir);
  if (files.empty())
    throw CheckpointError(dir + ": no checkpoint to restart from (expected " + dir +
                          "/checkpoint/step_*.ckpt; set output.checkpoint_every_steps)");
  std::string refused;
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    try {
      const std::string path = path_in_run_dir(dir, "checkpoint/" + it->filename().string(), dir);
      CheckpointData ck = read_checkpoint(path);
      file = path;
      return ck;
    } catch (const std::runtime_error& e) {  // CheckpointError, RunFileError
      refused += std::string(refused.empty() ? "" : "; ") + e.what();
      log += std::string("checkpoint refused: ") + e.what() + (std::next(it) != files.rend() ? "; trying the one before it\n" : "\n");
    }
  }
  throw CheckpointError(dir + ": no intact checkpoint to restart from (" + refused + ")");
}

SceneDesc checkpoint_scene(const CheckpointData& ck, const std::string& file,
                           const std::vector<std::string>& overrides) {
  json doc;
  try {
    doc = parse_json_document(ck.get("scene"), file + " (scene record)");
  } catch (const RunFileError& e) {
    throw CheckpointError(std::string(e.what()) + ": its scene record is not a JSON scene");
  }
  if (!doc.is_object()) throw CheckpointError(file + ": its scene record is not a JSON object");
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (key != "time.end_s" && key != "time.max_steps" && key != "output.checkpoint_every_steps")
      throw SceneError(file + ": --set " + key + ": expected time.end_s, time.max_steps or "
                       "output.checkpoint_every_steps (a restart continues the same physics)");
    apply_override(doc, o, file);
  }
  return parse_scene(doc, file);
}

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

DirLock prepare_output_dir(const std::string& dir, bool overwrite) {
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  if (existed && !fs::is_directory(dir, ec)) throw IoError(dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output directory (" + ec.message() + ")");
  DirLock lock(dir, "csph run");
  if (!empty_but_lock(dir) && !overwrite) {
    lock.abandon();
    throw IoError(dir + ": output directory is not empty; pass --overwrite to replace its run");
  }
  if (overwrite)
    for (const char* sub : {"vtp", "png", "checkpoint"}) fs::remove_all(fs::path(dir) / sub, ec);
  fs::create_directories(fs::path(dir) / "vtp", ec);
  if (ec) throw IoError(dir + ": cannot create the output directory (" + ec.message() + ")");
  const std::string probe = (fs::path(dir) / ".csph_write_test").string();
  std::ofstream t(probe);
  if (!t) throw IoError(dir + ": output directory is not writable");
  t.close();
  fs::remove(probe, ec);
  return lock;
}

RunResult run_scene(Simulation& sim, const RunOptions& opt) {
  const SceneDesc& scene = sim.scene();
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  const fs::path dir(opt.out_dir);
  const auto specs = registered_fields(sim);
  // output.fields names known fields (checked by the scene reader); those of modules this scene
  // does not run are left out.
  std::vector<std::string> wanted = scene.output.fields;
  if (!wanted.empty())
    for (const auto& f : opt.frame_fields)
      if (std::find(wanted.begin(), wanted.end(), f) == wanted.end()) wanted.push_back(f);

  if (!opt.restart) write_file_atomic((dir / "scene.json").string(), scene.resolved.dump(2) + "\n");
  for (const auto& w : scene.input_warnings) std::fprintf(stderr, "csph: warning: %s\n", w.c_str());
  // Probes follow the particle nearest their position at t = 0: located before a restart
  // replaces the initial state.
  std::vector<int> probes;
  std::vector<Vec2> probe_x0;
  for (const auto& p : scene.probes) {
    probes.push_back(sim.probe_particle(p));
    probe_x0.push_back(sim.particles().x[probes.back()]);
  }
  // Each particle's energy at t = 0, to name the one that went wrong should the run blow up.
  std::vector<double> energy0(sim.particles().size());
  for (std::size_t i = 0; i < energy0.size(); ++i) energy0[i] = particle_energy(sim.particles(), i);
  const Energies e0 = sim.energies();
  DriverState ds;  // everything of the driver a restart needs to continue as if never stopped
  ds.initial_energy_J = e0.total();
  ds.energy_scale_J = std::max(std::abs(e0.total()), e0.kinetic);
  if (opt.restart) {  // both checked before anything in the directory is changed
    sim.restore_state(*opt.restart);
    ds = DriverState::parse(opt.restart->get("driver"));
  }
  const long resume_step = opt.restart ? sim.step() : -1;
  History history(opt.restart ? path_in_run_dir(opt.out_dir, "history.csv", opt.out_dir)
                              : (dir / "history.csv").string(),
                  sim, probes, probe_x0, resume_step);
  if (opt.restart) remove_stale_temporaries(dir);
  auto& frames = ds.frames;
  double &next_hist = ds.next_history_s, &next_frame = ds.next_frame_s;
  double &first_contact = ds.first_contact_s, &last_contact = ds.last_contact_s;
  double& max_energy_err = ds.max_energy_error;
  const double e0_total = ds.initial_energy_J, e_scale0 = ds.energy_scale_J;
  // The energy the relative errors are of: the initial (total, or kinetic if larger), or the
  // work the grips have put in if that is larger (a tensile test starts from rest).
  auto energy_scale = [&](const Energies& en) { return std::max(e_scale0, std::abs(en.grip)); };
  // The springs' energy is exact for the colour potential (its own energy) and, for any
  // formulation, when no pair acts (0); mid-contact the signed gap's and the paper's are the
  // ½ k p² of the current pair geometry, an estimate (in Hertz at h = 0.4 mm it read up to 10 %
  // of the stored energy high: a pair's stiffness grows as it closes), so there the created
  // energy counts past kSpringEstimate of the stored energy only.
  auto created_is_exact = [&] {
    const Contact* c = sim.contact();
    return !c || c->active_pairs() == 0 || c->spring_energy_exact();
  };
  auto created_counted = [&](const Energies& en, bool exact) {
    return std::max(0.0, en.created() - (exact ? 0.0 : kSpringEstimate * en.contact));
  };
  // The balance's error: the integrator's (the work-tallied total, exact at any row) plus the
  // energy a term created (Energies::created, as counted above).
  auto energy_error = [&](const Energies& en, bool exact) {
    return std::abs(en.closed_total() - e0_total) + created_counted(en, exact);
  };
  auto& reasons = ds.limited_by;
  const double wall_before = ds.wall_seconds;  // of the runs this one continues
  const double t_end = scene.end_s;
  long& max_escaped = ds.max_escaped;
  double& first_escape = ds.first_escape_s;
  // The energy balance closes to well under 1 % in a stable run; growth past half the initial
  // energy means the step is above the stability limit even before anything turns NaN.
  constexpr double kEnergyBlowUp = 0.5;
  std::optional<double> energy_blowup;
  RunResult res;
  res.particles = sim.particles().size();
  auto driver_state = [&] {
    DriverState now = ds;
    now.wall_seconds = wall_before + wall();
    return now.to_json();
  };
  const long step0 = sim.step();
  const double t0 = sim.time();

  // DIR/paraview.py, rewritten with each frame: the colour ranges over the frames so far (those
  // of a restarted run's new frames only), the scene's fixed ranges where it has them.
  FieldRanges field_ranges;
  for (const auto& [field, range] : scene.output.render.ranges) field_ranges.fix(field, range);
  // The frame files are written on the writer's thread; the solver pays for the snapshot, which
  // the writer and the frame consumer share. Its destructor writes what is queued on every way
  // out.
  FrameWriter writer(dir.string(), frames, std::move(field_ranges));
  OutputStall stall;
  SnapshotPool snapshots;
  snapshots.warm(sim, specs, wanted);
  // One OpenMP thread fewer while the frame consumer works (RunOptions::consumer_busy). The .vtp
  // writer does not count: its work is short, most of it a wait on the disk (fsync). Nothing
  // the run writes depends on the thread count: every pair sum is gathered per particle in a
  // fixed order, and the tallies are summed in a fixed order (core/ordered_sum.h).
  const int solver_threads = omp_get_max_threads();
  int team = solver_threads;
  struct RestoreThreads {
    const int& team;
    int threads;
    ~RestoreThreads() {
      if (team != threads) omp_set_num_threads(threads);
    }
  } restore_threads{team, solver_threads};
  auto set_team = [&](int want) {
    if (want == team) return;
    omp_set_num_threads(want);
    // The threads given up end rather than wait: GNU OpenMP's idle threads spin 300,000 times
    // (about 10 ms) before they sleep, on the core the renderer was to have (measured:
    // render/no-render 1.126 against 1.150, median of 6 pairs). The next wider team starts them
    // anew (tens of microseconds).
    if (want < team) omp_pause_resource_all(omp_pause_soft);
    team = want;
  };
  auto share_cores = [&] {
    const bool busy = solver_threads > 1 && opt.consumer_busy && opt.consumer_busy();
    if (busy) ++stall.yielded_steps;
    set_team(busy ? solver_threads - 1 : solver_threads);
  };
  auto write_frame = [&]() {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = OutputStall::thread_cpu_s();
    // A frame consumer that renders is busy from now on, so the core it is to have is given up
    // first, before the snapshot and before the renderer is woken: a thread woken while every
    // core runs a solver thread takes the waker's core (for 1–3 ms, measured), one woken onto an
    // idle core goes there. The renderer is woken first, onto the idle core; then the writer
    // (a core that runs only SCHED_IDLE work counts as idle). docs/performance.md, "Output and
    // rendering off the critical path".
    if (opt.on_frame && opt.consumer_busy && solver_threads > 1) set_team(solver_threads - 1);
    char name[64];
    std::snprintf(name, sizeof name, "vtp/frame_%05zu.vtp", frames.size());
    SharedSnapshot snap = snapshots.make(sim, specs, wanted);
    frames.emplace_back(sim.time(), name);
    if (opt.on_frame) opt.on_frame(snap, long(frames.size()) - 1);
    writer.submit(snap, name);
    stall.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              OutputStall::thread_cpu_s() - cpu0, sim.step());
  };
  // A checkpoint claims the frames submitted so far: they must be on disk first.
  auto checkpoint = [&] {
    writer.drain();
    write_run_checkpoint(sim, dir, driver_state());
  };
  auto outputs = [&](bool force) {
    const double eps = 1e-9 * (scene.output.history_interval_s);
    if (force || sim.time() + eps >= next_hist) {
      const Energies en = sim.energies();
      const Simulation::Escapees esc = history.row(en);
      if (esc.total > max_escaped) max_escaped = esc.total;
      ds.max_debris = std::max(ds.max_debris, esc.debris);
      if (esc.total > 0 && first_escape < 0) first_escape = sim.time();
      const bool exact = created_is_exact();
      ds.max_created_J = std::max(ds.max_created_J, created_counted(en, exact));
      const double e_scale = energy_scale(en);
      if (e_scale > 0) {
        const double err = energy_error(en, exact) / e_scale;
        max_energy_err = std::max(max_energy_err, err);
        if (err > kEnergyBlowUp && !energy_blowup) energy_blowup = err;
      }
      while (next_hist <= sim.time() + eps) next_hist += scene.output.history_interval_s;
    }
    const double epsf = 1e-9 * scene.output.frame_interval_s;
    if (force || sim.time() + epsf >= next_frame) {
      write_frame();
      while (next_frame <= sim.time() + epsf) next_frame += scene.output.frame_interval_s;
    }
  };

  // The contact's overlap (run health, Contact::max_overlap_m) at every evaluated state.
  auto track_overlap = [&] {
    const Contact* c = sim.contact();
    if (!c) return;
    if (c->max_overlap_m() > ds.max_overlap_m) {
      ds.max_overlap_m = c->max_overlap_m();
      ds.max_overlap_time_s = sim.time();
      ds.max_overlap_at = sim.particles().x[c->max_overlap_particle()];
      ds.max_overlap_body = sim.particles().body[c->max_overlap_particle()];
    }
    ds.max_overlap_spacings = std::max(ds.max_overlap_spacings, c->max_overlap_spacings());
    if (c->max_overlap_spacings() > 1.0 && ds.first_deep_overlap_s < 0) ds.first_deep_overlap_s = sim.time();
  };
  if (!opt.restart) track_overlap();
  const bool tty = !opt.quiet && isatty(STDERR_FILENO);
  double last_print = -1.0;
  g_signal.store(0);
  if (!opt.restart) outputs(true);  // a restart's step had its outputs before its checkpoint
  const double loop_wall0 = wall();
  const long ck_every = scene.output.checkpoint_every_steps;
  res.status = "completed";
  std::optional<Instability> bad;
  // time.end_after_perforation_s: the checks' (projectile, target) pairs, tested once a history
  // interval; the countdown runs while every pair has perforated and no contact is active.
  std::vector<BodyPair> perforation_pairs;
  for (const auto& c : scene.checks) {
    if (c.target.empty()) continue;
    const BodyPair q = check_bodies(scene, c);
    const bool seen = std::any_of(perforation_pairs.begin(), perforation_pairs.end(), [&](const BodyPair& o) {
      return o.projectile == q.projectile && o.target == q.target;
    });
    if (!seen) perforation_pairs.push_back(q);
  }
  double next_perforation_test = sim.time(), settled_at = -1.0;  // settled_at < 0: not settled
  bool ended_early = false;
  DtWatch dt_watch;
  json dt_collapse;  // the worst collapse's report (run/dt_watch.h)
  while (sim.time() < t_end * (1.0 - 1e-12) && (scene.max_steps == 0 || sim.step() < scene.max_steps)) {
    share_cores();
    const auto step_t0 = std::chrono::steady_clock::now();
    const double step_cpu0 = OutputStall::thread_cpu_s();
    const StepLimit& lim = sim.advance();
    stall.add_step(std::chrono::duration<double>(std::chrono::steady_clock::now() - step_t0).count(),
                   OutputStall::thread_cpu_s() - step_cpu0);
    ++reasons[lim.reason];
    if (!scene.dt_s && dt_watch.add(lim.dt)) {  // a new worst collapse: what set it
      const auto& ps = sim.particles();
      const int i = lim.particle;
      dt_collapse = {{"time_s", sim.time()}, {"step", sim.step()}, {"dt_s", lim.dt},
                     {"median_dt_s", dt_watch.worst_median}, {"limited_by", lim.reason}};
      if (i >= 0 && std::size_t(i) < ps.size()) {
        dt_collapse["particle"] = i;
        dt_collapse["body"] = scene.bodies[ps.body[i]].name;
        dt_collapse["at_m"] = {ps.x[i][0], ps.x[i][1]};
        dt_collapse["failed"] = bool(ps.failed[i]);
        dt_collapse["speed_mps"] = ps.v[i].norm();
      }
    }
    if ((bad = sim.check())) {
      res.status = "unstable";
      res.exit_code = 3;
      char msg[512];
      const auto& x = sim.particles().x[bad->particle];
      std::snprintf(msg, sizeof msg,
                    "run went unstable at step %ld, t = %.6g s: particle %d (body \"%s\", at r/x = %.6g m, "
                    "z/y = %.6g m): %s. The step was %.3g s, limited by %s; try a smaller time.cfl or time.dt_s.",
                    bad->step, bad->time, bad->particle,
                    scene.bodies[sim.particles().body[bad->particle]].name.c_str(), x[0], x[1],
                    bad->what.c_str(), lim.dt, lim.reason.c_str());
      res.message = msg;
      break;
    }
    if (sim.contact() && sim.contact()->active_pairs() > 0) {
      if (first_contact < 0) first_contact = sim.time();
      last_contact = sim.time();
    }
    track_overlap();
    if (scene.end_after_perforation_s && sim.time() >= next_perforation_test) {
      next_perforation_test = sim.time() + scene.output.history_interval_s;
      bool settled = !(sim.contact() && sim.contact()->active_pairs() > 0);
      for (const auto& q : perforation_pairs)
        settled = settled && perforation(sim.particles(), q.projectile, q.target,
                                         scene.bodies[q.projectile].velocity.normalized())
                                 .perforated;
      if (!settled) settled_at = -1.0;
      else if (settled_at < 0.0) settled_at = sim.time();
    }
    ended_early = settled_at >= 0.0 &&
                  sim.time() >= (settled_at + *scene.end_after_perforation_s) * (1.0 - 1e-12);
    const bool last = ended_early || sim.time() >= t_end * (1.0 - 1e-12);
    outputs(last);
    if (ck_every > 0 && sim.step() % ck_every == 0 && !energy_blowup) checkpoint();
    if (energy_blowup) {
      res.status = "unstable";
      res.exit_code = 3;
      // The particle that went wrong: the one that gained the most energy since t = 0.
      const auto& ps = sim.particles();
      int worst = 0;
      double gain = -1e300;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double g = particle_energy(ps, i) - energy0[i];
        if (g > gain) gain = g, worst = int(i);
      }
      char msg[640];
      std::snprintf(msg, sizeof msg,
                    "run went unstable at step %ld, t = %.6g s: total energy changed by %.0f %% of the "
                    "initial; particle %d (body \"%s\", at r/x = %.6g m, z/y = %.6g m) gained the most, "
                    "%.3g J, moving at %.3g m/s. The step was %.3g s, limited by %s; try a smaller time.cfl "
                    "or time.dt_s.",
                    sim.step(), sim.time(), 100.0 * *energy_blowup, worst,
                    scene.bodies[ps.body[worst]].name.c_str(), ps.x[worst][0], ps.x[worst][1], gain,
                    ps.v[worst].norm(), lim.dt, lim.reason.c_str());
      res.message = msg;
      break;
    }
    if (g_signal.load() != 0) {
      res.status = "interrupted";
      res.exit_code = 128 + g_signal.load();
      if (!last) write_frame();
      if (ck_every <= 0 || sim.step() % ck_every != 0) checkpoint();
      break;
    }
    if (tty) {
      const double w = wall();
      if (w - last_print > 0.5 || last) {
        last_print = w;
        const double frac = sim.time() / t_end, frac0 = t0 / t_end;
        const double sps = (sim.step() - step0) / std::max(w, 1e-9);
        std::fprintf(stderr, "\r[csph] %5.1f %%  t = %.4g s  step %ld  dt %.3g s (%s)  %.0f steps/s  ETA %s   ",
                     100.0 * frac, sim.time(), sim.step(), lim.dt, lim.reason.c_str(), sps,
                     clock_text(frac > frac0 ? w * (1.0 - frac) / (frac - frac0) : -1).c_str());
        std::fflush(stderr);
      }
    }
    if (ended_early) break;
  }
  if (tty) std::fprintf(stderr, "\n");
  if (ended_early && !opt.quiet)
    std::fprintf(stderr, "csph: the run ended at t = %.6g s, %.3g s after every projectile had perforated its target "
                         "with no contact active (time.end_after_perforation_s)\n",
                 sim.time(), sim.time() - settled_at);
  if (team != solver_threads) omp_set_num_threads(team = solver_threads);
  const double loop_wall = wall() - loop_wall0;
  writer.finish();  // every frame on disk before the summary says how many

  res.steps = sim.step();
  res.wall_seconds = wall_before + wall();
  const Energies en = sim.energies();
  const double e_scale = energy_scale(en);
  json s;
  s["status"] = res.status;
  if (!res.message.empty()) s["message"] = res.message;
  s["scene"] = scene.name;
  s["particles"] = res.particles;
  s["steps"] = res.steps;
  s["time_s"] = sim.time();
  if (ended_early)
    s["ended_early"] = {{"reason", "perforated"}, {"settled_s", settled_at}, {"time_s", sim.time()},
                        {"end_s", t_end}};
  s["wall_seconds"] = res.wall_seconds;
  s["particle_steps_per_second"] = double(res.particles) * double(res.steps) / std::max(res.wall_seconds, 1e-12);
  s["threads"] = omp_get_max_threads();
  s["instruction_set"] = to_string(active_isa());  // the pair loops' path (physics/pair_kernels.h)
  s["peak_memory_MB"] = double(peak_memory_kb()) / 1024.0;
  s["modules"] = sim.modules();
  s["neighbor_pairs"] = sim.neighbor_pairs();
  s["energy"] = {{"initial_J", e0_total},      {"final_J", en.total()},
                 {"kinetic_J", en.kinetic},      {"internal_J", en.internal},
                 {"contact_stored_J", en.contact}, {"contact_damped_J", en.damped},
                 {"wall_J", en.wall},
                 {"plastic_work_J", en.plastic},
                 // internal = shear_elastic + plastic work + the rest (volumetric strain energy
                 // and the heat of shocks and artificial viscosity)
                 {"internal_shear_elastic_J", en.shear_elastic},
                 {"internal_volumetric_and_heat_J", en.internal - en.shear_elastic - en.plastic},
                 {"relative_error", e_scale > 0 ? energy_error(en, created_is_exact()) / e_scale : 0.0},
                 {"created_exact", created_is_exact()},
                 {"max_relative_error", max_energy_err},
                 // What each boundary term did: the grips' work on the bodies, the contact's
                 // work from them, and the energy created (Energies::created: the contact's
                 // beyond its springs and dashpot, the walls'), its largest at a history row.
                 {"grip_work_J", en.grip},
                 {"contact_work_J", en.contact_work},
                 {"contact_created_J", en.contact_created()},
                 {"created_J", en.created()},
                 {"max_created_J", ds.max_created_J},
                 {"created_relative", e_scale > 0 ? ds.max_created_J / e_scale : 0.0}};
  if (e_scale > 0 && ds.max_created_J > kCreatedWarn * e_scale) {
    char w[600];
    std::snprintf(w, sizeof w,
                  "the %s created energy: %.3g J at most, %.2g %% of the initial energy (past %.0f %%; "
                  "energy.created_J, counted in energy.relative_error). %s",
                  sim.contact() && en.contact_created() > 0.0 ? "contact" : "boundary",
                  ds.max_created_J, 100.0 * ds.max_created_J / e_scale, 100.0 * kCreatedWarn,
                  sim.contact() ? created_advice(scene.contact.formulation).c_str() : "");
    s["warnings"].push_back(w);
    std::fprintf(stderr, "csph: warning: %s\n", w);
  }
  s["momentum_z_kgmps"] = {{"final", sim.momentum_z()}, {"abs_sum", sim.abs_momentum_z()}};
  s["time_step"] = {{"last_s", sim.last_limit().dt}, {"limited_by", reasons}};
  if (dt_watch.worst_ratio > 0.0) {
    const json& c = dt_collapse;
    s["time_step"]["collapse"] = c;
    char w[700];
    std::snprintf(w, sizeof w,
                  "the time step collapsed to %.3g s at t = %.4g s (step %ld), %.0fx below the median %.3g s of "
                  "the %d steps before, limited by %s%s%s%s (time_step.collapse in summary.json).",
                  c["dt_s"].get<double>(), c["time_s"].get<double>(), c["step"].get<long>(), dt_watch.worst_ratio,
                  c["median_dt_s"].get<double>(), DtWatch::kWindow, c["limited_by"].get<std::string>().c_str(),
                  c.contains("particle") ? (" at particle " + std::to_string(c["particle"].get<int>()) + " of body \"" +
                                            c["body"].get<std::string>() + "\"").c_str()
                                         : "",
                  c.contains("failed") && c["failed"].get<bool>() ? ", a failed particle" : "",
                  c.contains("speed_mps") ? (", moving at " + std::to_string(int(c["speed_mps"].get<double>())) + " m/s").c_str()
                                          : "");
    s["warnings"].push_back(w);
    std::fprintf(stderr, "csph: warning: %s\n", w);
  }
  for (const auto& w : scene.input_warnings) s["warnings"].push_back(w);
  // Run health: particles that left their body (Simulation::escapees, docs/stability.md).
  {
    const auto esc = sim.escapees();
    max_escaped = std::max(max_escaped, esc.total);
    ds.max_debris = std::max(ds.max_debris, esc.debris);
    s["escaped_particles"] = {{"final", esc.total}, {"final_isolated", esc.isolated},
                              {"final_fast", esc.fast}, {"max", max_escaped},
                              {"first_time_s", first_escape >= 0 ? json(first_escape) : json(nullptr)},
                              {"speed_limit_mps", esc.speed_limit}};
    // Failed particles that left their body: fracture debris, reported, not warned of.
    s["failed_debris"] = {{"final", esc.debris}, {"max", ds.max_debris}};
    if (max_escaped > 0) {
      char w[400];
      std::snprintf(w, sizeof w,
                    "%ld intact particles left their body (no neighbour of their own body within the kernel's "
                    "reach, or faster than %.3g m/s = %.0fx the largest initial speed), first at t = %.3g s; "
                    "%ld at the end. The run is not to be trusted there (docs/stability.md, run health).",
                    max_escaped, esc.speed_limit, Simulation::kFastFactor, first_escape, esc.total);
      s["warnings"].push_back(w);
      std::fprintf(stderr, "csph: warning: %s\n", w);  // even with --quiet: a warning
    }
  }
  if (sim.ghost_particles() > 0) s["wall_ghost_particles"] = sim.ghost_particles();
  if (sim.contact()) {
    s["contact"] = {{"formulation", scene.contact.formulation},
                    {"first_time_s", first_contact >= 0 ? json(first_contact) : json(nullptr)},
                    {"last_time_s", last_contact >= 0 ? json(last_contact) : json(nullptr)},
                    {"max_overlap_m", ds.max_overlap_m},
                    {"max_overlap_spacings", ds.max_overlap_spacings},
                    {"max_overlap_time_s", ds.max_overlap_time_s >= 0 ? json(ds.max_overlap_time_s) : json(nullptr)},
                    {"max_overlap_at_m", {ds.max_overlap_at[0], ds.max_overlap_at[1]}},
                    {"max_overlap_body", ds.max_overlap_body >= 0 && ds.max_overlap_body < int(scene.bodies.size())
                                             ? json(scene.bodies[ds.max_overlap_body].name)
                                             : json(nullptr)},
                    {"first_overlap_past_one_spacing_s",
                     ds.first_deep_overlap_s >= 0 ? json(ds.first_deep_overlap_s) : json(nullptr)}};
    if (ds.first_deep_overlap_s >= 0) {
      char w[400];
      std::snprintf(w, sizeof w,
                    "the bodies interpenetrated by more than one particle spacing (%.3g spacings, %.3g m, "
                    "deepest at t = %.3g s; first past one spacing at t = %.3g s): the contact "
                    "(contact.formulation \"%s\") did not hold there (docs/stability.md, contact at "
                    "penetration speeds). %s",
                    ds.max_overlap_spacings, ds.max_overlap_m, ds.max_overlap_time_s, ds.first_deep_overlap_s,
                    scene.contact.formulation.c_str(), overlap_advice(scene.contact.formulation).c_str());
      s["warnings"].push_back(w);
      std::fprintf(stderr, "csph: warning: %s\n", w);
    }
    if (sim.fixed_dt_over_contact() > 0) {
      char w[300];
      std::snprintf(w, sizeof w,
                    "on %ld steps the fixed time.dt_s was above the contact penalty's stability limit "
                    "(docs/stability.md): set time.dt_s to null for CFL steps, which respect it.",
                    sim.fixed_dt_over_contact());
      s["warnings"].push_back(w);
      std::fprintf(stderr, "csph: warning: %s\n", w);
    }
  }
  const auto& tm = sim.timers();
  s["timers_s"] = {{"neighbors", tm.neighbors}, {"material", tm.material}, {"continuum", tm.continuum},
                   {"contact", tm.contact},     {"update", tm.update}};
  s["frames"] = frames.size();
  s["output"] = stall.to_json(loop_wall, sim.step() - step0);
  write_profiles(sim, dir);
  if (!scene.checks.empty()) {  // history.csv is flushed after every row
    ContactTimes facts{first_contact, last_contact, {}};
    for (const auto& c : scene.checks) {
      if (c.target.empty() || facts.perforated.count(perforation_key(c.body, c.target))) continue;  // once a pair
      const BodyPair q = check_bodies(scene, c);
      const PerforationState st =
          perforation(sim.particles(), q.projectile, q.target, scene.bodies[q.projectile].velocity.normalized());
      facts.perforated[perforation_key(c.body, c.target)] = st.perforated;
      s["perforation"][perforation_key(c.body, c.target)] = {
          {"projectile", c.body}, {"target", c.target}, {"perforated", st.perforated},
          {"target_far_face_m", st.far_face}, {"projectile_lead_m", st.projectile_lead},
          {"target_remnant_particles", st.remnant_particles}, {"target_particles", st.target_particles}};
    }
    s["checks"] = evaluate_checks(scene, opt.out_dir, facts);
    if (!opt.quiet) std::fputs(check_report(s["checks"]).c_str(), stderr);
  }
  write_file_atomic((dir / "summary.json").string(), s.dump(2) + "\n");
  return res;
}

}  // namespace csph
