// The project reader (parseProject, as loadProject after reading the file). A project that
// loads must save and load back to the same document, byte-identical on the second save, and
// must pose without trouble.

#include "FuzzSupport.h"
#include "model/formats/ProjectFile.h"
#include "model/pose/PoseEvaluator.h"

#include <filesystem>

namespace
{

// Relative mesh paths resolve here: an empty folder, so they fail to open like missing files.
std::filesystem::path emptyFolder()
{
  std::string pattern = (std::filesystem::temp_directory_path() / "mien-fuzz-XXXXXX").string();
  return ::mkdtemp(pattern.data());
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  static const std::filesystem::path baseDir = emptyFolder();
  LoadedProject loaded;
  try
  {
    loaded = parseProject(fuzz::text(data, size), "fuzz.mien", baseDir);
  }
  catch (const FileFormatError&)
  {
    return 0;
  }
  const std::string saved = projectToText(loaded.document);
  try
  {
    const LoadedProject again = parseProject(saved, "saved.mien", baseDir);
    if (!(again.document == loaded.document))
    {
      fuzz::propertyFailed("save -> load changed the document", saved);
    }
    if (projectToText(again.document) != saved)
    {
      fuzz::propertyFailed("save -> load -> save is not byte-identical", saved);
    }
  }
  catch (const FileFormatError& e)
  {
    fuzz::propertyFailed("a loaded project does not load back after saving", e.what());
  }
  // Every expression of the library, as the program would show it.
  const PrimitiveSet primitives = loaded.document.buildPrimitives();
  PoseEvaluator evaluator(loaded.document.face);
  PosedFace posed;
  evaluator.evaluate(primitives.defaults(), posed);
  for (const Expression& e : loaded.document.library.expressions())
  {
    evaluator.evaluate(toValues(e, primitives), posed);
  }
  return 0;
}
