// The project file on disk: loadProject and saveProject (atomic, with the embedded image written
// beside). The text itself is read in ProjectReader.cpp and written in ProjectWriter.cpp.
#include "model/formats/ProjectFile.h"

#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <stdexcept>

namespace mien::model
{

LoadedProject loadProject(const std::filesystem::path& path)
{
  return parseProject(readInputFile(path, limits::maxFileBytes), path.string(), path.parent_path());
}

void saveProject(const Document& document, const std::filesystem::path& path, bool keepBackup)
{
  std::string text;
  if (!document.face.baseColourImage.empty())
  {
    // The image first: the project written next names it, and must load with it there.
    Document withFile = document;
    withFile.face.baseColourTexture = writeImageBeside(path, document.face.baseColourImage);
    withFile.face.baseColourImage = {};
    text = projectToText(withFile, path.parent_path());
  }
  else
  {
    text = projectToText(document, path.parent_path());
  }
  AtomicWriteOptions options;
  options.keepBackup = keepBackup;
  // What is on disk must be what we wrote and must load: only then does it replace the file.
  options.verify = [&](const std::string& written) {
    if (written != text)
    {
      throw std::runtime_error("the file read back differs from what was written");
    }
    parseProject(written, path.string(), path.parent_path());
  };
  writeFileAtomically(path, text, options);
}

} // namespace mien::model
