// csph: the command line. Subcommands: run, bench, and (with the renderer) render, compare, plot.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "io/dir_lock.h"
#include "io/files.h"
#include "io/run_files.h"
#include "run/driver.h"
#include "scene/json_reader.h"
#include "scene/scene.h"
#include "sim/simulation.h"

#ifdef CSPH_HAVE_RENDER
#include "render/commands.h"
#include "render/frame_sink.h"
#endif

int bench_modules_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
                       int threads, int repeats);
int bench_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
               const std::vector<int>& threads);
int bench_roofline_main(const std::vector<std::string>& scene_paths, const std::vector<std::vector<std::string>>& sets,
                        long steps, const std::vector<int>& threads);
int bench_scaling_main(const std::string& scene_path, const std::vector<std::string>& sets, long max_steps,
                       int threads, double min_particles, double max_particles, double seconds,
                       const std::string& csv_path);

int study_main(const std::string& scene_path, const std::vector<std::string>& varies,
               const std::vector<std::string>& sets, const std::string& out_dir, int jobs, bool quiet,
               const std::string& figure_format);
int validate_main(const std::string& matrix_path, bool quick, const std::string& out_dir,
                  const std::vector<std::string>& only, int jobs, bool quiet, bool reuse, bool convergence);

int main(int argc, char** argv) {
  CLI::App app{
      "csph — solid-mechanics SPH for impact and penetration between deformable bodies, with the\n"
      "contact algorithm of Seo, Min & Lee (Int. J. Impact Eng. 35, 2008). Renders off-screen."};
  app.require_subcommand(1);

  // --- run ---
  std::string scene_path, out_dir, restart_dir;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false, no_render = false;
  auto* run = app.add_subcommand("run", "Run a scene and write its outputs to --out DIR");
  run->add_option("scene", scene_path, "Scene file (JSON; keys in docs/scene.md)");
  run->add_option("--out,-o", out_dir, "Output directory (must be empty unless --overwrite)");
  run->add_option("--restart", restart_dir,
                  "Continue the run in DIR from its newest intact checkpoint (output.checkpoint_every_steps),\n"
                  "appending to its history and frames; --set may change only time.end_s, time.max_steps,\n"
                  "output.checkpoint_every_steps");
  run->add_option("--set", sets,
                  "Override a scene value: KEY=VALUE, KEY a dotted path (bodies.0.velocity),\n"
                  "VALUE JSON (--set resolution.h=2e-4, --set 'contact.method=\"rsph\"'). Repeatable.");
  run->add_flag("--quiet,-q", quiet, "No progress line");
  run->add_flag("--overwrite", overwrite, "Replace the outputs of an earlier run in DIR");
  run->add_flag("--no-render", no_render, "Write no PNG frames, whatever output.render says");

  // --- bench ---
  long bench_steps = 200;
  std::vector<int> bench_threads{1, 2};
  std::string bench_scene = "configs/rod_impact.json";
  std::vector<std::string> bench_sets;
  auto* bench = app.add_subcommand(
      "bench", "Measure particle-steps per second and peak memory of a scene (no output files but --csv)");
  bench->add_option("scene", bench_scene, "Scene file (default configs/rod_impact.json)");
  bench->add_option("--steps", bench_steps, "Steps to time (after 10 warm-up steps)");
  bench->add_option("--threads", bench_threads, "Thread counts to measure (default 1 2)");
  bench->add_option("--set", bench_sets, "Override a scene value, as for run");
  bool bench_modules = false;
  int bench_repeats = 2;
  bench->add_flag("--modules", bench_modules,
                  "Per-step cost of each optional module (plasticity, fracture, contact, artificial viscosity):\n"
                  "the scene as given against the scene with that module off (first --threads value)");
  bench->add_option("--repeats", bench_repeats, "With --modules: runs of each variant, the fastest is kept (default 2)");
  bool bench_roofline = false, bench_scaling = false;
  double bench_min_particles = 1e3, bench_max_particles = 1e6, bench_seconds = 3.0;
  std::string bench_csv = "scaling.csv";
  auto* roofline = bench->add_flag(
      "--roofline", bench_roofline,
      "Also pairs/s, flops/pair (src/app/bench_flops.h), GFLOP/s against the peak measured in the run (scalar and\n"
      "widest vector FMA loops), bytes/particle and the phase split, per --threads value. Without SCENE: the rod\n"
      "and the ball-plate with the ball on the plate (docs/performance.md)");
  auto* scaling = bench->add_flag(
      "--scaling", bench_scaling,
      "Time a step and memory against the particle count: SCENE refined through resolution.h from --min-particles\n"
      "to --max-particles in half decades, first --threads value, --steps at most a size; fitted exponents, --csv");
  scaling->excludes(roofline);
  bench->add_option("--min-particles", bench_min_particles, "With --scaling: the smallest size (default 1e3)");
  bench->add_option("--max-particles", bench_max_particles, "With --scaling: the largest size (default 1e6)");
  bench->add_option("--seconds", bench_seconds, "With --scaling: seconds of timed steps a size (default 3, at least 3 steps)");
  bench->add_option("--csv", bench_csv, "With --scaling: the table as CSV (default scaling.csv; \"\" for none)");

  // --- study ---
  std::string study_scene, study_out;
  std::vector<std::string> study_vary, study_sets;
  int study_jobs = 0;
  bool study_quiet = false;
  std::string study_figure = "png";
  auto* study = app.add_subcommand(
      "study", "Run a scene over a grid of values; DIR/study.csv (cost, check errors and health a run) and DIR/study.png");
  study->add_option("scene", study_scene, "Scene file; its \"checks\" give the accuracy metrics")->required();
  study->add_option("--vary", study_vary,
                    "KEY=V1,V2,…: values of one scene key (JSON, as for --set; commas inside [] or \"\"\n"
                    "stay in a value). Repeatable: the runs are the product of the lists.")
      ->required();
  study->add_option("--out,-o", study_out,
                    "Output directory (new or empty): DIR/run_NNN/, study.csv, study.png (and convergence.csv\n"
                    "when resolution.h is varied over three or more values)")
      ->required();
  study->footer(
      "study.csv: a row a run: run, the varied values, status, exit_code, particles, steps, wall_s, cpu_s,\n"
      "particle_steps_per_s, peak_memory_MB, threads, <check>.value and <check>.relative_error a check,\n"
      "max_abs_relative_error, pareto, message, then the run's health from its summary.json: escaped_max,\n"
      "debris_max, overlap_max_spacings, energy_error_max, energy_created, warnings and health: \"ok\" or\n"
      "\"fail: <reasons>\" when a completed run had escaped particles, an overlap past 1 particle spacing,\n"
      "an energy error past 1 % or created energy past 1 % of the initial (empty for a run not completed).\n"
      "csph plot --study DIR --fit refuses failing runs unless --keep-unhealthy.\n"
      "convergence.csv (--vary resolution.h with three or more values; runs grouped by the other axes'\n"
      "values): for each check's value, from the three finest completed runs of a group, the observed order\n"
      "p, the Richardson-extrapolated value and the fine-grid GCI (Celik et al., J. Fluids Eng. 130 (2008)\n"
      "078001), or \"not converged\" (oscillatory, no difference, p outside [0.5, 8]); printed at the end.");
  study->add_option("--set", study_sets, "Override a scene value for every run, as for run");
  study->add_option("--jobs,-j", study_jobs,
                    "Runs at once, the cores shared among them (default: as many as cores, one thread\n"
                    "each; measured 8x faster than one two-thread run at a time on the shared 2-core\n"
                    "machine, docs/accuracy.md)");
  study->add_flag("--quiet,-q", study_quiet, "No progress line or report");
  study->add_option("--figure", study_figure,
                    "Format of the error-against-cost figure DIR/study.<FORMAT>: png, or pdf/svg as vector\n"
                    "graphics (text stays text)")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str()
      ->type_name("FORMAT");

  // --- validate ---
  std::string validate_matrix = "configs/validation/matrix.json", validate_out;
  std::vector<std::string> validate_cases;
  bool validate_quick = false, validate_quiet = false, validate_reuse = false, validate_convergence = false;
  int validate_jobs = 0;
  auto* validate = app.add_subcommand(
      "validate", "The validation matrix: each case under each preset; DIR/validation.md, .csv and .png");
  validate->add_option("--out,-o", validate_out, "Output directory (new or empty): DIR/<case>/ (a study each), "
                                                 "validation.csv, validation.md, validation.png")
      ->required();
  validate->add_flag("--quick", validate_quick,
                     "The matrix's quick size (coarse, seconds a run: the default test suite's); else its full size");
  validate->add_option("--matrix", validate_matrix, "The matrix file (cases, their scenes and sizes)")
      ->capture_default_str();
  validate->add_option("--cases", validate_cases, "Only these cases (names in the matrix file)")->delimiter(',');
  validate->add_option("--jobs,-j", validate_jobs, "Runs at once, as for study (default: one single-thread run a core)");
  validate->add_flag("--quiet,-q", validate_quiet, "No report");
  validate->add_flag("--convergence", validate_convergence,
                     "Each preset also at 2h and sqrt(2) h: beside each error its grid convergence index and observed\n"
                     "order, or \"not converged\" (three times the runs)");
  validate->add_flag("--reuse", validate_reuse, "Gather the studies DIR/<case>/ already holds; run only the missing cases");
  validate->footer(
      "Each case is a csph study over the presets of the matrix file (DIR/<case>/study.csv, health and all).\n"
      "validation.md ranks the presets by their worst |relative error| over every referenced check (a run\n"
      "not completed or unhealthy counts as unbounded) with their cost against the paper preset's, and\n"
      "names the recommended default: the smallest worst error at no more than 2x the paper's cost.\n"
      "Exit 0 when every run completed healthy, 1 when all completed but some are unhealthy, 3 when a run\n"
      "did not complete (docs/accuracy.md, the validation matrix).");

#ifdef CSPH_HAVE_RENDER
  csph::render::add_commands(app);
#endif

  CLI11_PARSE(app, argc, argv);
  // Past a file-size limit (ulimit -f) writes fail with EFBIG and are reported, not a crash.
  std::signal(SIGXFSZ, SIG_IGN);

  try {
    if (*run) {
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
    if (*validate)
      return validate_main(validate_matrix, validate_quick, validate_out, validate_cases, validate_jobs, validate_quiet,
                           validate_reuse, validate_convergence);
    if (*study) return study_main(study_scene, study_vary, study_sets, study_out, study_jobs, study_quiet,
                                       study_figure);
    if (*bench && bench_modules)
      return bench_modules_main(bench_scene, bench_sets, bench_steps, bench_threads.front(), std::max(1, bench_repeats));
    if (*bench && bench_roofline) {
      if (bench->count("scene")) return bench_roofline_main({bench_scene}, {bench_sets}, bench_steps, bench_threads);
      // Both scenes; the ball placed on the plate so that contact and yielding are timed.
      std::vector<std::string> ball_sets{"bodies.0.shape.center=[0,5.0e-3]"};
      ball_sets.insert(ball_sets.end(), bench_sets.begin(), bench_sets.end());
      return bench_roofline_main({"configs/rod_impact.json", "configs/ball_plate.json"}, {bench_sets, ball_sets},
                                 bench_steps, bench_threads);
    }
    if (*bench && bench_scaling)
      return bench_scaling_main(bench_scene, bench_sets, bench_steps, bench_threads.front(), bench_min_particles,
                                bench_max_particles, bench_seconds, bench_csv);
    if (*bench) return bench_main(bench_scene, bench_sets, bench_steps, bench_threads);
  } catch (const csph::SceneError& e) {
    std::fprintf(stderr, "csph: error: %s\n", e.what());
    return 2;
  } catch (const csph::CheckpointError& e) {
    std::fprintf(stderr, "csph: error: checkpoint %s\n", e.what());
    return 2;
  } catch (const csph::RunFileError& e) {
    std::fprintf(stderr, "csph: error: %s\n", e.what());
    return 2;
  } catch (const csph::IoError& e) {
    std::fprintf(stderr, "csph: error: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csph: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
