#pragma once
// `asvsim batch` and `asvsim merge`: campaigns of many seeded runs (docs/batch.md).

#include <CLI/CLI.hpp>

namespace asvsim::cli {

CLI::App* addBatchCommand(CLI::App& app);
int runBatchCommand();

CLI::App* addMergeCommand(CLI::App& app);
int runMergeCommand();

}  // namespace asvsim::cli
