#include "cli/InputOptions.h"

#include "common/DocumentLoader.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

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
  addHeadOption(command, head);
}

model::LoadedProject InputOptions::load() const
{
  if (!head.empty() && !file.empty())
  {
    throw std::invalid_argument("--head shapes the built-in face; it does not go with FILE (" + file + ")");
  }
  model::LoadedProject loaded =
    app::loadDocument(file, importer, optionText(importerOptions), model::parseHeadParameters(head));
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

void addHeadOption(CLI::App& command, std::vector<std::string>& head)
{
  std::string help = "NAME=VALUE[,NAME=VALUE...]: the built-in face's shape; repeatable. Parameters (range, 0 or 1 "
                     "the default head):";
  for (const model::HeadParameterInfo& info : model::headParameterTable())
  {
    std::ostringstream range;
    range << info.low << ".." << info.high;
    help += "\n  " + std::string(info.name) + " (" + range.str() + "): " + std::string(info.description);
  }
  help += "\n  triangles (" + std::to_string(model::minHeadTriangles) + ".." + std::to_string(model::maxHeadTriangles) +
          "): about this many skin triangles";
  command.add_option("--head", head, help);
}

} // namespace mien::cli
