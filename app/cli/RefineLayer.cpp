#include "cli/RefineLayer.h"

#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/base/JsonReader.h"
#include "model/base/Limits.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace mien::cli
{

LayerToRefine::LayerToRefine(const std::string& layer, const std::string& output, const model::PrimitiveSet& primitives)
  : output_(output)
  , builtIn_(model::builtInVocabularies(primitives, &missing_))
{
  if (std::filesystem::path(output).extension() != ".json")
  {
    throw std::invalid_argument("--refine-layer writes a layer file: give -o OUT.json");
  }
  std::string text;
  std::string source;
  if (layer == "facs" || layer == "arkit" || layer == "visemes")
  {
    text = layer == "facs" ? model::facsVocabularyJson()
                           : (layer == "arkit" ? model::arkitVocabularyJson() : model::visemesVocabularyJson());
    source = "the built-in layer " + layer;
  }
  else if (std::filesystem::path(layer).extension() == ".json")
  {
    text = model::readInputFile(layer, model::limits::maxVocabularyBytes);
    source = layer;
  }
  else
  {
    throw std::invalid_argument("--refine-layer " + layer + ": expected facs, arkit, visemes or a layer file (.json)");
  }
  // The layer it builds on is the built-in one of that name.
  const nlohmann::ordered_json root = model::parseJsonText(text, source);
  const model::Vocabulary* base = nullptr;
  if (root.is_object() && root.contains("builds_on") && root["builds_on"].is_string())
  {
    base = builtIn_.find(root["builds_on"].get<std::string>());
  }
  refinement_.emplace(text, source, primitives, base, &layerMissing_);
  name_ = refinement_->layer().name();
  if (!layerMissing_.empty())
  {
    std::cerr << "warning: the layer names " << layerMissing_.size()
              << " primitives the face lacks; they are kept in the file as they are\n";
  }
}

void LayerToRefine::check(const std::string& unit, const std::string& source) const
{
  std::string why;
  bool refinable = false;
  try
  {
    refinable = refinement_->refinable(unit, why);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(source + ": " + e.what());
  }
  if (!refinable)
  {
    std::cerr << "warning: " << source << ": " << unit << " is unsupported in the layer \"" << name_ << "\" (" << why
              << "): kept as it is, not refined\n";
  }
}

void LayerToRefine::write(const std::vector<model::RefinedUnit>& units, const std::string& source) const
{
  std::string names;
  std::size_t count = 0;
  for (const model::RefinedUnit& unit : units)
  {
    std::string why;
    if (refinement_->refinable(unit.name, why))
    {
      names += (names.empty() ? "" : ", ") + unit.name;
      ++count;
    }
  }
  if (count == 0)
  {
    throw std::invalid_argument("--refine-layer: no shape names a unit the layer supports, so nothing is refined");
  }
  const std::string note =
    "Refined by expression analysis (mien analyze --refine-layer) against the shapes of " + source + ": " + names + ".";
  model::writeFileAtomically(output_, refinement_->refined(units, note, output_));
  std::printf("wrote %s (the layer \"%s\" with %zu unit%s refined by the fit, the others as they were)\n",
              output_.c_str(), name_.c_str(), count, count == 1 ? "" : "s");
}

} // namespace mien::cli
