// PLY, OFF and STL through our own readers (PolygonMesh.h): the file is read once, in full, and
// its polygons are fan-triangulated from each polygon's first vertex in file order. Every face
// is kept as written, whatever its topology; only triangles that repeat a vertex are dropped.

#include "meshes/MeshImporters.h"

#include "meshes/PolygonMesh.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <fstream>

namespace mien::plugin
{

model::Document meshOnlyDocument(model::TriangleMesh mesh)
{
  model::Document document;
  document.face = model::meshOnlyFace(std::move(mesh));
  return document;
}

namespace
{

using Reader = meshes::PolygonMesh (*)(const std::string&, const std::string&);
using Sniffer = bool (*)(const std::string& head, unsigned long long size);

// The polygons fan-triangulated, and for each group (an STL solid) the triangles made of its
// polygons, as parts. A triangle that repeats a vertex (a polygon written with a vertex twice)
// has no area or normal: it is dropped and counted in a warning.
struct Triangulation
{
  Eigen::Matrix3Xi triangles;
  std::vector<model::MeshPart> parts;
};

Triangulation triangulate(const meshes::PolygonMesh& mesh, std::vector<std::string>& warnings, const std::string& name)
{
  std::vector<int> triangles;
  std::vector<model::MeshPart> parts;
  size_t degenerate = 0;
  size_t group = 0;
  for (size_t p = 0; p < mesh.polygonCount(); ++p)
  {
    while (group < mesh.groups.size() && mesh.groups[group].firstPolygon == p)
    {
      parts.push_back({mesh.groups[group].name, {}, std::nullopt});
      ++group;
    }
    const auto corner = [&](int k) { return mesh.indices[static_cast<size_t>(k)]; };
    const int begin = mesh.polygonOffsets[p];
    const int end = mesh.polygonOffsets[p + 1];
    for (int i = begin + 1; i + 1 < end; ++i)
    {
      const int a = corner(begin), b = corner(i), c = corner(i + 1);
      if (a == b || b == c || a == c)
      {
        ++degenerate;
        continue;
      }
      if (!parts.empty())
      {
        parts.back().triangles.push_back(static_cast<int>(triangles.size() / 3));
      }
      triangles.insert(triangles.end(), {a, b, c});
    }
  }
  if (triangles.empty())
  {
    throw model::FileFormatError(name + ": no faces: every face repeats a vertex");
  }
  if (degenerate > 0)
  {
    warnings.push_back(name + ": " + model::countOf(degenerate, "degenerate triangle") +
                       " (a face repeating a vertex) dropped");
  }
  std::erase_if(parts, [](const model::MeshPart& part) { return part.triangles.empty(); });
  return {Eigen::Map<const Eigen::Matrix3Xi>(triangles.data(), 3, static_cast<Eigen::Index>(triangles.size() / 3)),
          std::move(parts)};
}

// The vertex colours, texture coordinates and texture the reader found.
void addSurface(ImportResult& result, const meshes::PolygonMesh& mesh, const std::filesystem::path& path,
                const std::string& name)
{
  const size_t n = mesh.vertexCount();
  if (!mesh.colours.empty())
  {
    result.document.face.skinColours =
      Eigen::Map<const Eigen::Matrix3Xf>(mesh.colours.data(), 3, static_cast<Eigen::Index>(n));
  }
  if (!mesh.uvs.empty())
  {
    result.document.face.uvs = Eigen::Map<const Eigen::Matrix2Xf>(mesh.uvs.data(), 2, static_cast<Eigen::Index>(n));
  }
  if (!mesh.textureFile.empty())
  {
    // Relative to the PLY's folder, as OBJ's map_Kd is to the .mtl's.
    const std::filesystem::path texture = path.parent_path() / mesh.textureFile;
    if (const auto problem = model::textureFileProblem(texture, !mesh.uvs.empty()))
    {
      result.warnings.push_back(name + ": texture " + texture.string() + " (comment TextureFile) " + *problem);
    }
    else
    {
      result.document.face.baseColourTexture = texture;
    }
  }
}

ImportResult readPolygonMesh(const std::filesystem::path& path, Reader read)
{
  const std::string name = path.string();
  const meshes::PolygonMesh mesh = read(model::readInputFile(path, model::limits::maxFileBytes), name);
  ImportResult result;
  result.warnings = mesh.warnings;
  Triangulation triangulation = triangulate(mesh, result.warnings, name);
  Eigen::Matrix3Xf positions =
    Eigen::Map<const Eigen::Matrix3Xf>(mesh.positions.data(), 3, static_cast<Eigen::Index>(mesh.vertexCount()));
  result.document = meshOnlyDocument(model::TriangleMesh(std::move(positions), std::move(triangulation.triangles)));
  result.document.face.parts = std::move(triangulation.parts);
  addSurface(result, mesh, path, name);
  result.warnings.push_back(name + ": a mesh only: no muscles, tags or eyes yet");
  return result;
}

std::string fileHead(const std::filesystem::path& path, unsigned long long& size)
{
  std::error_code error;
  size = std::filesystem::file_size(path, error);
  if (error)
  {
    return {};
  }
  std::ifstream in(path, std::ios::binary);
  std::string head(84, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head;
}

class PolygonMeshImporter final : public Importer
{
public:
  PolygonMeshImporter(std::string name, std::string extension, Reader reader, Sniffer sniff)
    : name_(std::move(name))
    , extension_(std::move(extension))
    , read_(reader)
    , sniff_(sniff)
  {
  }
  std::string name() const override { return name_; }
  std::vector<std::string> extensions() const override { return {extension_}; }
  unsigned provides() const override { return providesMesh; }
  // By extension, and only for files that start like the format.
  int score(const std::filesystem::path& path) const override
  {
    if (extensionScore(path, extensions()) == 0)
    {
      return 0;
    }
    unsigned long long size = 0;
    const std::string head = fileHead(path, size);
    return sniff_(head, size) ? 60 : 0;
  }
  ImportResult read(const std::filesystem::path& path, const Options&) const override
  {
    return readPolygonMesh(path, read_);
  }

private:
  std::string name_;
  std::string extension_;
  Reader read_;
  Sniffer sniff_;
};

} // namespace

std::unique_ptr<Importer> makePlyImporter()
{
  return std::make_unique<PolygonMeshImporter>(
    "ply-mesh", ".ply", &meshes::readPly,
    [](const std::string& head, unsigned long long) { return meshes::looksLikePly(head); });
}

std::unique_ptr<Importer> makeOffImporter()
{
  return std::make_unique<PolygonMeshImporter>(
    "off-mesh", ".off", &meshes::readOff,
    [](const std::string& head, unsigned long long) { return meshes::looksLikeOff(head); });
}

std::unique_ptr<Importer> makeStlImporter()
{
  return std::make_unique<PolygonMeshImporter>("stl-mesh", ".stl", &meshes::readStl, &meshes::looksLikeStl);
}

} // namespace mien::plugin
