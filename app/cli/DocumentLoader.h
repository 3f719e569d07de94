#pragma once
// Opens whatever the user names: a Mien project, or a data set one of the readers knows (for now
// Waters' face data); with no name, the built-in default face. The plugin registry (issue 7)
// will take this over.

#include "ProjectFile.h"

#include <filesystem>

namespace mien::cli
{

// An empty path means the default face.
LoadedProject loadDocument(const std::filesystem::path& path);

} // namespace mien::cli
