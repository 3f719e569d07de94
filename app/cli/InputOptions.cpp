#include "cli/InputOptions.h"

#include "common/DocumentLoader.h"

#include <iostream>

namespace mien::cli
{

void InputOptions::addTo(CLI::App& command)
{
  command.add_option("FILE", file,
                     "A Mien project (.mien), a mesh (OBJ, PLY, OFF, STL, glTF, FBX, ...) or a Waters face "
                     "data folder (default: the built-in face)");
  command.add_option("--importer", importer, "Read FILE with this importer (`mien plugins` lists them)");
  command.add_option("--read-option", importerOptions,
                     "NAME=VALUE: an option of the importer (`mien plugins` lists them); repeatable");
}

model::LoadedProject InputOptions::load() const
{
  model::LoadedProject loaded = app::loadDocument(file, importer, optionText(importerOptions));
  for (const std::string& warning : loaded.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  return loaded;
}

std::map<std::string, std::string> optionText(const std::vector<std::string>& assignments)
{
  std::map<std::string, std::string> text;
  for (const std::string& assignment : assignments)
  {
    auto [name, value] = plugin::splitOption(assignment);
    text[name] = value;
  }
  return text;
}

} // namespace mien::cli
