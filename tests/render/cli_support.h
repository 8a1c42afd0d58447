// Runs `csph ARGS…` through CLI11 with the render commands, as main() would; returns the status.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "render/commands.h"

namespace csph::render::test {

inline int run_cli(std::vector<std::string> args) {
  CLI::App app{"csph"};
  app.require_subcommand(1);
  add_commands(app);
  args.insert(args.begin(), "csph");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}

}  // namespace csph::render::test
