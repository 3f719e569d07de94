#include "model/base/AtomicFile.h"

#include "model/base/FileFormatError.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <signal.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mien::model
{

namespace
{

namespace fs = std::filesystem;

fs::path folderOf(const fs::path& target)
{
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// Temporary files of a save to `target` by process P, started at T, are named
// ".<name>.saving-P-sT-...", so that a later save can tell an interrupted save's leftovers from a
// save in progress: P is gone, or P is now another process (process ids are reused, within
// seconds on a busy machine) whose start time is not T.
std::string temporaryPrefix(const fs::path& target)
{
  // Built with append: GCC 12 warns falsely (-Wrestrict, bug 105329) on "." + string + "...".
  std::string prefix(".");
  prefix.append(target.filename().string()).append(".saving-");
  return prefix;
}

// When process `pid` started (clock ticks since boot, /proc/<pid>/stat field 22); 0 where that
// cannot be read (no such process, or no /proc).
unsigned long long processStartTime(long pid)
{
  std::FILE* stat = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (!stat)
  {
    return 0;
  }
  char line[1024] = {};
  const size_t read = std::fread(line, 1, sizeof line - 1, stat);
  std::fclose(stat);
  line[read] = '\0';
  // The command name (field 2) is in parentheses and may hold spaces: count from the last ')'.
  const char* p = std::strrchr(line, ')');
  if (!p)
  {
    return 0;
  }
  for (int field = 2; field < 22 && *p; ++p)
  {
    field += *p == ' ' ? 1 : 0;
  }
  return std::strtoull(p, nullptr, 10);
}

// This process's part of its temporary files' names: "P-sT-". Not cached: a forked child is
// another process.
std::string ownTag()
{
  return std::to_string(::getpid()) + "-s" + std::to_string(processStartTime(::getpid())) + "-";
}

// Whether the process that named a temporary file "P-sT-..." (or, as before start times were
// kept, "P-...") is still running.
bool ownerRuns(const char* tag)
{
  char* end = nullptr;
  const long pid = std::strtol(tag, &end, 10);
  if (pid <= 0)
  {
    return false; // not ours
  }
  if (pid == ::getpid())
  {
    return true;
  }
  // kill(pid, 0) fails with ESRCH when no such process exists.
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
  {
    return false;
  }
  if (end[0] == '-' && end[1] == 's' && end[2] >= '0' && end[2] <= '9')
  {
    const unsigned long long started = std::strtoull(end + 2, nullptr, 10);
    const unsigned long long now = processStartTime(pid);
    return now == 0 || started == 0 || now == started; // unknown: assume it runs
  }
  return true;
}

// Renames are durable only once the folder itself is flushed.
void syncFolder(const fs::path& folder)
{
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
}

[[noreturn]] void failSave(const fs::path& target, const std::string& what, int error)
{
  throw std::runtime_error(target.string() + ": " + what + ": " + std::strerror(error));
}

// <target>.bak becomes the file now at `target`: a hard link made under a temporary name, then
// renamed over the old .bak, so .bak is always some complete version.
void keepPrevious(const fs::path& target)
{
  const fs::path folder = folderOf(target);
  const fs::path link = folder / (temporaryPrefix(target) + ownTag() + "backup");
  ::unlink(link.c_str());
  if (::link(target.c_str(), link.c_str()) != 0)
  {
    if (errno == ENOENT)
    {
      return; // nothing to keep: the first save
    }
    // No hard links here (FAT, some network file systems): an atomic copy instead.
    writeFileAtomically(backupPath(target), readFile(target, std::numeric_limits<std::uintmax_t>::max()));
    return;
  }
  if (::rename(link.c_str(), backupPath(target).c_str()) != 0)
  {
    const int error = errno;
    ::unlink(link.c_str());
    failSave(target, "cannot keep the previous version as " + backupPath(target).filename().string(), error);
  }
  // rename() does nothing when both names are already links to the same file (a save killed
  // after keeping the .bak and before replacing the file leaves them so): the link stays behind.
  ::unlink(link.c_str());
}

} // namespace

fs::path backupPath(const fs::path& target)
{
  fs::path bak = target;
  bak += ".bak";
  return bak;
}

std::vector<fs::path> strayTemporaryFiles(const fs::path& target)
{
  std::vector<fs::path> stray;
  const std::string prefix = temporaryPrefix(target);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folderOf(target), ec))
  {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0)
    {
      continue;
    }
    const char* tag = name.c_str() + prefix.size();
    if (std::strtol(tag, nullptr, 10) > 0 && !ownerRuns(tag))
    {
      stray.push_back(entry.path());
    }
  }
  return stray;
}

void writeFileAtomically(const fs::path& target, std::string_view contents, const AtomicWriteOptions& options)
{
  for (const fs::path& stray : strayTemporaryFiles(target))
  {
    std::error_code ignored;
    fs::remove(stray, ignored);
  }
  std::string pattern = (folderOf(target) / (temporaryPrefix(target) + ownTag() + "XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
  {
    failSave(target, "cannot create a temporary file beside it", errno);
  }
  const auto failWith = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(pattern.c_str());
    failSave(target, what, error);
  };
  size_t written = 0;
  while (written < contents.size())
  {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      failWith("cannot write");
    }
    written += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600; a saved document should have the usual permissions.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0)
  {
    failWith("cannot flush to disk");
  }
  if (::close(fd) != 0)
  {
    const int error = errno;
    ::unlink(pattern.c_str());
    failSave(target, "cannot close", error);
  }
  try
  {
    if (options.verify)
    {
      options.verify(readFile(pattern, std::numeric_limits<std::uintmax_t>::max()));
    }
    if (options.keepBackup)
    {
      keepPrevious(target);
    }
  }
  catch (const std::exception& e)
  {
    ::unlink(pattern.c_str());
    throw std::runtime_error(target.string() + ": not saved: " + e.what());
  }
  if (::rename(pattern.c_str(), target.c_str()) != 0)
  {
    const int error = errno;
    ::unlink(pattern.c_str());
    failSave(target, "cannot replace", error);
  }
  syncFolder(folderOf(target));
}

std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    throw std::runtime_error(path.string() + ": is a directory, expected a file");
  }
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer (it has no effect on reading a
  // regular file, and anything else is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
  {
    throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  }
  const auto failWith = [&](const std::string& what) {
    ::close(fd);
    throw std::runtime_error(path.string() + ": " + what);
  };
  // Only regular files: a FIFO would block and /dev/zero would never end (a project's mesh
  // path can name anything).
  struct stat info = {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
  {
    failWith("not a regular file");
  }
  const auto tooLarge = [&](std::uintmax_t size) {
    failWith("too large (" + std::to_string(size) + " bytes; the limit is " + std::to_string(maxBytes) + ")");
  };
  if (static_cast<std::uintmax_t>(info.st_size) > maxBytes)
  {
    tooLarge(static_cast<std::uintmax_t>(info.st_size));
  }
  // Read until the end rather than trusting st_size (files under /proc report 0), but never
  // more than maxBytes.
  std::string bytes;
  bytes.reserve(static_cast<size_t>(info.st_size));
  char buffer[65536];
  for (;;)
  {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      failWith(std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0)
    {
      break;
    }
    if (bytes.size() + static_cast<size_t>(n) > maxBytes)
    {
      tooLarge(bytes.size() + static_cast<size_t>(n));
    }
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return bytes;
}

std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes)
{
  try
  {
    return readFile(path, maxBytes);
  }
  catch (const FileFormatError&)
  {
    throw;
  }
  catch (const std::runtime_error& e)
  {
    throw FileFormatError(e.what());
  }
}

} // namespace mien::model
