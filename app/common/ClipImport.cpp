#include "common/ClipImport.h"

#include "common/DocumentLoader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <cmath>
#include <stdexcept>

namespace mien::app
{
namespace
{

// The frame that moves the face most (each primitive in fractions of its usual range).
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

} // namespace

ImportedClip importClip(const std::filesystem::path& take, const model::PrimitiveSet& primitives,
                        const model::VocabularyOverrides& vocabularies, const std::string& importerName,
                        const plugin::OptionText& options, const std::string& name, double tolerance)
{
  std::error_code ec;
  if (!std::filesystem::exists(take, ec))
  {
    throw std::runtime_error(take.string() + ": cannot open: no such file or directory");
  }
  // The take's reader and its options first, so a typo costs no reading.
  const plugin::ClipImporter& importer = registry().clipImporterFor(take, importerName);
  const plugin::Options checked = plugin::Options::resolve(importer.options(), options, importer.name());
  const double keyTolerance = tolerance < 0 ? model::TakeToClipOptions{}.tolerance : tolerance;
  if (!(keyTolerance >= 0 && keyTolerance < 1))
  {
    throw std::invalid_argument("the key tolerance must be in [0, 1), got " + std::to_string(keyTolerance));
  }
  const std::string clipName = name.empty() ? take.stem().string() : name;
  if (clipName.empty() || clipName.size() > model::limits::maxNameBytes)
  {
    throw std::invalid_argument("the clip's name must be 1 to 256 bytes");
  }
  ImportedClip result;
  result.importer = importer.name();
  std::vector<std::string> missing;
  const model::Vocabularies layers = model::projectVocabularies(primitives, vocabularies, &missing);
  if (!missing.empty())
  {
    result.warnings.push_back("the face lacks " + model::countOf(missing.size(), "primitive") +
                              " the vocabulary layers name (the units using them move less), e.g. " + missing.front());
  }
  const plugin::TakeResult read = importer.read(take, checked);
  result.warnings.insert(result.warnings.end(), read.warnings.begin(), read.warnings.end());
  model::TakeToClipReport report;
  result.clip = model::takeToClip(read.take, layers, primitives, clipName, {.tolerance = keyTolerance}, report);
  for (const std::string& warning : report.warnings)
  {
    result.warnings.push_back(take.string() + ": " + warning);
  }
  const model::Vocabulary& facs = *layers.find("facs");
  result.peakTime = strongestTime(result.clip, read.take, primitives);
  result.peakReadout =
    facs.describe(facs.readout(result.clip.evaluate(result.peakTime, primitives, primitives.defaults())));
  result.frames = read.take.times.size();
  result.fps = read.take.fps;
  result.keys = report.keys;
  result.samples = report.samples;
  return result;
}

} // namespace mien::app
