#pragma once
// The base-colour image of a face, either as a file (Face::baseColourTexture) or as the bytes of
// one embedded in the imported file (a GLB's buffer, an FBX's video clip). The model keeps the
// bytes as stored, undecoded: it links no image library (no Qt, no VTK); the renderer decodes
// them, a project save writes them beside the project, the glTF exporter embeds them again.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mien::model
{

enum class ImageFormat
{
  none,
  png,
  jpeg
};

struct EmbeddedImage
{
  ImageFormat format = ImageFormat::none;
  std::string bytes; // the compressed file as stored (PNG or JPEG)

  bool empty() const { return bytes.empty(); }
  bool operator==(const EmbeddedImage&) const = default;
};

// PNG or JPEG by the bytes' signature (what a file's first bytes say, not its name); none for
// anything else, which the renderer and the exporters could not use.
ImageFormat imageFormatOf(std::string_view bytes);
// ".png", ".jpg" ("" for none): the extension a file of these bytes is saved with.
const char* imageExtension(ImageFormat format);
// "image/png", "image/jpeg" ("" for none).
const char* imageMimeType(ImageFormat format);

// Why an image file an importer found cannot be the face's texture, or nothing when it can: a
// project must keep its path (UTF-8, at most limits::maxStringBytes bytes), it must exist, and
// the mesh needs texture coordinates to map it. The reason reads after "texture FILE".
std::optional<std::string> textureFileProblem(const std::filesystem::path& file, bool meshHasUvs);

// The warnings of a reader that gave each vertex one UV from per-corner coordinates (OBJ's vt,
// PLY's texcoord lists): `seamVertices` had more than one (each keeps its first), `withoutUv`
// had none (they get 0, 0). Nothing for zero.
void addUvWarnings(std::vector<std::string>& warnings, const std::string& source, size_t seamVertices,
                   size_t withoutUv);

// How a file written in `folder` names `file`: relative to the folder when it lies in it or below
// (so the two can move together), else absolute.
std::filesystem::path pathFromFolder(const std::filesystem::path& file, const std::filesystem::path& folder);

// Where an embedded image goes when `target` (a project, a mesh) is saved: beside it, as
// "<target's stem>.texture.png" (or .jpg).
std::filesystem::path imagePathBeside(const std::filesystem::path& target, const EmbeddedImage& image);
// Writes the image there atomically (beside, read back, renamed; AtomicFile.h) and returns the
// path. Throws std::runtime_error naming the file (or the target, for an image of no known format).
std::filesystem::path writeImageBeside(const std::filesystem::path& target, const EmbeddedImage& image);

} // namespace mien::model
