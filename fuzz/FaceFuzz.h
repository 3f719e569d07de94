#pragma once
// Checks on a face a reader made (FuzzSupport.h's properties, for meshes): well formed, and it
// saves as a project that loads back to the same document.

#include "FuzzSupport.h"
#include "model/formats/ProjectFile.h"

#include <string>
#include <vector>

namespace mien::fuzz
{

inline void checkFace(const model::Face& face, const std::string& what)
{
  const Eigen::Index n = face.mesh.vertexCount();
  if (n == 0 || face.mesh.triangleCount() == 0)
  {
    propertyFailed("an import was accepted without vertices or triangles", what);
  }
  if (face.skinColours.cols() != 0 && (face.skinColours.cols() != n || (face.skinColours.array() < 0.0f).any() ||
                                       (face.skinColours.array() > 1.0f).any()))
  {
    propertyFailed("skin colours not one per vertex in 0..1", what);
  }
  if (face.uvs.cols() != 0 && (face.uvs.cols() != n || !face.uvs.allFinite()))
  {
    propertyFailed("texture coordinates not one finite (u, v) per vertex", what);
  }
  std::vector<char> used(static_cast<size_t>(face.mesh.triangleCount()), 0);
  for (const model::MeshPart& part : face.parts)
  {
    if (part.name.empty() || part.triangles.empty())
    {
      propertyFailed("a part without a name or triangles", what);
    }
    for (size_t i = 0; i < part.triangles.size(); ++i)
    {
      const int t = part.triangles[i];
      if (t < 0 || t >= face.mesh.triangleCount() || (i > 0 && part.triangles[i - 1] >= t) ||
          used[static_cast<size_t>(t)]++ != 0)
      {
        propertyFailed("part \"" + part.name + "\": triangles out of range, unsorted or in two parts", what);
      }
    }
  }
  for (const model::MorphTarget& target : face.morphTargets)
  {
    if (target.name.empty() || target.deltas.cols() != n || !target.deltas.allFinite())
    {
      propertyFailed("morph target \"" + target.name + "\": not one finite delta per vertex", what);
    }
  }
}

// What an importer accepted, saved as a project, must load back the same (baseDir: where a
// relative texture path resolves, the input's folder).
inline void checkSavesAndLoadsBack(const model::Document& doc, const std::filesystem::path& baseDir)
{
  std::string saved;
  try
  {
    saved = model::projectToText(doc);
  }
  catch (const std::exception& e)
  {
    propertyFailed("an imported document cannot be saved as a project", e.what());
  }
  // An embedded image is kept only by saveProject, in a file beside the project (not here).
  model::Document expected = doc;
  expected.face.baseColourImage = {};
  try
  {
    if (!(model::parseProject(saved, "saved.mien", baseDir).document == expected))
    {
      propertyFailed("an imported document saved as a project loads back different", saved);
    }
  }
  catch (const model::FileFormatError& e)
  {
    propertyFailed("an imported document saved as a project does not load", e.what());
  }
}

} // namespace mien::fuzz
