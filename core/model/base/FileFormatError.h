#pragma once
// The error every reader throws for a file it cannot take: the message names the file (and the
// line, element or JSON pointer) and what was expected.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mien::model
{

class FileFormatError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// The whole file, for a reader: as readFile() (AtomicFile.h), but a file that cannot be read
// is reported as a FileFormatError like any other bad input.
std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

// "1 triangle", "3 triangles": a count for the readers' warnings.
inline std::string countOf(std::size_t count, const std::string& noun, const std::string& plural = "")
{
  return std::to_string(count) + " " + (count == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

} // namespace mien::model
