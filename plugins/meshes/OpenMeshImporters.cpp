// PLY, OFF and STL through OpenMesh. Every file is first read in full by our validator
// (ValidatedMesh.h), because Debian's OpenMesh abort()s on some malformed input; only a file
// that passes reaches OpenMesh, and OpenMesh reads exactly the validated values (a private copy,
// so the file cannot change in between; PLY and OFF laid out as OpenMesh's readers expect, see
// ValidatedMesh.h). OpenMesh's vertices must then agree with ours, value for value. The triangles are the validated polygons fan-triangulated from each polygon's first
// vertex in file order: OpenMesh's half-edge mesh drops non-manifold faces and may start a
// face's vertex cycle elsewhere, and a face mesh must keep every face as written.

#include "meshes/MeshImporters.h"

#include "meshes/ValidatedMesh.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/base/TemporaryFile.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <fstream>
#include <optional>
#include <stdexcept>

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

using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<>;
using Validator = meshes::ValidatedMesh (*)(const std::string&, const std::string&);
using Sniffer = bool (*)(const std::string& head, unsigned long long size);

// OpenMesh reads the validated bytes, from a private temporary file named with the format's
// extension (OpenMesh picks its reader by extension), removed again when done.
void readWithOpenMesh(OpenMeshPoly& om, meshes::ValidatedMesh& checked, const std::string& bytes,
                      const std::string& extension, const std::string& name)
{
  std::optional<model::TemporaryFile> copy;
  try
  {
    copy.emplace(checked.forOpenMesh.empty() ? bytes : checked.forOpenMesh, extension, "mien-import");
  }
  catch (const std::runtime_error& e)
  {
    throw std::runtime_error(name + ": cannot write a temporary copy for OpenMesh (" + e.what() + ")");
  }
  std::string().swap(checked.forOpenMesh);
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(om, copy->path().string(), options))
  {
    throw model::FileFormatError(name + ": OpenMesh could not read the file");
  }
}

// OpenMesh adds copies of the vertices of a face it cannot attach (a non-manifold edge or
// vertex) after the file's own; the file's vertices come first, and must be the same.
Eigen::Matrix3Xf agreedPositions(const OpenMeshPoly& om, const meshes::ValidatedMesh& checked, const std::string& name)
{
  const size_t n = checked.vertexCount();
  if (om.n_vertices() < n)
  {
    throw model::FileFormatError(name + ": OpenMesh read " + std::to_string(om.n_vertices()) +
                                 " vertices, the file has " + std::to_string(n));
  }
  Eigen::Matrix3Xf positions(3, static_cast<Eigen::Index>(n));
  for (size_t v = 0; v < n; ++v)
  {
    const auto& p = om.point(OpenMesh::VertexHandle(static_cast<int>(v)));
    for (int c = 0; c < 3; ++c)
    {
      if (p[c] != checked.positions[3 * v + static_cast<size_t>(c)])
      {
        throw model::FileFormatError(name + ": element vertex " + std::to_string(v) +
                                     ": OpenMesh read a different coordinate than the file holds");
      }
      positions(c, static_cast<Eigen::Index>(v)) = p[c];
    }
  }
  return positions;
}

// The validated polygons fan-triangulated from each polygon's first vertex.
Eigen::Matrix3Xi fanTriangles(const meshes::ValidatedMesh& checked)
{
  std::vector<int> triangles;
  for (size_t p = 0; p < checked.polygonCount(); ++p)
  {
    const int begin = checked.polygonOffsets[p];
    const int end = checked.polygonOffsets[p + 1];
    for (int i = begin + 1; i + 1 < end; ++i)
    {
      triangles.insert(triangles.end(),
                       {checked.indices[static_cast<size_t>(begin)], checked.indices[static_cast<size_t>(i)],
                        checked.indices[static_cast<size_t>(i + 1)]});
    }
  }
  return Eigen::Map<const Eigen::Matrix3Xi>(triangles.data(), 3, static_cast<Eigen::Index>(triangles.size() / 3));
}

// The vertex colours, texture coordinates and texture the validator found.
void addSurface(ImportResult& result, const meshes::ValidatedMesh& checked, const std::filesystem::path& path,
                const std::string& name)
{
  const size_t n = checked.vertexCount();
  if (!checked.colours.empty())
  {
    result.document.face.skinColours =
      Eigen::Map<const Eigen::Matrix3Xf>(checked.colours.data(), 3, static_cast<Eigen::Index>(n));
  }
  if (!checked.uvs.empty())
  {
    result.document.face.uvs = Eigen::Map<const Eigen::Matrix2Xf>(checked.uvs.data(), 2, static_cast<Eigen::Index>(n));
  }
  if (!checked.textureFile.empty())
  {
    // Relative to the PLY's folder, as OBJ's map_Kd is to the .mtl's.
    const std::filesystem::path texture = path.parent_path() / checked.textureFile;
    if (const auto problem = model::textureFileProblem(texture, !checked.uvs.empty()))
    {
      result.warnings.push_back(name + ": texture " + texture.string() + " (comment TextureFile) " + *problem);
    }
    else
    {
      result.document.face.baseColourTexture = texture;
    }
  }
}

ImportResult readThroughOpenMesh(const std::filesystem::path& path, const std::string& extension, Validator validate)
{
  const std::string name = path.string();
  const std::string bytes = model::readInputFile(path, model::limits::maxFileBytes);
  meshes::ValidatedMesh checked = validate(bytes, name);

  OpenMeshPoly om;
  readWithOpenMesh(om, checked, bytes, extension, name);
  Eigen::Matrix3Xf positions = agreedPositions(om, checked, name);
  const size_t n = checked.vertexCount();
  ImportResult result;
  if (om.n_vertices() > n || om.n_faces() != checked.polygonCount())
  {
    result.warnings.push_back(name + ": some faces are non-manifold (OpenMesh had to duplicate " +
                              std::to_string(om.n_vertices() - n) +
                              " vertices for them); the faces are kept as written, over the shared vertices");
  }
  result.document = meshOnlyDocument(model::TriangleMesh(std::move(positions), fanTriangles(checked)));
  addSurface(result, checked, path, name);
  result.warnings.insert(result.warnings.end(), checked.warnings.begin(), checked.warnings.end());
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

class OpenMeshImporter final : public Importer
{
public:
  OpenMeshImporter(std::string name, std::string extension, Validator validate, Sniffer sniff)
    : name_(std::move(name))
    , extension_(std::move(extension))
    , validate_(validate)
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
    return readThroughOpenMesh(path, extension_, validate_);
  }

private:
  std::string name_;
  std::string extension_;
  Validator validate_;
  Sniffer sniff_;
};

} // namespace

std::unique_ptr<Importer> makePlyImporter()
{
  return std::make_unique<OpenMeshImporter>(
    "ply-mesh", ".ply", &meshes::validatePly,
    [](const std::string& head, unsigned long long) { return meshes::looksLikePly(head); });
}

std::unique_ptr<Importer> makeOffImporter()
{
  return std::make_unique<OpenMeshImporter>(
    "off-mesh", ".off", &meshes::validateOff,
    [](const std::string& head, unsigned long long) { return meshes::looksLikeOff(head); });
}

std::unique_ptr<Importer> makeStlImporter()
{
  return std::make_unique<OpenMeshImporter>("stl-mesh", ".stl", &meshes::validateStl, &meshes::looksLikeStl);
}

} // namespace mien::plugin
