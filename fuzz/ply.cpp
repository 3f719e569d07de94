// PLY, ASCII and binary (both byte orders), through the ply-mesh importer: our reader
// (PlyReader.cpp, PlyHeader.cpp, PlyBody.cpp) and the triangulation. What is accepted must save
// as a project and load back the same (MeshFuzz.h).

#include "MeshFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makePlyImporter();
  mien::fuzz::importAndCheck(*importer, data, size, ".ply");
  return 0;
}
