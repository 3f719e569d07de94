#pragma once
// A take read by a clip importer and mapped through the vocabulary layers into a clip of the
// document's primitives: what `mien import-clip` and the workstation's File ▸ Import clip… share.

#include "model/animation/Clip.h"
#include "model/vocabulary/VocabularyOverrides.h"
#include "plugin/Plugin.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mien::app
{

struct ImportedClip
{
  model::Clip clip;
  std::string importer;              // the reader that read the take
  std::vector<std::string> warnings; // the reader's, the layers' and the mapping's
  std::size_t frames = 0;
  double fps = 0;
  std::size_t keys = 0;    // after key reduction
  std::size_t samples = 0; // frames × curves before it
  double peakTime = 0;     // the frame that moves the face most
  std::string peakReadout; // its action units, e.g. "AU6+12+26"
};

// Reads `take` (with `importer`, or the best-scoring clip importer) and maps it onto
// `primitives` through the document's layers (the built-in ones with `vocabularies`, the
// project's own weights, in place). `name` names the clip (default: the take's file name without extension);
// `tolerance` is the key reduction's, a fraction of each primitive's usual range. Throws
// FileFormatError naming file, line and column for a bad take, std::invalid_argument for bad
// options; nothing else is changed.
ImportedClip importClip(const std::filesystem::path& take, const model::PrimitiveSet& primitives,
                        const model::VocabularyOverrides& vocabularies, const std::string& importer = {},
                        const plugin::OptionText& options = {}, const std::string& name = {}, double tolerance = -1);

} // namespace mien::app
