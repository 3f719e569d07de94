// STL, ASCII (one solid or several) and binary, through the stl-mesh importer: our reader
// (StlReader.cpp, which merges equal corners) and the triangulation. What is accepted must save
// as a project and load back the same (MeshFuzz.h).

#include "MeshFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makeStlImporter();
  mien::fuzz::importAndCheck(*importer, data, size, ".stl");
  return 0;
}
