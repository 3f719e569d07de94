// OFF and COFF through the off-mesh importer: our reader (OffReader.cpp) and the triangulation
// (PolygonMeshImporters.cpp). What is accepted must save as a project and load back the same
// (MeshFuzz.h).

#include "MeshFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makeOffImporter();
  mien::fuzz::importAndCheck(*importer, data, size, ".off");
  return 0;
}
