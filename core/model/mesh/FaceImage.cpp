#include "model/mesh/FaceImage.h"

#include "model/base/AtomicFile.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"

namespace mien::model
{

ImageFormat imageFormatOf(std::string_view bytes)
{
  if (bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8))
  {
    return ImageFormat::png;
  }
  if (bytes.substr(0, 3) == "\xff\xd8\xff")
  {
    return ImageFormat::jpeg;
  }
  return ImageFormat::none;
}

const char* imageExtension(ImageFormat format)
{
  switch (format)
  {
    case ImageFormat::png: return ".png";
    case ImageFormat::jpeg: return ".jpg";
    case ImageFormat::none: break;
  }
  return "";
}

const char* imageMimeType(ImageFormat format)
{
  switch (format)
  {
    case ImageFormat::png: return "image/png";
    case ImageFormat::jpeg: return "image/jpeg";
    case ImageFormat::none: break;
  }
  return "";
}

std::optional<std::string> textureFileProblem(const std::filesystem::path& file, bool meshHasUvs)
{
  const std::string text = file.generic_string();
  if (!isValidUtf8(text) || text.size() > limits::maxStringBytes)
  {
    // E.g. beside an .mtl in a folder whose name is not UTF-8: a project could not keep the path.
    return "ignored: a project keeps only UTF-8 paths of at most " + std::to_string(limits::maxStringBytes) + " bytes";
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
  {
    return "not found; the face shows its colours instead";
  }
  if (!meshHasUvs)
  {
    return "ignored: the mesh has no texture coordinates";
  }
  return std::nullopt;
}

std::filesystem::path pathFromFolder(const std::filesystem::path& file, const std::filesystem::path& folder)
{
  std::error_code ec;
  const std::filesystem::path absoluteFile = std::filesystem::absolute(file, ec).lexically_normal();
  const std::filesystem::path absoluteFolder =
    std::filesystem::absolute(folder.empty() ? std::filesystem::path(".") : folder, ec).lexically_normal();
  if (ec)
  {
    return file;
  }
  const std::filesystem::path relative = absoluteFile.lexically_relative(absoluteFolder);
  if (relative.empty() || *relative.begin() == "..")
  {
    return absoluteFile;
  }
  return relative;
}

std::filesystem::path imagePathBeside(const std::filesystem::path& target, const EmbeddedImage& image)
{
  return target.parent_path() / (target.stem().string() + ".texture" + imageExtension(image.format));
}

std::filesystem::path writeImageBeside(const std::filesystem::path& target, const EmbeddedImage& image)
{
  if (image.format == ImageFormat::none)
  {
    throw std::runtime_error(target.string() + ": the embedded base-colour image is neither PNG nor JPEG");
  }
  const std::filesystem::path file = imagePathBeside(target, image);
  AtomicWriteOptions options;
  options.verify = [&](const std::string& written) {
    if (written != image.bytes)
    {
      throw std::runtime_error("the image read back differs from what was written");
    }
  };
  writeFileAtomically(file, image.bytes, options);
  return file;
}

void addUvWarnings(std::vector<std::string>& warnings, const std::string& source, size_t seamVertices, size_t withoutUv)
{
  if (seamVertices > 0)
  {
    warnings.push_back(source + ": " + std::to_string(seamVertices) +
                       " vertices have more than one texture coordinate (UV seams); each keeps its first, so "
                       "the texture may smear along the seams");
  }
  if (withoutUv > 0)
  {
    warnings.push_back(source + ": " + std::to_string(withoutUv) +
                       " vertices have no texture coordinate; they get (0, 0)");
  }
}

} // namespace mien::model
