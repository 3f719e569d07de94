#pragma once
// Built-in importers for mesh files: PLY, OFF and STL through our own readers (PolygonMesh.h),
// and everything else Assimp reads (glTF/GLB, FBX, DAE, 3DS, ...), morph targets included. Each
// gives a mesh only: no muscles, tags or eyes.

#include "plugin/Plugin.h"

namespace mien::plugin
{

std::unique_ptr<Importer> makePlyImporter();
std::unique_ptr<Importer> makeOffImporter();
std::unique_ptr<Importer> makeStlImporter();
std::unique_ptr<Importer> makeAssimpImporter();

// A document holding only `mesh` (and its colours): the rig's jaw and eyelid tags cleared, as
// for OBJ meshes, so nothing refers to tags the face lacks.
model::Document meshOnlyDocument(model::TriangleMesh mesh);

} // namespace mien::plugin
