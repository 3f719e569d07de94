#pragma once
// A file of this process's own, for a reader that takes a path rather than bytes (OpenMesh, the
// importer plugins under the fuzz targets): the bytes written as `<name><extension>` in a new
// folder of its own (mkdtemp: mode 0700, a name no one else has) under the system's temporary
// folder, removed with that folder and anything else put in it when the object goes. Alone in
// its folder, the file is the only one a reader can find beside it (a texture or buffer the
// bytes name is never someone else's file).

#include <filesystem>
#include <string>
#include <string_view>

namespace mien::model
{

class TemporaryFile
{
public:
  // `extension` with its dot (".ply"); `prefix` starts the folder's name ("<prefix>-XXXXXX").
  // Throws std::runtime_error naming the path when the folder or file cannot be made or written.
  TemporaryFile(std::string_view contents, const std::string& extension, const std::string& prefix = "mien",
                const std::string& name = "input");
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& folder() const { return folder_; }

private:
  std::filesystem::path folder_;
  std::filesystem::path path_;
};

} // namespace mien::model
