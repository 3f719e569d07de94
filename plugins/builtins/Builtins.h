#pragma once
// The plugins that come with Mien, linked statically: Mien projects, Waters' face data, OBJ, PLY,
// OFF and STL meshes and whatever Assimp reads (glTF, FBX, DAE, ...) in; OBJ and PLY meshes,
// glTF/GLB (expressions as morph targets, clips as animations) and Mien projects out; takes from
// Live Link Face, OpenFace and Rhubarb Lip Sync in as clips (plugins/clips).

#include "plugin/Plugin.h"

namespace mien::plugin
{

void registerBuiltins(Registry& registry);
// The registry a program uses: the built-ins, then the plugins in pluginFolders(installFolder).
std::unique_ptr<Registry> makeRegistry(const std::filesystem::path& installFolder = {});

} // namespace mien::plugin
