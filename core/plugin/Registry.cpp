#include "plugin/Plugin.h"

#include "model/mesh/MeshChecks.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <dlfcn.h>
#include <stdexcept>

namespace mien::plugin
{

Registry::~Registry()
{
  // Objects made by a library's code must go before the library does.
  importers_.clear();
  exporters_.clear();
  clipImporters_.clear();
  clipExporters_.clear();
  for (void* library : libraries_)
  {
    ::dlclose(library);
  }
}

void Registry::beginPlugin(std::string name, std::string version)
{
  plugins_.push_back({std::move(name), std::move(version), origin_, {}, {}, {}, {}});
}

void Registry::addImporter(std::unique_ptr<Importer> importer)
{
  if (plugins_.empty())
  {
    throw std::logic_error("addImporter before beginPlugin");
  }
  plugins_.back().importers.push_back(importer->name());
  importers_.push_back(std::move(importer));
}

void Registry::addExporter(std::unique_ptr<Exporter> exporter)
{
  if (plugins_.empty())
  {
    throw std::logic_error("addExporter before beginPlugin");
  }
  plugins_.back().exporters.push_back(exporter->name());
  exporters_.push_back(std::move(exporter));
}

void Registry::addClipImporter(std::unique_ptr<ClipImporter> importer)
{
  if (plugins_.empty())
  {
    throw std::logic_error("addClipImporter before beginPlugin");
  }
  plugins_.back().clipImporters.push_back(importer->name());
  clipImporters_.push_back(std::move(importer));
}

void Registry::addClipExporter(std::unique_ptr<ClipExporter> exporter)
{
  if (plugins_.empty())
  {
    throw std::logic_error("addClipExporter before beginPlugin");
  }
  plugins_.back().clipExporters.push_back(exporter->name());
  clipExporters_.push_back(std::move(exporter));
}

bool Registry::load(const std::filesystem::path& library)
{
  const std::string where = library.string();
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
  {
    const char* why = ::dlerror();
    problems_.push_back(where + ": cannot load: " + (why != nullptr ? why : "unknown error"));
    return false;
  }
  using VersionFunction = int (*)();
  using RegisterFunction = void (*)(Registry&);
  auto version = reinterpret_cast<VersionFunction>(::dlsym(handle, "mien_plugin_interface_version"));
  auto registerPlugin = reinterpret_cast<RegisterFunction>(::dlsym(handle, "mien_plugin_register"));
  if (version == nullptr || registerPlugin == nullptr)
  {
    problems_.push_back(where + ": not a Mien plugin (missing mien_plugin_interface_version or mien_plugin_register)");
    ::dlclose(handle);
    return false;
  }
  if (const int v = version(); v != interfaceVersion)
  {
    problems_.push_back(where + ": built for plugin interface version " + std::to_string(v) +
                        ", this program has version " + std::to_string(interfaceVersion));
    ::dlclose(handle);
    return false;
  }
  // Register into a scratch registry first, so a plugin that throws leaves nothing behind.
  Registry scratch;
  scratch.origin_ = where;
  try
  {
    registerPlugin(scratch);
  }
  catch (const std::exception& e)
  {
    problems_.push_back(where + ": failed while registering: " + e.what());
    scratch.importers_.clear();
    scratch.exporters_.clear();
    scratch.clipImporters_.clear();
    scratch.clipExporters_.clear();
    ::dlclose(handle);
    return false;
  }
  for (auto& record : scratch.plugins_)
  {
    plugins_.push_back(std::move(record));
  }
  for (auto& importer : scratch.importers_)
  {
    importers_.push_back(std::move(importer));
  }
  for (auto& exporter : scratch.exporters_)
  {
    exporters_.push_back(std::move(exporter));
  }
  for (auto& importer : scratch.clipImporters_)
  {
    clipImporters_.push_back(std::move(importer));
  }
  for (auto& exporter : scratch.clipExporters_)
  {
    clipExporters_.push_back(std::move(exporter));
  }
  libraries_.push_back(handle);
  return true;
}

void Registry::loadFrom(const std::vector<std::filesystem::path>& folders)
{
  for (const auto& folder : folders)
  {
    std::error_code ec;
    if (folder.empty() || !std::filesystem::is_directory(folder, ec))
    {
      continue;
    }
    std::vector<std::filesystem::path> libraries;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    {
      if (entry.path().extension() == ".so")
      {
        libraries.push_back(entry.path());
      }
    }
    std::sort(libraries.begin(), libraries.end()); // a stable order, whatever the file system's
    for (const auto& library : libraries)
    {
      load(library);
    }
  }
}

int extensionScore(const std::filesystem::path& path, const std::vector<std::string>& extensions)
{
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  int best = 0;
  for (const std::string& extension : extensions)
  {
    if (name.size() > extension.size() &&
        name.compare(name.size() - extension.size(), extension.size(), extension) == 0)
    {
      best = std::max(best, std::min(90, 40 + 5 * static_cast<int>(extension.size())));
    }
  }
  return best;
}

namespace
{
template <typename Item>
const Item& choose(const std::vector<std::unique_ptr<Item>>& items, const std::filesystem::path& path,
                   const std::string& forced, const char* what, auto score)
{
  const Item* best = nullptr;
  int bestScore = 0;
  for (const auto& item : items)
  {
    if (!forced.empty())
    {
      if (item->name() == forced)
      {
        return *item;
      }
      continue;
    }
    const int s = score(*item);
    if (s > bestScore)
    {
      best = item.get();
      bestScore = s;
    }
  }
  if (!forced.empty())
  {
    throw std::runtime_error(std::string("no ") + what + " named \"" + forced + "\" (`mien plugins` lists them)");
  }
  if (best == nullptr)
  {
    throw std::runtime_error(path.string() + ": no " + what + " can read this file (`mien plugins` lists the formats)");
  }
  return *best;
}
} // namespace

const Importer& Registry::importerFor(const std::filesystem::path& path, const std::string& forced) const
{
  return choose(importers_, path, forced, "importer", [&](const Importer& i) { return i.score(path); });
}

const Exporter& Registry::exporterFor(const std::filesystem::path& path, const std::string& forced) const
{
  return choose(exporters_, path, forced, "exporter",
                [&](const Exporter& e) { return extensionScore(path, e.extensions()); });
}

const ClipImporter& Registry::clipImporterFor(const std::filesystem::path& path, const std::string& forced) const
{
  return choose(clipImporters_, path, forced, "clip importer", [&](const ClipImporter& i) { return i.score(path); });
}

const ClipExporter& Registry::clipExporterFor(const std::filesystem::path& path, const std::string& forced) const
{
  return choose(clipExporters_, path, forced, "clip exporter",
                [&](const ClipExporter& e) { return extensionScore(path, e.extensions()); });
}

TakeResult readTakeWith(const ClipImporter& importer, const std::filesystem::path& path, const OptionText& options)
{
  return importer.read(path, Options::resolve(importer.options(), options, importer.name()));
}

ImportResult readWith(const Importer& importer, const std::filesystem::path& path, const OptionText& options)
{
  ImportResult result = importer.read(path, Options::resolve(importer.options(), options, importer.name()));
  // Whatever read it: a user should know when the triangles meet other than as a surface (the
  // muscles and the smooth display treat such a mesh as it is, faces sharing an edge three ways).
  if (const auto warning = model::nonManifoldWarning(result.document.face.mesh, path.string()))
  {
    result.warnings.push_back(*warning);
  }
  return result;
}

void writeWith(const Exporter& exporter, const model::Document& document, const model::PosedFace& posed,
               const std::filesystem::path& path, const OptionText& options)
{
  exporter.write(document, posed, path, Options::resolve(exporter.options(), options, exporter.name()));
}

std::vector<std::filesystem::path> pluginFolders(const std::filesystem::path& installFolder)
{
  std::vector<std::filesystem::path> folders;
  if (const char* env = std::getenv("MIEN_PLUGIN_PATH"))
  {
    std::string list(env);
    for (size_t start = 0; start <= list.size();)
    {
      const size_t end = std::min(list.find(':', start), list.size());
      folders.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  if (!installFolder.empty())
  {
    folders.push_back(installFolder);
  }
  return folders;
}

} // namespace mien::plugin
