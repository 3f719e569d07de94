#pragma once
// The vocabulary layers shipped in resources/vocabularies/ (facs.json, arkit.json, visemes.json),
// embedded in the binary at build time as the expression library is, so that the program needs
// no file on disk. docs/vocabularies.md describes them.

#include "model/vocabulary/Vocabulary.h"
#include "model/vocabulary/VocabularyOverrides.h"

#include <string>
#include <vector>

namespace mien::model
{

// The embedded JSON texts.
const char* facsVocabularyJson();
const char* arkitVocabularyJson();
const char* visemesVocabularyJson();

// The three layers read against `primitives`: FACS first, then ARKit and the visemes, which
// build on it. For the default face every name is checked (a mistake is a FileFormatError naming
// the resource); for another face give `missing`: primitives it lacks are then left out and
// described there.
Vocabularies builtInVocabularies(const PrimitiveSet& primitives, std::vector<std::string>* missing = nullptr);

// The layers a project uses: the built-in ones with its own weights (Document::vocabularies) in
// place. Each layer is read, its overridden units' weights replaced, and only then are the layers
// built on it read, so an ARKit shape made of AU12L follows an edited AU12L (unless the shape is
// overridden itself). Errors are FileFormatError "<sourceName>: /vocabularies/<layer>/<unit>: ..."
// (a layer or unit that does not exist, an unsupported unit); a primitive the face lacks is left
// out (described in `missing` when given).
Vocabularies projectVocabularies(const PrimitiveSet& primitives, const VocabularyOverrides& overrides,
                                 std::vector<std::string>* missing = nullptr,
                                 const std::string& sourceName = "the project");

} // namespace mien::model
