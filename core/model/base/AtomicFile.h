#pragma once
// Saving without ever leaving a half-written file: write a temporary file beside the target,
// flush it to disk, read it back and check it, then rename it over the target (atomic on POSIX
// file systems) and flush the folder. At every instant the target is a complete old or new
// version; a kill or power cut mid-save leaves at most a temporary file beside it, which the
// next save removes.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mien::model
{

struct AtomicWriteOptions
{
  // Keep the file being replaced as `<target>.bak` (backupPath): the previous version, one
  // generation deep. It is made a hard link to the old file just before the rename (a copy where
  // the file system has no hard links), so it always is a complete version too.
  bool keepBackup = false;
  // Called with the temporary file's contents as read back from disk; throwing refuses the save
  // (the target and its .bak stay as they were).
  std::function<void(const std::string& written)> verify;
};

// Throws std::runtime_error naming the file on any failure; the target is then untouched.
void writeFileAtomically(const std::filesystem::path& target, std::string_view contents,
                         const AtomicWriteOptions& options = {});

std::filesystem::path backupPath(const std::filesystem::path& target); // "<target>.bak"
// Temporary files of saves to `target` that were interrupted (their process is gone), as
// writeFileAtomically removes them.
std::vector<std::filesystem::path> strayTemporaryFiles(const std::filesystem::path& target);

// The whole file as bytes. Throws std::runtime_error naming the file when it cannot be read, is
// a directory, or is larger than `maxBytes`.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes);

} // namespace mien::model
