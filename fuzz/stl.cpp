// STL, ASCII and binary, through the stl-mesh importer: our validator (StlValidation.cpp, which
// merges equal corners), then OpenMesh on the validated bytes. What is accepted must save as a
// project and load back the same (MeshFuzz.h).

#include "MeshFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makeStlImporter();
  mien::fuzz::importAndCheck(*importer, data, size, ".stl");
  return 0;
}
