// Waters' reader as a separately loaded plugin module: the same importer the built-ins have,
// under another name, so that the tests exercise the run-time loading path for real.

#include "plugin/Plugin.h"
#include "waters/WatersFace.h"

namespace
{
class WatersModuleImporter final : public mien::plugin::Importer
{
public:
  std::string name() const override { return "waters-face-module"; }
  std::vector<std::string> extensions() const override { return {".dat"}; }
  unsigned provides() const override
  {
    return mien::plugin::providesMesh | mien::plugin::providesMuscles | mien::plugin::providesExpressions;
  }
  int score(const std::filesystem::path& path) const override
  {
    return mien::waters::looksLikeWatersData(path) ? 80 : 0;
  }
  mien::plugin::ImportResult read(const std::filesystem::path& path, const mien::plugin::Options&) const override
  {
    mien::plugin::ImportResult result;
    result.document = mien::waters::readWatersFace(path, result.warnings);
    return result;
  }
};
} // namespace

extern "C" __attribute__((visibility("default"))) int mien_plugin_interface_version()
{
  return mien::plugin::interfaceVersion;
}

extern "C" __attribute__((visibility("default"))) void mien_plugin_register(mien::plugin::Registry& registry)
{
  registry.beginPlugin("waters-module", "0.1.0");
  registry.addImporter(std::make_unique<WatersModuleImporter>());
}
