#pragma once
// The project file (.mien): one JSON document, {"format": "mien", "version": 1, ...}, holding
// the mesh (embedded, or a path relative to the project), the eyes, tags, rig, expression
// library and clips. Loading validates everything before anything is returned, so a bad file
// never half-loads; errors name the file, the JSON pointer of the bad field and what was
// expected. Saving is atomic and keeps the previous file as .bak; save -> load -> save is
// byte-identical.

#include "model/animation/MorphAnimation.h"
#include "model/document/Document.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mien::model
{

inline constexpr int projectFormatVersion = 1;

struct LoadedProject
{
  Document document;
  std::vector<std::string> warnings; // e.g. expression values for primitives the rig lacks
  // A mesh file's animations of its morph-target weights (glTF, FBX), for expression analysis;
  // a project does not keep them.
  std::vector<MorphAnimation> morphAnimations;
};

// Throws FileFormatError (see JsonReader.h) for anything wrong with the file.
LoadedProject loadProject(const std::filesystem::path& path);
// `sourceName` prefixes error messages; a mesh path is resolved against `baseDir`.
LoadedProject parseProject(const std::string& text, const std::string& sourceName,
                           const std::filesystem::path& baseDir);

// The texture path as the face holds it. An embedded image (Face::baseColourImage) is left out:
// only saveProject can keep it, in a file beside the project.
std::string projectToText(const Document& document);
// For a project in `folder`: a texture path in that folder or below is written relative to it
// (as loading resolves it), any other absolute.
std::string projectToText(const Document& document, const std::filesystem::path& folder);

// An expression library on its own ({"format": "mien-library", "version": 1, "expressions": [...]}),
// for import/export and for the default face's library. Values for primitives `primitives` lacks
// are kept and reported in `warnings`.
ExpressionLibrary parseLibrary(const std::string& text, const std::string& sourceName, const PrimitiveSet& primitives,
                               std::vector<std::string>& warnings);
std::string libraryToText(const ExpressionLibrary& library);
// Atomic (AtomicFile.h): the new file is written beside, read back and loaded, and only then
// renamed over `path`; the file it replaces stays as `<path>.bak` (the previous version, kept).
// Throws std::runtime_error naming the file; `path` is then unchanged. An embedded base-colour
// image is first written beside it (imagePathBeside: "<stem>.texture.png"), the same way, and
// `mesh.texture` names that file; the loaded project then has the path, not the bytes.
// `keepBackup` false: no .bak (the workstation's recovery file).
void saveProject(const Document& document, const std::filesystem::path& path, bool keepBackup = true);

} // namespace mien::model
