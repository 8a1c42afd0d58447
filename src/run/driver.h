// The run driver: advances a Simulation to the scene's end time and writes its outputs —
// DIR/scene.json (resolved scene), DIR/vtp/frame_NNNNN.vtp + DIR/frames.pvd, DIR/history.csv,
// DIR/summary.json — with a progress line on a terminal, instability detection, clean
// interruption (SIGINT/SIGTERM) and checkpoints (DIR/checkpoint/) to restart from.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/checkpoint.h"
#include "io/dir_lock.h"
#include "io/snapshot.h"
#include "scene/scene.h"

namespace csph {

struct RunOptions {
  std::string out_dir;
  bool quiet = false;
  bool overwrite = false;
  // Called with each output frame and its index in the series (e.g. the renderer), the
  // snapshot shared with the .vtp writer.
  std::function<void(const SharedSnapshot&, long index)> on_frame;
  // Whether the frame consumer is at work on a thread of its own (the renderer drawing). While
  // it is, the solver runs one OpenMP thread fewer, so that on a machine of as many cores as
  // solver threads the consumer has a core to itself: a core it had to share with a solver
  // thread would hold back every barrier of the step (summary.json "output" counts the steps
  // run so). The consumer's thread should be background work (core/background_thread.h).
  std::function<bool()> consumer_busy;
  // Continue the run of out_dir from this checkpoint (see find_restart_checkpoint): the
  // simulation must be built from the checkpoint's scene; history.csv and the frame series are
  // cut back to the checkpoint's step and appended to.
  const CheckpointData* restart = nullptr;
  // Fields the frame consumer needs beyond the scene's output.fields.
  std::vector<std::string> frame_fields;
};

struct RunResult {
  std::string status;  // "completed", "unstable", "interrupted", "error"
  int exit_code = 0;   // 0, 3 (unstable), 130/143 (interrupted)
  long steps = 0;
  std::size_t particles = 0;
  double wall_seconds = 0.0;
  std::string message;
};

// Creates `dir`, takes its one-writer lock (io/dir_lock.h) and checks it may be written (empty
// but for the lock, or `overwrite`). Throws DirLockError if another process writes into it,
// IoError otherwise; a refused directory is left as it was.
DirLock prepare_output_dir(const std::string& dir, bool overwrite);

// The driver's record of a checkpoint ("driver"): what a restart needs to continue as if never
// stopped.
struct DriverState {
  std::vector<std::pair<double, std::string>> frames;  // time and file of each frame written
  double next_history_s = 0.0, next_frame_s = 0.0;
  double first_contact_s = -1.0, last_contact_s = -1.0;
  double max_energy_error = 0.0, initial_energy_J = 0.0, energy_scale_J = 0.0;
  long max_escaped = 0;          // run health: most particles out of their body at a history row
  double first_escape_s = -1.0;  // when the first left (−1: none)
  long max_debris = 0;           // most failed particles out of their body (fracture debris)
  double max_created_J = 0.0;    // most energy created (Energies::created) at a history row
  // Contact overlap (Contact::max_overlap_m), every step: the deepest and when; the first time
  // past one spacing (−1: never).
  double max_overlap_m = 0.0, max_overlap_spacings = 0.0, max_overlap_time_s = -1.0;
  double first_deep_overlap_s = -1.0;
  Vec2 max_overlap_at{0.0, 0.0};  // where the deepest was (the particle's position), m
  int max_overlap_body = -1;
  std::map<std::string, long> limited_by;  // time-step criterion -> steps it set
  double wall_seconds = 0.0;               // of the runs so far

  nlohmann::json to_json() const;
  // Parses the record: CheckpointError on text that is not JSON, a missing key, a value of the
  // wrong type, a time that is not finite or a frame not named vtp/frame_NNNNN.vtp in order
  // (frames.pvd is rewritten from these names: they must stay inside the run directory).
  static DriverState parse(const std::string& text);
};

class Simulation;
// Runs a constructed simulation (construction validates the particle layout, so do it before
// creating the output directory: a refused scene writes nothing).
RunResult run_scene(Simulation& sim, const RunOptions& opt);

// The newest checkpoint in DIR/checkpoint/ that reads back intact. A truncated or corrupted
// one is reported on `log` (one line each) and the one before it is tried. Throws
// CheckpointError (naming every file refused and why) if none is usable. `file` receives the path of the one returned.
CheckpointData find_restart_checkpoint(const std::string& dir, std::string& file, std::string& log);
// The scene stored in a checkpoint (parsed as a scene file would be, `overrides` applied;
// only time.end_s, time.max_steps and output.checkpoint_every_steps may be changed).
SceneDesc checkpoint_scene(const CheckpointData& ck, const std::string& file,
                           const std::vector<std::string>& overrides);

// Installs SIGINT/SIGTERM handlers that ask the running loop to stop after the current step.
void install_interrupt_handlers();

}  // namespace csph
