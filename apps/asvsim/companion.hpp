#pragma once
// The programs asvsim starts: asvsim-serve (for `asvsim serve`) and asvsim-nav
// (for `serve --nav`). One search order for both (docs/architecture.md, *Programs*).

#include <string>

namespace asvsim::cli {

/// The executable `name`: the path in the environment variable `env_var` if
/// set, else `name` beside the running program (/proc/self/exe), else the first
/// executable `name` on PATH. Empty when none is found.
std::string findCompanionProgram(const char* name, const char* env_var);

/// `asvsim serve ...`: replaces this process with asvsim-serve, same pid and
/// arguments (`argv`, null-terminated as main's; argv[1] is "serve"). Returns only on failure, with the exit code
/// after the error is printed.
int execServeProgram(char** argv);

}  // namespace asvsim::cli
