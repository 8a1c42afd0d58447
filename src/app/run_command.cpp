// csph run: a scene through the run loop into --out DIR (or --restart DIR: on from its newest
// checkpoint), with the renderer's frames when it is built in.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "io/dir_lock.h"
#include "io/files.h"
#include "io/run_files.h"
#include "run/driver.h"
#include "scene/scene.h"
#include "sim/simulation.h"

#ifdef CSPH_HAVE_RENDER
#include "render/frame_sink.h"
#endif

namespace csph::app {

namespace {

struct RunArgs {
  std::string scene_path, out_dir, restart_dir;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false, no_render = false;
};

int run_command(RunArgs a) {
  std::string& scene_path = a.scene_path;
  std::string& out_dir = a.out_dir;
  const std::string& restart_dir = a.restart_dir;
  const std::vector<std::string>& sets = a.sets;
  const bool quiet = a.quiet, overwrite = a.overwrite;
#ifdef CSPH_HAVE_RENDER
  const bool no_render = a.no_render;
#endif
  const bool restart = !restart_dir.empty();
  if (restart == !scene_path.empty() || (!restart && out_dir.empty()) || (restart && !out_dir.empty())) {
    std::fprintf(stderr, "csph run: give SCENE --out DIR, or --restart DIR\n");
    return 2;
  }
  csph::CheckpointData checkpoint;
  csph::DirLock lock;  // one writer per directory, held until the process ends
  if (restart) {
    std::error_code ec;
    if (!std::filesystem::is_directory(restart_dir, ec))
      throw csph::RunFileError(restart_dir + ": expected the output directory of a run to restart");
    lock = csph::DirLock(restart_dir, "csph run --restart");
    out_dir = restart_dir;
    std::string file, log;
    checkpoint = csph::find_restart_checkpoint(restart_dir, file, log);
    if (!log.empty()) std::fprintf(stderr, "csph: %s", log.c_str());
    if (!quiet) std::fprintf(stderr, "csph: restarting from %s\n", file.c_str());
    scene_path = file;
  }
  const csph::SceneDesc scene =
      restart ? csph::checkpoint_scene(checkpoint, scene_path, sets) : csph::load_scene(scene_path, sets);
  csph::Simulation sim(scene);  // lays out the particles: a refused scene writes nothing
  if (!restart) lock = csph::prepare_output_dir(out_dir, overwrite);
  csph::RunOptions opt;
  if (restart) opt.restart = &checkpoint;
  opt.out_dir = out_dir;
  opt.quiet = quiet;
  opt.overwrite = overwrite;
#ifdef CSPH_HAVE_RENDER
  std::unique_ptr<csph::render::FrameSink> sink;
  if (scene.output.render.enabled && !no_render) {
    sink = std::make_unique<csph::render::FrameSink>(scene.output.render, out_dir);
    opt.on_frame = [&sink](const csph::SharedSnapshot& s, long index) { sink->submit(s, index); };
    opt.consumer_busy = [&sink] { return sink->busy(); };
    opt.frame_fields = scene.output.render.fields;
  }
#endif
  csph::install_interrupt_handlers();
  const csph::RunResult r = csph::run_scene(sim, opt);
#ifdef CSPH_HAVE_RENDER
  if (sink) sink->finish();
#endif
  if (!r.message.empty()) std::fprintf(stderr, "csph: %s\n", r.message.c_str());
  if (!quiet)
    std::fprintf(stderr, "csph: %s: %zu particles, %ld steps in %.1f s (%.3g particle-steps/s); outputs in %s\n",
                 r.status.c_str(), r.particles, r.steps, r.wall_seconds,
                 double(r.particles) * double(r.steps) / std::max(r.wall_seconds, 1e-9), out_dir.c_str());
  return r.exit_code;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto st = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a scene and write its outputs to --out DIR");
  run->add_option("scene", st->scene_path, "Scene file (JSON; keys in docs/scene.md)");
  run->add_option("--out,-o", st->out_dir, "Output directory (must be empty unless --overwrite)");
  run->add_option("--restart", st->restart_dir,
                  "Continue the run in DIR from its newest intact checkpoint (output.checkpoint_every_steps),\n"
                  "appending to its history and frames; --set may change only time.end_s, time.max_steps,\n"
                  "output.checkpoint_every_steps");
  run->add_option("--set", st->sets,
                  "Override a scene value: KEY=VALUE, KEY a dotted path (bodies.0.velocity),\n"
                  "VALUE JSON (--set resolution.h=2e-4, --set 'contact.method=\"rsph\"'). Repeatable.");
  run->add_flag("--quiet,-q", st->quiet, "No progress line");
  run->add_flag("--overwrite", st->overwrite, "Replace the outputs of an earlier run in DIR");
  run->add_flag("--no-render", st->no_render, "Write no PNG frames, whatever output.render says");

  run->callback([st, &action] { action = [st] { return run_command(*st); }; });
}

}  // namespace csph::app
