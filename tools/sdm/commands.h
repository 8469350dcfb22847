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

}  // namespace sdm::cli
