#pragma once
// Opens whatever the user names: a Mien project, or a data set one of the readers knows (for now
// Waters' face data, an OBJ mesh); with no name, the built-in default face. The plugin registry (issue 7)
// chooses the reader. Shared by the command line and the workstation.

#include "model/formats/ProjectFile.h"
#include "model/generator/HeadGenerator.h"
#include "plugin/Plugin.h"

#include <filesystem>

namespace mien::app
{

// The program's plugin registry: built-ins, then MIEN_PLUGIN_PATH, then the install's folder.
plugin::Registry& registry();

// An empty path means the default face (generated with `head`); `importer` forces an importer by
// name; `options` are the importer's options as the user typed them (checked against its
// declaration).
model::LoadedProject loadDocument(const std::filesystem::path& path, const std::string& importer = {},
                                  const plugin::OptionText& options = {}, const model::HeadParameters& head = {});

} // namespace mien::app
