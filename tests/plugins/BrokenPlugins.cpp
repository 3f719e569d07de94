// Deliberately broken plugins, one per MIEN_BROKEN_KIND, for the loader's tests.

#include "plugin/Plugin.h"

#include <stdexcept>

namespace
{
class Dummy final : public mien::plugin::Importer
{
public:
  std::string name() const override { return "dummy"; }
  std::vector<std::string> extensions() const override { return {".dummy"}; }
  unsigned provides() const override { return mien::plugin::providesMesh; }
  int score(const std::filesystem::path&) const override { return 100; }
  mien::plugin::ImportResult read(const std::filesystem::path&, const mien::plugin::Options&) const override
  {
    return {};
  }
};
} // namespace

extern "C" __attribute__((visibility("default"))) int mien_plugin_interface_version()
{
#if MIEN_BROKEN_KIND == 1
  return mien::plugin::interfaceVersion + 98; // built for another interface
#else
  return mien::plugin::interfaceVersion;
#endif
}

#if MIEN_BROKEN_KIND != 2 // kind 2 lacks the register function
extern "C" __attribute__((visibility("default"))) void mien_plugin_register(mien::plugin::Registry& registry)
{
  registry.beginPlugin("broken", "0.0");
  registry.addImporter(std::make_unique<Dummy>());
#if MIEN_BROKEN_KIND == 3
  throw std::runtime_error("cannot find my configuration");
#endif
}
#endif
