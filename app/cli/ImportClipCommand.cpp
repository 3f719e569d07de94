#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "common/DocumentLoader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/generator/DefaultVocabularies.h"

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

// The frame that moves the face most (each primitive in fractions of its usual range), for the
// readout the command prints.
double strongestTime(const model::Clip& clip, const model::Take& take, const model::PrimitiveSet& primitives)
{
  const model::PrimitiveValues rest = primitives.defaults();
  double best = -1;
  double bestTime = 0;
  const double start = take.times.empty() ? 0.0 : take.times.front();
  for (const double time : take.times)
  {
    const model::PrimitiveValues pose = clip.evaluate(time - start, primitives, rest);
    double change = 0;
    for (int p = 0; p < primitives.size(); ++p)
    {
      const double range = std::max(1e-6f, primitives[p].usualMax - primitives[p].usualMin);
      change += std::fabs(pose[static_cast<size_t>(p)] - rest[static_cast<size_t>(p)]) / range;
    }
    if (change > best)
    {
      best = change;
      bestTime = time - start;
    }
  }
  return bestTime;
}

int runImportClip(const ImportClipOptions& options)
{
  const std::string file = options.files.size() == 2 ? options.files[0] : std::string();
  const std::filesystem::path takePath = options.files.back();
  std::error_code ec;
  if (!std::filesystem::exists(takePath, ec))
  {
    throw std::runtime_error(takePath.string() + ": cannot open: no such file or directory");
  }
  // The take's reader and its options first, so a typo costs no reading.
  const plugin::ClipImporter& importer = app::registry().clipImporterFor(takePath, options.importer);
  const plugin::Options checked =
    plugin::Options::resolve(importer.options(), optionText(options.readOptions), importer.name());
  if (!(options.tolerance >= 0 && options.tolerance < 1))
  {
    throw std::invalid_argument("--tolerance must be in [0, 1), got " + std::to_string(options.tolerance));
  }
  const std::string clipName = options.name.empty() ? takePath.stem().string() : options.name;
  if (clipName.empty() || clipName.size() > model::limits::maxNameBytes)
  {
    throw std::invalid_argument("the clip's name must be 1 to 256 bytes (--name)");
  }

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
  std::vector<std::string> missing;
  const model::Vocabularies layers = model::builtInVocabularies(primitives, &missing);
  if (!missing.empty())
  {
    std::cerr << "warning: the face lacks " << model::countOf(missing.size(), "primitive")
              << " the vocabulary layers name (the units using them move less), e.g. " << missing.front() << '\n';
  }

  const plugin::TakeResult read = importer.read(takePath, checked);
  for (const std::string& warning : read.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  model::TakeToClipReport report;
  model::Clip clip =
    model::takeToClip(read.take, layers, primitives, clipName, {.tolerance = options.tolerance}, report);
  for (const std::string& warning : report.warnings)
  {
    std::cerr << "warning: " << takePath.string() << ": " << warning << '\n';
  }
  const model::Vocabulary& facs = *layers.find("facs");
  const double peak = strongestTime(clip, read.take, primitives);
  const std::string readout = facs.describe(facs.readout(clip.evaluate(peak, primitives, primitives.defaults())));

  if (existing != nullptr)
  {
    *std::find_if(doc.clips.begin(), doc.clips.end(), [&](const model::Clip& c) { return c.name == clipName; }) = clip;
  }
  else
  {
    doc.clips.push_back(clip);
  }
  model::saveProject(doc, options.output);

  const std::size_t frames = read.take.times.size();
  std::cout << takePath.string() << ": " << importer.name() << ", " << model::countOf(frames, "frame") << " at "
            << read.take.fps << " fps, " << std::fixed << std::setprecision(2) << clip.endTime() << " s\n"
            << std::defaultfloat << "clip \"" << clip.name << "\": " << model::countOf(clip.curves.size(), "curve")
            << ", " << model::countOf(report.keys, "key") << " for " << report.samples << " samples (tolerance "
            << options.tolerance * 100 << "% of each primitive's usual range)\n"
            << "strongest frame at " << std::fixed << std::setprecision(2) << peak << " s: " << readout << '\n'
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
