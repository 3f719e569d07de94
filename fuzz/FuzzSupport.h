#pragma once
// What the fuzz targets share. A reader may refuse an input only with its own error type
// (FileFormatError, CurveError); any other exception escapes and libFuzzer reports it as a
// crash. What a reader accepts must also survive saving and loading back: a broken property
// aborts with a message, so libFuzzer keeps the input that broke it.
//
// Readers that take a path (the importer plugins) get the input as a file: a
// model::TemporaryFile, alone in a private folder of its own (MeshFuzz.h). MIEN_FUZZ_VERBOSE=1
// prints what became of each input (to check seeds: `MIEN_FUZZ_VERBOSE=1 build-fuzz/fuzz/mien_fuzz_ply FILE...`).

#include "model/base/FileFormatError.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace mien::fuzz
{

[[noreturn]] inline void propertyFailed(const std::string& what, const std::string& detail)
{
  std::fprintf(stderr, "\nfuzz property failed: %s\n%s\n", what.c_str(), detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline std::string text(const std::uint8_t* data, std::size_t size)
{
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline bool verbose()
{
  static const bool on = std::getenv("MIEN_FUZZ_VERBOSE") != nullptr;
  return on;
}

// Prints (when verbose) what became of the input: "refused: <message>" or "accepted: <what>".
inline void outcome(const char* kind, const std::string& detail)
{
  if (verbose())
  {
    std::fprintf(stderr, "%s: %s\n", kind, detail.c_str());
  }
}

// A refusal is a normal outcome, but (Plugin.h) its message must name the file: one that does
// not is an error that escaped from somewhere the reader did not expect (std::invalid_argument
// from a mesh it built, std::bad_alloc, a library's own exception).
inline void refusalNamesTheFile(const std::exception& e, const std::filesystem::path& file)
{
  const std::string message = e.what();
  if (message.rfind(file.string() + ":", 0) != 0)
  {
    propertyFailed("a refusal does not name the file", message);
  }
  outcome("refused", message);
}

} // namespace mien::fuzz
