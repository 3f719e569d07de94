#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "cli/PoseOptions.h"
#include "common/DocumentLoader.h"
#include "model/pose/PoseEvaluator.h"

#include <iostream>
#include <memory>

namespace mien::cli
{

namespace
{

struct ExportOptions
{
  InputOptions input;
  std::string output;
  std::string format;                    // an exporter's name; empty: chosen by the output's extension
  std::vector<std::string> writeOptions; // NAME=VALUE
  bool faceOnly = false;
  bool normals = false;
  PoseOptions pose;
};

int runExport(const ExportOptions& options)
{
  // Resolve the exporter and its options before reading, so a typo costs no import time.
  const plugin::Exporter& exporter = app::registry().exporterFor(options.output, options.format);
  plugin::OptionText text = optionText(options.writeOptions);
  if (options.normals)
  {
    text["normals"] = "true";
  }
  if (options.faceOnly)
  {
    text["eyes"] = "false";
  }
  const plugin::Options checked = plugin::Options::resolve(exporter.options(), text, exporter.name());

  const model::LoadedProject loaded = options.input.load();
  const model::Document& doc = loaded.document;
  model::PosedFace posed;
  options.pose.evaluate(doc, options.pose.resolve(doc), posed);
  exporter.write(doc, posed, options.output, checked);
  return 0;
}

} // namespace

Runner addExportCommand(CLI::App& app)
{
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
    "export", "Write the document through an exporter chosen by the output's extension: the posed mesh "
              "(.obj, .ply: the face first, in its own vertex order and units, then the eyeballs), the "
              "project (.mien), or glTF (.gltf, .glb) with the expressions as morph targets and the clips "
              "as animations. `mien plugins` lists the exporters and their options");
  options->input.addTo(*command);
  command->add_option("-o,--output", options->output, "Output file")->required();
  command->add_option("--format", options->format, "Write with this exporter, whatever the extension");
  command->add_option("--write-option", options->writeOptions,
                      "NAME=VALUE: an option of the exporter (`mien plugins` lists them); repeatable");
  command->add_flag("--face-only", options->faceOnly, "Leave the eyeballs out (the exporter's eyes=false)");
  command->add_flag("--normals", options->normals, "Also write vertex normals (the exporter's normals=true)");
  options->pose.addTo(*command);
  return [command, options]() { return command->parsed() ? runExport(*options) : -1; };
}

} // namespace mien::cli
