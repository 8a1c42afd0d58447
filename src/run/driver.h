// The run driver: advances a Simulation to the scene's end time and writes its outputs —
// DIR/scene.json (resolved scene), DIR/vtp/frame_NNNNN.vtp + DIR/frames.pvd, DIR/history.csv,
// DIR/summary.json — with a progress line on a terminal, instability detection and clean
// interruption (SIGINT/SIGTERM).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/snapshot.h"
#include "scene/scene.h"

namespace csph {

struct RunOptions {
  std::string out_dir;
  bool quiet = false;
  bool overwrite = false;
  // Called with each output frame (e.g. the renderer); may keep the snapshot.
  std::function<void(const Snapshot&)> on_frame;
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

// Checks that `dir` may be written (empty, or `overwrite`); creates it. Throws IoError.
void prepare_output_dir(const std::string& dir, bool overwrite);

class Simulation;
// Runs a constructed simulation (construction validates the particle layout, so do it before
// creating the output directory: a refused scene writes nothing).
RunResult run_scene(Simulation& sim, const RunOptions& opt);

// Installs SIGINT/SIGTERM handlers that ask the running loop to stop after the current step.
void install_interrupt_handlers();

}  // namespace csph
