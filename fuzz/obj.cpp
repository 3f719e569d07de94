// The OBJ reader (parseObj, as readObj and the obj-mesh importer after reading the file): v with
// optional r g b, vt, f in all its index forms, usemtl and mtllib. What it reads must be a
// well-formed face that saves as a project and loads back the same, as the obj-mesh importer
// makes it (FaceFuzz.h); and the mesh must write and read back bit for bit.

#include "FaceFuzz.h"
#include "model/formats/ObjFile.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  ObjContents obj;
  try
  {
    obj = parseObj(fuzz::text(data, size), "fuzz.obj");
  }
  catch (const FileFormatError& e)
  {
    fuzz::outcome("refused", e.what());
    return 0;
  }
  const TriangleMesh& mesh = obj.mesh;
  if (obj.materialLibraries.size() > 64)
  {
    fuzz::propertyFailed("more than 64 material libraries kept", std::to_string(obj.materialLibraries.size()));
  }
  std::ostringstream out;
  writeObj(out, {{"mesh", &mesh.restPositions(), nullptr, &mesh.triangles()}});
  try
  {
    const TriangleMesh back = parseObjMesh(out.str(), "written.obj");
    if (back.restPositions() != mesh.restPositions() || back.triangles() != mesh.triangles())
    {
      fuzz::propertyFailed("write -> read changed the mesh", out.str());
    }
  }
  catch (const FileFormatError& e)
  {
    fuzz::propertyFailed("a mesh that was read does not read back after writing", e.what());
  }
  // The face the obj-mesh importer (plugins/builtins) makes of it.
  Document doc;
  doc.face = meshOnlyFace(obj);
  fuzz::checkFace(doc.face, "fuzz.obj");
  fuzz::checkSavesAndLoadsBack(doc, ".");
  fuzz::outcome("accepted", std::to_string(mesh.vertexCount()) + " vertices, " + std::to_string(mesh.triangleCount()) +
                              " triangles, " + std::to_string(obj.parts.size()) + " parts" +
                              (obj.uvs.cols() > 0 ? ", UVs" : "") + (obj.colours.cols() > 0 ? ", colours" : ""));
  return 0;
}
