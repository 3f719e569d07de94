#pragma once
// The document the program opens when no file is given: the generated head (HeadGenerator),
// its muscles, the expression library shipped in resources/library/default-expressions.json
// (embedded in the binary at build time) and two small clips. Needs no file on disk.

#include "model/document/Document.h"
#include "model/generator/HeadGenerator.h"

namespace mien::model
{

Document defaultDocument(const HeadParameters& parameters = {});
// The embedded library's JSON text.
const char* defaultLibraryJson();

} // namespace mien::model
