#pragma once
// One function per subcommand: each registers its options on the app and its callback runs it.
#include <CLI/CLI.hpp>

namespace sdm::cli {

void addInfoCommand(CLI::App& app);
void addConvertCommand(CLI::App& app);
void addPrimitiveCommand(CLI::App& app);
void addFitCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addAverageCommand(CLI::App& app);
void addDevicesCommand(CLI::App& app);
void addBatchCommand(CLI::App& app);

/// Thrown by a command that ends with an exit code of its own (sdm batch: 3 when items failed).
struct CommandExit {
  int code;
};

}  // namespace sdm::cli
