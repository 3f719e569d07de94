#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "common/ClipImport.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

namespace mien::cli
{

namespace
{

struct ImportClipOptions
{
  std::vector<std::string> files; // [FILE] TAKE
  std::string output;
  std::string name;
  std::string importer;
  std::vector<std::string> readOptions;
  double tolerance = model::TakeToClipOptions{}.tolerance;
  bool replace = false;
};

int runImportClip(const ImportClipOptions& options)
{
  const std::string file = options.files.size() == 2 ? options.files[0] : std::string();
  const std::filesystem::path takePath = options.files.back();
  const std::string clipName = options.name.empty() ? takePath.stem().string() : options.name;
  InputOptions input;
  input.file = file;
  model::LoadedProject loaded = input.load();
  model::Document& doc = loaded.document;
  const model::Clip* existing = doc.findClip(clipName);
  if (existing != nullptr && !options.replace)
  {
    throw std::runtime_error("the document already has a clip named \"" + clipName +
                             "\" (--name gives another, --replace replaces it)");
  }
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const app::ImportedClip imported = app::importClip(takePath, primitives, doc.vocabularies, options.importer,
                                                     optionText(options.readOptions), clipName, options.tolerance);
  for (const std::string& warning : imported.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  const model::Clip& clip = imported.clip;
  if (existing != nullptr)
  {
    *std::find_if(doc.clips.begin(), doc.clips.end(), [&](const model::Clip& c) { return c.name == clipName; }) = clip;
  }
  else
  {
    doc.clips.push_back(clip);
  }
  model::saveProject(doc, options.output);

  std::cout << takePath.string() << ": " << imported.importer << ", " << model::countOf(imported.frames, "frame")
            << " at " << imported.fps << " fps, " << std::fixed << std::setprecision(2) << clip.endTime() << " s\n"
            << std::defaultfloat << "clip \"" << clip.name << "\": " << model::countOf(clip.curves.size(), "curve")
            << ", " << model::countOf(imported.keys, "key") << " for " << imported.samples << " samples (tolerance "
            << options.tolerance * 100 << "% of each primitive's usual range)\n"
            << "strongest frame at " << std::fixed << std::setprecision(2) << imported.peakTime
            << " s: " << imported.peakReadout << '\n'
            << (existing != nullptr ? "replaced" : "added") << " in " << options.output << '\n';
  return 0;
}

} // namespace

Runner addImportClipCommand(CLI::App& app)
{
  auto options = std::make_shared<ImportClipOptions>();
  CLI::App* command = app.add_subcommand(
    "import-clip",
    "Read a take (Live Link Face CSV, OpenFace or py-feat CSV, Rhubarb Lip Sync TSV/JSON/XML, Moho switch file), map it through the "
    "vocabulary layers (ARKit, FACS, visemes: docs/vocabularies.md) onto the face's primitives and add "
    "it to the document (FILE, or the built-in face) as a clip, saved as OUT.mien. The take's frame "
    "rate is kept");
  command
    ->add_option("FILE TAKE", options->files,
                 "[FILE] TAKE: the document (a project or anything `mien export` reads; default: the built-in face) "
                 "and the take")
    ->expected(1, 2)
    ->required();
  command->add_option("-o,--output", options->output, "The project to write (.mien), atomically")->required();
  command->add_option("--name", options->name, "The clip's name (default: the take's file name without extension)");
  command->add_option("--importer", options->importer, "Read TAKE with this clip importer (`mien plugins` lists them)");
  command->add_option("--read-option", options->readOptions,
                      "NAME=VALUE: an option of the clip importer (`mien plugins` lists them); repeatable");
  command
    ->add_option("--tolerance", options->tolerance,
                 "Key reduction: keep the curves within this fraction of each primitive's usual range of every "
                 "frame (0: a key on every frame)")
    ->capture_default_str();
  command->add_flag("--replace", options->replace, "Replace a clip of the same name");
  return [command, options]() { return command->parsed() ? runImportClip(*options) : -1; };
}

} // namespace mien::cli
