// OFF and COFF through the off-mesh importer: our validator (OffValidation.cpp), then OpenMesh
// on the validated bytes with comments blanked. What is accepted must save as a project and
// load back the same (MeshFuzz.h).

#include "MeshFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makeOffImporter();
  mien::fuzz::importAndCheck(*importer, data, size, ".off");
  return 0;
}
