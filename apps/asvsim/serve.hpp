#pragma once
// `asvsim serve`: the simulator as a service (src/service).

#include <CLI/CLI.hpp>

namespace asvsim::cli {

/// Adds the `serve` subcommand to the app; `run` is set to the function that
/// runs it once the command line is parsed.
CLI::App* addServeCommand(CLI::App& app);
/// Runs `serve` with the parsed arguments; returns the exit code.
int runServeCommand(int argc, char** argv);

}  // namespace asvsim::cli
