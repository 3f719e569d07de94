#pragma once
// The input every reading subcommand shares: FILE (any importable file, or nothing for the
// built-in face), --importer to force a reader and --read-option NAME=VALUE for its options.

#include "model/formats/ProjectFile.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace mien::cli
{

struct InputOptions
{
  std::string file;
  std::string importer;                     // forced by name; empty: the best-scoring one
  std::vector<std::string> importerOptions; // NAME=VALUE

  void addTo(CLI::App& command);
  // Reads the file, printing the importer's warnings to stderr.
  model::LoadedProject load() const;
};

// "NAME=VALUE" items as the plugin interface takes them; throws std::invalid_argument.
std::map<std::string, std::string> optionText(const std::vector<std::string>& assignments);

} // namespace mien::cli
