#include "DocumentLoader.h"

#include "DefaultFace.h"
#include "WatersFace.h"

namespace mien::cli
{

LoadedProject loadDocument(const std::filesystem::path& path)
{
  if (path.empty())
  {
    return {defaultDocument(), {}};
  }
  if (waters::looksLikeWatersData(path))
  {
    LoadedProject loaded;
    loaded.document = waters::readWatersFace(path, loaded.warnings);
    return loaded;
  }
  return loadProject(path);
}

} // namespace mien::cli
