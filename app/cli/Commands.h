#pragma once
// Subcommands of the `mien` program. Each registers itself on the app and returns the function
// that runs it after parsing (exit code; errors reach the user through exceptions in main).

#include <CLI/CLI.hpp>

#include <functional>

namespace mien::cli
{

using Runner = std::function<int()>;

Runner addInfoCommand(CLI::App& app);
Runner addExportCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addPluginsCommand(CLI::App& app);
Runner addImportCheckCommand(CLI::App& app);
Runner addDatasetCommand(CLI::App& app);
Runner addImportClipCommand(CLI::App& app);
Runner addExportClipCommand(CLI::App& app);
Runner addAnalyzeCommand(CLI::App& app);
Runner addRigCommand(CLI::App& app);
Runner addConformCommand(CLI::App& app);

} // namespace mien::cli
