// navfeat: the one user-facing executable. Each module registers its own subcommands;
// this file only wires them together and turns library errors into messages.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "common/map/commands.h"
#include "dataset/commands.h"
#include "infer/commands.h"
#include "infer/eval/commands.h"
#include "sim/gen/commands.h"
#include "sim/run/commands.h"
#include "slam/commands.h"
#include "train/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "navfeat: simulate buildings, record labelled LiDAR / SLAM datasets, train and run\n"
      "detectors of closed rooms, open rooms and corridor openings in occupancy-grid maps."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "navfeat 0.1.0");
  navfeat::common::map::RegisterCommands(app);
  navfeat::sim::gen::RegisterCommands(app);
  navfeat::sim::run::RegisterCommands(app);
  navfeat::slam::RegisterCommands(app);
  navfeat::dataset::RegisterCommands(app);
  navfeat::train::RegisterCommands(app);
  navfeat::infer::RegisterCommands(app);
  navfeat::infer::eval::RegisterCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "navfeat: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
