// The expression-library reader (parseLibrary). A library that loads must save and load back
// unchanged.

#include "FuzzSupport.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  // The default face's primitives: what a library is read against in the program.
  static const PrimitiveSet primitives = defaultDocument({.triangles = 2000}).buildPrimitives();
  std::vector<std::string> warnings;
  ExpressionLibrary library;
  try
  {
    library = parseLibrary(fuzz::text(data, size), "fuzz.json", primitives, warnings);
  }
  catch (const FileFormatError&)
  {
    return 0;
  }
  const std::string saved = libraryToText(library);
  try
  {
    if (!(parseLibrary(saved, "saved.json", primitives, warnings) == library))
    {
      fuzz::propertyFailed("save -> load changed the library", saved);
    }
  }
  catch (const FileFormatError& e)
  {
    fuzz::propertyFailed("a loaded library does not load back after saving", e.what());
  }
  return 0;
}
