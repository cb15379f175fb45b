// asvsim-serve: the program behind `asvsim serve` (serve.cpp). The asvsim front
// end execs it with its own arguments, so that `asvsim run` and `asvsim batch`
// start without loading Qt, the adapters and the DDS libraries the service needs.
// Run by hand it takes the same command line: asvsim-serve serve SCENARIO ...

#include <CLI/CLI.hpp>

#include "asvsim/version.hpp"
#include "serve.hpp"

int main(int argc, char** argv) {
  constexpr int kExitBadInput = 2;
  CLI::App app{"asvsim: a simulator for small autonomous surface vehicles"};
  app.set_version_flag("--version", std::string("asvsim ") + asvsim::versionString());
  app.require_subcommand(1);
  CLI::App* serve = asvsim::cli::addServeCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  return serve->parsed() ? asvsim::cli::runServeCommand(argc, argv) : kExitBadInput;
}
