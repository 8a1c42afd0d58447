// The csph command line, one file a subcommand: each add_*_command adds its subcommand and
// options to the app and, when that subcommand is the one given, sets `action` to what it runs
// (main.cpp parses, then runs the action and turns its errors into the exit codes docs/scene.md
// lists). The renderer's subcommands are render/commands.h's.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace csph::app {

using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);       // run_command.cpp
void add_bench_command(CLI::App& app, Action& action);     // bench.cpp
void add_study_command(CLI::App& app, Action& action);     // study.cpp
void add_validate_command(CLI::App& app, Action& action);  // validate.cpp

}  // namespace csph::app

// The subcommands' work, callable without the command line (tests, validate runs studies).
int bench_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
               const std::vector<int>& threads);
int bench_modules_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
                       int threads, int repeats);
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
