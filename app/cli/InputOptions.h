#pragma once
// The input every reading subcommand shares: FILE (any importable file, or nothing for the
// built-in face), --importer to force a reader and --read-option NAME=VALUE for its options, and
// --head NAME=VALUE for the built-in face's shape.

#include "model/formats/ProjectFile.h"
#include "model/generator/HeadGenerator.h"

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
  std::vector<std::string> head;            // NAME=VALUE: the built-in face's parameters

  void addTo(CLI::App& command);
  // Reads the file, printing the importer's warnings to stderr.
  model::LoadedProject load() const;
};

// "NAME=VALUE" items as the plugin interface takes them; throws std::invalid_argument.
std::map<std::string, std::string> optionText(const std::vector<std::string>& assignments);

// Adds --head NAME=VALUE (repeatable) to `command`, its help listing the parameters and ranges;
// model::parseHeadParameters reads what it collects.
void addHeadOption(CLI::App& command, std::vector<std::string>& head);

} // namespace mien::cli
