#include "AtomicFile.h"

#include "FileFormatError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace mien
{

void writeFileAtomically(const std::filesystem::path& target, std::string_view contents)
{
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  // Built with append: GCC 12 warns falsely (-Wrestrict, bug 105329) on "." + string + "...".
  std::string name(".");
  name.append(target.filename().string()).append(".saving-XXXXXX");
  std::string pattern = (dir / name).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
  {
    throw std::runtime_error(target.string() + ": cannot create a temporary file beside it: " +
                             std::strerror(errno));
  }
  const auto failWith = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(pattern.c_str());
    throw std::runtime_error(target.string() + ": " + what + ": " + std::strerror(error));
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
    throw std::runtime_error(target.string() + ": cannot close: " + std::strerror(error));
  }
  if (::rename(pattern.c_str(), target.c_str()) != 0)
  {
    const int error = errno;
    ::unlink(pattern.c_str());
    throw std::runtime_error(target.string() + ": cannot replace: " + std::strerror(error));
  }
}

std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    throw std::runtime_error(path.string() + ": is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > maxBytes)
  {
    throw std::runtime_error(path.string() + ": too large (" + std::to_string(size) +
                             " bytes; the limit is " + std::to_string(maxBytes) + ")");
  }
  std::string bytes;
  if (!ec)
  {
    bytes.reserve(static_cast<size_t>(size));
  }
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad())
  {
    throw std::runtime_error(path.string() + ": read error");
  }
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

} // namespace mien
