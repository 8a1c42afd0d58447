// csph: the command line. Subcommands: run, bench, study, validate, and (with the renderer, render/
// commands.cpp) render, compare, plot, outline.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "io/checkpoint.h"
#include "io/files.h"
#include "io/json_reader.h"
#include "io/run_files.h"

#ifdef CSPH_HAVE_RENDER
#include "render/commands.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "csph — solid-mechanics SPH for impact and penetration between deformable bodies, with the\n"
      "contact algorithm of Seo, Min & Lee (Int. J. Impact Eng. 35, 2008). Renders off-screen."};
  app.require_subcommand(1);

  csph::app::Action action;
  csph::app::add_run_command(app, action);
  csph::app::add_bench_command(app, action);
  csph::app::add_study_command(app, action);
  csph::app::add_validate_command(app, action);
#ifdef CSPH_HAVE_RENDER
  csph::render::add_commands(app);
#endif

  CLI11_PARSE(app, argc, argv);
  // Past a file-size limit (ulimit -f) writes fail with EFBIG and are reported, not a crash.
  std::signal(SIGXFSZ, SIG_IGN);

  if (!action) return 0;  // a renderer's subcommand: it did its work in its callback
  try {
    return action();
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
