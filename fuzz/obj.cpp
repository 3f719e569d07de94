// The strict OBJ reader (parseObjMesh, as readObjMesh after reading the file). A mesh that
// loads must write and read back bit for bit.

#include "FuzzSupport.h"
#include "ObjFile.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  try
  {
    const TriangleMesh mesh = parseObjMesh(fuzz::text(data, size), "fuzz.obj");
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
  }
  catch (const FileFormatError&)
  {
  }
  return 0;
}
