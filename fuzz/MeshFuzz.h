#pragma once
// The mesh importer targets share this: import the input through the importer's plugin entry
// point (readWith, options checked as the program does), refuse only with an error naming the
// file, and check that what is imported is a well-formed face that saves as a project and loads
// back to the same document.

#include "FaceFuzz.h"
#include "meshes/MeshImporters.h"
#include "model/base/TemporaryFile.h"

#include <string>

namespace mien::fuzz
{

// Writes the input as input<extension> in a folder of its own (removed again when done, so the
// folder holds nothing but the input: a file the input refers to, a texture or buffer, is never
// found there but itself), imports it with `importer` and checks the result.
inline void importAndCheck(const plugin::Importer& importer, const std::uint8_t* data, std::size_t size,
                           const std::string& extension)
{
  const model::TemporaryFile input(text(data, size), extension, "mien-fuzz");
  plugin::ImportResult result;
  try
  {
    result = plugin::readWith(importer, input.path());
  }
  catch (const std::exception& e)
  {
    refusalNamesTheFile(e, input.path());
    return;
  }
  const model::Face& face = result.document.face;
  checkFace(face, input.path().string());
  checkSavesAndLoadsBack(result.document, input.path().parent_path());
  outcome("accepted", std::to_string(face.mesh.vertexCount()) + " vertices, " +
                        std::to_string(face.mesh.triangleCount()) + " triangles, " + std::to_string(face.parts.size()) +
                        " parts, " + std::to_string(face.morphTargets.size()) + " morph targets" +
                        (face.uvs.cols() > 0 ? ", UVs" : "") + (face.skinColours.cols() > 0 ? ", colours" : ""));
}

} // namespace mien::fuzz
