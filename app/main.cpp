// `mien`: with a subcommand (info, export, render, plugins, import-check, import-clip, export-clip, dataset, analyze, rig, conform) the command line; otherwise the
// workstation (`mien [FILE]`). Errors go to stderr with a non-zero exit code.

#include "cli/Commands.h"
#include "gui/Workstation.h"
#include "model/base/Version.h"
#include "render/VtkMessages.h"

#include <cstring>
#include <iostream>
#include <vector>

namespace
{

bool isSubcommand(const char* word)
{
  for (const char* name : {"info", "export", "render", "plugins", "import-check", "import-clip", "export-clip",
                           "dataset", "analyze", "rig", "conform"})
  {
    if (std::strcmp(word, name) == 0)
    {
      return true;
    }
  }
  return false;
}

int runCommandLine(int argc, char** argv)
{
  // VTK's errors and warnings are printed as the program's own warnings are; its text is not.
  mien::render::setVtkMessageSink([](const mien::render::VtkMessage& message) {
    if (message.kind != mien::render::VtkMessageKind::text)
    {
      std::cerr << "warning: VTK: " << message.text << '\n';
    }
  });
  CLI::App app{"Mien: facial expressions with simulated muscles", "mien"};
  app.set_version_flag("--version", std::string("mien ") + mien::version());
  app.require_subcommand(1);
  std::vector<mien::cli::Runner> runners{
    mien::cli::addInfoCommand(app),       mien::cli::addExportCommand(app),      mien::cli::addRenderCommand(app),
    mien::cli::addPluginsCommand(app),    mien::cli::addImportCheckCommand(app), mien::cli::addDatasetCommand(app),
    mien::cli::addImportClipCommand(app), mien::cli::addExportClipCommand(app),  mien::cli::addAnalyzeCommand(app),
    mien::cli::addRigCommand(app),        mien::cli::addConformCommand(app)};
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }
  try
  {
    for (const auto& run : runners)
    {
      if (const int code = run(); code >= 0)
      {
        return code;
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "mien: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc > 1 && isSubcommand(argv[1]))
  {
    return runCommandLine(argc, argv);
  }
  try
  {
    return mien::gui::runWorkstation(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "mien: " << e.what() << '\n';
    return 1;
  }
}
