#include "cli/Commands.h"

#include "common/DocumentLoader.h"

#include <iostream>

namespace mien::cli
{

using app::loadDocument;
using app::registry;
namespace
{

std::string joined(const std::vector<std::string>& items)
{
  std::string text;
  for (const std::string& item : items)
  {
    text += (text.empty() ? "" : ", ") + item;
  }
  return text.empty() ? "-" : text;
}

void printOptions(const std::vector<plugin::OptionSpec>& options, const char* flag)
{
  for (const plugin::OptionSpec& o : options)
  {
    std::cout << "      " << flag << ' ' << o.name << '=' << (o.defaultValue.empty() ? "\"\"" : o.defaultValue) << "  ("
              << o.type << ") " << o.help << '\n';
  }
}

int runPlugins()
{
  const plugin::Registry& r = registry();
  for (const plugin::PluginRecord& p : r.plugins())
  {
    std::cout << p.name << ' ' << p.version << "  (" << p.origin << ")\n";
    std::cout << "  importers: " << joined(p.importers) << '\n';
    std::cout << "  exporters: " << joined(p.exporters) << '\n';
    std::cout << "  clip importers: " << joined(p.clipImporters) << '\n';
    std::cout << "  clip exporters: " << joined(p.clipExporters) << '\n';
  }
  std::cout << "\nformats read:\n";
  for (const auto& importer : r.importers())
  {
    std::cout << "  " << importer->name() << ": " << joined(importer->extensions()) << '\n';
    printOptions(importer->options(), "--read-option");
  }
  std::cout << "formats written:\n";
  for (const auto& exporter : r.exporters())
  {
    std::cout << "  " << exporter->name() << ": " << joined(exporter->extensions()) << '\n';
    printOptions(exporter->options(), "--write-option");
  }
  std::cout << "takes read (mien import-clip):\n";
  for (const auto& importer : r.clipImporters())
  {
    std::cout << "  " << importer->name() << ": " << joined(importer->extensions()) << '\n';
    printOptions(importer->options(), "--read-option");
  }
  std::cout << "takes written (mien export-clip):\n";
  for (const auto& exporter : r.clipExporters())
  {
    std::cout << "  " << exporter->name() << ": " << joined(exporter->extensions()) << '\n';
    printOptions(exporter->options(), "--write-option");
  }
  for (const std::string& problem : r.problems())
  {
    std::cerr << "warning: plugin skipped: " << problem << '\n';
  }
  return 0;
}

} // namespace

Runner addPluginsCommand(CLI::App& app)
{
  CLI::App* command = app.add_subcommand(
    "plugins", "List the loaded importer and exporter plugins, their formats, their options (with "
               "defaults) and where they came from (built-in, MIEN_PLUGIN_PATH, or the install's lib/mien/plugins)");
  return [command]() { return command->parsed() ? runPlugins() : -1; };
}

} // namespace mien::cli
