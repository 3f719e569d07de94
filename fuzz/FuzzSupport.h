#pragma once
// What the fuzz targets share. A reader may refuse an input only with its own error type
// (FileFormatError, CurveError); any other exception escapes and libFuzzer reports it as a
// crash. What a reader accepts must also survive saving and loading back: a broken property
// aborts with a message, so libFuzzer keeps the input that broke it.

#include "FileFormatError.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

} // namespace mien::fuzz
