#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "common/DocumentLoader.h"

#include <iostream>
#include <memory>

namespace mien::cli
{

namespace
{

struct ExportClipOptions
{
  InputOptions input;
  std::string clip;
  std::string output;
  std::string format;
  std::vector<std::string> writeOptions;
};

int runExportClip(const ExportClipOptions& options)
{
  // The writer and its options first, so a typo costs no reading.
  const plugin::ClipExporter& exporter = app::registry().clipExporterFor(options.output, options.format);
  const plugin::Options checked =
    plugin::Options::resolve(exporter.options(), optionText(options.writeOptions), exporter.name());
  const model::LoadedProject loaded = options.input.load();
  const model::Clip* clip = loaded.document.findClip(options.clip);
  if (clip == nullptr)
  {
    std::string names;
    for (const model::Clip& c : loaded.document.clips)
    {
      names += (names.empty() ? "" : ", ") + c.name;
    }
    throw std::runtime_error("no clip named \"" + options.clip +
                             "\" (the document has: " + (names.empty() ? "none" : names) + ")");
  }
  exporter.write(loaded.document, *clip, options.output, checked);
  std::cout << "clip \"" << clip->name << "\" written to " << options.output << " (" << exporter.name() << ")\n";
  return 0;
}

} // namespace

Runner addExportClipCommand(CLI::App& app)
{
  auto options = std::make_shared<ExportClipOptions>();
  CLI::App* command = app.add_subcommand(
    "export-clip", "Write a clip of the document as a take other tools read: a Live Link Face CSV (.csv), each frame's "
                   "pose read back as ARKit's shapes (docs/vocabularies.md)");
  options->input.addTo(*command);
  command->add_option("--clip", options->clip, "The clip to write")->required();
  command->add_option("-o,--output", options->output, "The take to write, atomically")->required();
  command->add_option("--format", options->format, "Write with this clip exporter, whatever the extension");
  command->add_option("--write-option", options->writeOptions,
                      "NAME=VALUE: an option of the clip exporter (`mien plugins` lists them); repeatable");
  return [command, options]() { return command->parsed() ? runExportClip(*options) : -1; };
}

} // namespace mien::cli
