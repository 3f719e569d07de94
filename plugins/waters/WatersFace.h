#pragma once
// Waters' classic muscle-face data (Parke & Waters, "Computer Facial Animation", Appendix 1):
// faceline.dat (half-face vertices), index.dat (quads and 1000-prefixed triangles), muscle.dat
// (18 linear muscles) and optionally expression-macros.dat (values by muscle position).
// The half face is mirrored across x = 0, sharing the vertices on the midline.
//
// This reader becomes an importer plugin when the plugin interfaces land (issue 7); the
// application reaches it through its document loader until then.

#include "model/document/Document.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mien::waters
{

// True for a folder holding faceline.dat, or for one of the data set's files.
bool looksLikeWatersData(const std::filesystem::path& path);

// Reads the data set in `path` (the folder, or any one of its files). Coordinates are exactly
// those of the files. Throws FileFormatError naming the file, the line and what was expected.
// Warnings say what the data lacks (jaw and eyelid tags, eyeballs).
model::Document readWatersFace(const std::filesystem::path& path, std::vector<std::string>& warnings);

// The same from memory (readWatersFace reads the files, then calls this; the fuzzers call it
// directly). Messages name `folder` / "faceline.dat" and so on.
struct WatersTexts
{
  std::string faceline;
  std::string index;
  std::string muscle;
  std::optional<std::string> macros; // expression-macros.dat, when there is one
};
model::Document parseWatersFace(const WatersTexts& texts, const std::filesystem::path& folder,
                                std::vector<std::string>& warnings);

} // namespace mien::waters
