// The posed face as PLY: binary little-endian by default (exact and compact), ASCII on request
// with each coordinate in the fewest digits that read back as the same float. Vertices in the
// face's own order, then the eyeballs'; written by our own code, not OpenMesh's, so the order and
// the bits are ours to promise.

#include "meshes/MeshExporters.h"

#include "model/base/AtomicFile.h"
#include "model/mesh/FaceImage.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mien::plugin
{
namespace
{

// One mesh's share of the file: positions (and normals) and triangles over its own vertices.
struct PlyPiece
{
  const Eigen::Matrix3Xf* positions;
  const Eigen::Matrix3Xf* normals;
  const Eigen::Matrix3Xi* triangles;
  const Eigen::Matrix3Xf* colours; // null: white (eyeballs carry no skin colour)
  const Eigen::Matrix2Xf* uvs;     // null: (0, 0) (eyeballs carry no UVs)
};

// The `comment TextureFile NAME` line (MeshLab's convention, which our importer reads), naming the
// face's image relative to the PLY's folder where it can; "" when the name cannot go in a PLY
// header (printable ASCII only, one line: our importer refuses any other byte there).
std::string textureComment(const std::filesystem::path& texture, const std::filesystem::path& out)
{
  const std::string name = model::pathFromFolder(texture, out.parent_path()).generic_string();
  const bool printable = std::all_of(name.begin(), name.end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
  if (name.empty() || !printable || name.front() == ' ' || name.back() == ' ')
  {
    return {};
  }
  return "comment TextureFile " + name + "\n";
}

class PlyWriter
{
public:
  explicit PlyWriter(bool ascii)
    : ascii_(ascii)
  {
  }

  void number(float value)
  {
    if (ascii_)
    {
      char buffer[32];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
      separate();
      out_.append(buffer, end);
    }
    else
    {
      binary(value);
    }
  }
  void byte(unsigned char value)
  {
    if (ascii_)
    {
      separate();
      out_ += std::to_string(value);
    }
    else
    {
      out_.push_back(static_cast<char>(value));
    }
  }
  void index(std::int32_t value)
  {
    if (ascii_)
    {
      separate();
      out_ += std::to_string(value);
    }
    else
    {
      binary(value);
    }
  }
  void endElement()
  {
    if (ascii_)
    {
      out_ += '\n';
      lineStart_ = true;
    }
  }
  std::string& text() { return out_; }

private:
  void separate()
  {
    if (!lineStart_)
    {
      out_ += ' ';
    }
    lineStart_ = false;
  }
  template <typename T>
  void binary(T value)
  {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
    {
      std::reverse(raw, raw + sizeof(T));
    }
    out_.append(raw, sizeof(T));
  }

  bool ascii_;
  bool lineStart_ = true;
  std::string out_;
};

unsigned char colourByte(float c)
{
  return static_cast<unsigned char>(std::lround(std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f) * 255.0f));
}

// The face, then the eyes if asked for and present.
std::vector<PlyPiece> piecesOf(const model::Face& face, const model::PosedFace& posed, bool eyes, bool colours,
                               bool uvs)
{
  std::vector<PlyPiece> pieces{{&posed.positions, &posed.normals, &face.mesh.triangles(),
                                colours ? &face.skinColours : nullptr, uvs ? &face.uvs : nullptr}};
  if (eyes)
  {
    if (!face.leftEye.empty())
    {
      pieces.push_back({&posed.leftEyePositions, &posed.leftEyeNormals, &face.leftEye.triangles(), nullptr, nullptr});
    }
    if (!face.rightEye.empty())
    {
      pieces.push_back(
        {&posed.rightEyePositions, &posed.rightEyeNormals, &face.rightEye.triangles(), nullptr, nullptr});
    }
  }
  return pieces;
}

// The texture comment for a face with UVs ("" without an image).
std::string textureCommentOf(const model::Face& face, const std::filesystem::path& path)
{
  // The image goes with the UVs: a file by its name; an embedded one (from a GLB or FBX) written
  // beside the PLY first, since a PLY cannot hold it.
  if (!face.baseColourImage.empty())
  {
    return textureComment(model::writeImageBeside(path, face.baseColourImage), path);
  }
  if (!face.baseColourTexture.empty())
  {
    return textureComment(face.baseColourTexture, path);
  }
  return {};
}

void writeHeader(PlyWriter& out, bool ascii, const std::string& texture, const std::vector<PlyPiece>& pieces,
                 bool normals, bool colours, bool uvs)
{
  Eigen::Index vertices = 0;
  Eigen::Index triangles = 0;
  for (const PlyPiece& piece : pieces)
  {
    vertices += piece.positions->cols();
    triangles += piece.triangles->cols();
  }
  std::string& text = out.text();
  text = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") + " 1.0\ncomment written by Mien\n" +
         texture + "element vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals)
  {
    text += "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (colours)
  {
    text += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  if (uvs)
  {
    text += "property float s\nproperty float t\n"; // Blender's and OpenMesh's names
  }
  text += "element face " + std::to_string(triangles) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

void writeVertices(PlyWriter& out, const std::vector<PlyPiece>& pieces, bool normals, bool colours, bool uvs)
{
  for (const PlyPiece& piece : pieces)
  {
    for (Eigen::Index v = 0; v < piece.positions->cols(); ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        out.number((*piece.positions)(c, v));
      }
      for (int c = 0; normals && c < 3; ++c)
      {
        out.number((*piece.normals)(c, v));
      }
      for (int c = 0; colours && c < 3; ++c)
      {
        out.byte(piece.colours != nullptr ? colourByte((*piece.colours)(c, v)) : 255);
      }
      for (int c = 0; uvs && c < 2; ++c)
      {
        out.number(piece.uvs != nullptr ? (*piece.uvs)(c, v) : 0.0f);
      }
      out.endElement();
    }
  }
}

// The pieces' triangles, their indices into the vertices of all pieces.
void writeTriangles(PlyWriter& out, const std::vector<PlyPiece>& pieces)
{
  std::int32_t base = 0;
  for (const PlyPiece& piece : pieces)
  {
    for (Eigen::Index t = 0; t < piece.triangles->cols(); ++t)
    {
      out.byte(3);
      for (int c = 0; c < 3; ++c)
      {
        out.index(base + (*piece.triangles)(c, t));
      }
      out.endElement();
    }
    base += static_cast<std::int32_t>(piece.positions->cols());
  }
}

class PlyExporter final : public Exporter
{
public:
  std::string name() const override { return "ply-mesh"; }
  std::vector<std::string> extensions() const override { return {".ply"}; }
  std::vector<OptionSpec> options() const override
  {
    return {{"ascii", "bool", "false", "Write ASCII instead of binary little-endian"},
            {"normals", "bool", "false", "Also write the posed vertex normals (nx ny nz)"},
            {"eyes", "bool", "true", "Append the eyeballs' vertices and faces after the face's"}};
  }

  void write(const model::Document& doc, const model::PosedFace& posed, const std::filesystem::path& path,
             const Options& options) const override
  {
    const model::Face& face = doc.face;
    const bool normals = options.flag("normals");
    const bool colours = face.skinColours.cols() == face.mesh.vertexCount() && face.mesh.vertexCount() > 0;
    const bool uvs = face.uvs.cols() == face.mesh.vertexCount() && face.mesh.vertexCount() > 0;
    const std::vector<PlyPiece> pieces = piecesOf(face, posed, options.flag("eyes"), colours, uvs);
    const std::string texture = uvs ? textureCommentOf(face, path) : std::string();
    PlyWriter out(options.flag("ascii"));
    writeHeader(out, options.flag("ascii"), texture, pieces, normals, colours, uvs);
    writeVertices(out, pieces, normals, colours, uvs);
    writeTriangles(out, pieces);
    model::writeFileAtomically(path, out.text());
  }
};

} // namespace

std::unique_ptr<Exporter> makePlyExporter()
{
  return std::make_unique<PlyExporter>();
}

} // namespace mien::plugin
