#pragma once
// The vocabulary layers shipped in resources/vocabularies/ (facs.json, arkit.json, visemes.json),
// embedded in the binary at build time as the expression library is, so that the program needs
// no file on disk. docs/vocabularies.md describes them.

#include "model/vocabulary/Vocabulary.h"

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

} // namespace mien::model
