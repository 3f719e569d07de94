#pragma once
// Saving without ever leaving a half-written file: write a temporary file beside the target,
// flush it to disk, then rename it over the target (atomic on POSIX file systems).

#include <filesystem>
#include <string>
#include <string_view>

namespace mien
{

// Throws std::runtime_error naming the file on any failure; the target is then untouched.
void writeFileAtomically(const std::filesystem::path& target, std::string_view contents);

// The whole file as bytes. Throws std::runtime_error naming the file when it cannot be read, is
// a directory, or is larger than `maxBytes`.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

} // namespace mien
