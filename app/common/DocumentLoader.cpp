#include "common/DocumentLoader.h"

#include "builtins/Builtins.h"
#include "model/generator/DefaultFace.h"

#include <unistd.h>

namespace mien::app
{

plugin::Registry& registry()
{
  // The install's plugin folder sits beside the program: <prefix>/bin/mien -> <prefix>/lib/mien/plugins.
  static const std::unique_ptr<plugin::Registry> instance = [] {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return plugin::makeRegistry(ec ? std::filesystem::path()
                                   : exe.parent_path().parent_path() / "lib" / "mien" / "plugins");
  }();
  return *instance;
}

model::LoadedProject loadDocument(const std::filesystem::path& path, const std::string& importer,
                                  const plugin::OptionText& options, const model::HeadParameters& head)
{
  if (path.empty())
  {
    return {model::defaultDocument(head), {}, {}};
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw std::runtime_error(path.string() + ": cannot open: no such file or directory");
  }
  plugin::ImportResult result = plugin::readWith(registry().importerFor(path, importer), path, options);
  return {std::move(result.document), std::move(result.warnings), std::move(result.morphAnimations)};
}

} // namespace mien::app
