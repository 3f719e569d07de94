#include "model/base/TemporaryFile.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <stdlib.h>

namespace mien::model
{

TemporaryFile::TemporaryFile(std::string_view contents, const std::string& extension, const std::string& prefix,
                             const std::string& name)
{
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
  {
    throw std::runtime_error(pattern + ": cannot make a temporary folder (" + std::strerror(errno) + ")");
  }
  folder_ = pattern;
  path_ = folder_ / (name + extension);
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out.flush())
  {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
    throw std::runtime_error(path_.string() + ": cannot write a temporary file");
  }
}

TemporaryFile::~TemporaryFile()
{
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

} // namespace mien::model
