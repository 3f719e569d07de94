#pragma once
// A fresh folder of the test's own under the system's temporary folder (mkdtemp: a name no one
// else has), removed with everything in it when the object goes: the tests that write files.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mien::testing
{

class TemporaryFolder
{
public:
  // The folder is "<stem>-XXXXXX".
  explicit TemporaryFolder(const std::string& stem = "mien-test")
  {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
    {
      throw std::runtime_error(pattern + ": cannot make a temporary folder");
    }
    path_ = pattern;
  }
  ~TemporaryFolder()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

} // namespace mien::testing
