// `mien`: one program with subcommands. Errors go to stderr with a non-zero exit code.

#include "Commands.h"

#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
  CLI::App app{"Mien: facial expressions with simulated muscles", "mien"};
  app.set_version_flag("--version", "mien 0.1.0");
  app.require_subcommand(1);
  std::vector<mien::cli::Runner> runners{mien::cli::addInfoCommand(app),
                                         mien::cli::addExportCommand(app),
                                         mien::cli::addRenderCommand(app),
                                         mien::cli::addPluginsCommand(app)};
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
