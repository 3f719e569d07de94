#include "common/TargetShape.h"

#include "common/DocumentLoader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"
#include "model/mesh/Landmarks.h"

#include <cctype>
#include <unordered_set>

#include <stdexcept>

namespace mien::app
{

Eigen::Matrix3Xf readTargetShape(const std::filesystem::path& path, const model::Face& face)
{
  const model::LoadedProject loaded = loadDocument(path);
  const model::TriangleMesh& mesh = loaded.document.face.mesh;
  const int n = face.mesh.vertexCount();
  const int eyes = face.leftEye.vertexCount() + face.rightEye.vertexCount();
  const int count = mesh.vertexCount();
  if (count != n && !(eyes > 0 && count == n + eyes))
  {
    throw std::runtime_error(path.string() + ": " + std::to_string(count) + " vertices; the face has " +
                             std::to_string(n) +
                             " (a posed copy of the same mesh is needed: the same vertices in the same order)");
  }
  if (mesh.triangleCount() >= face.mesh.triangleCount() &&
      mesh.triangles().leftCols(face.mesh.triangleCount()) != face.mesh.triangles())
  {
    throw std::runtime_error(
      path.string() + ": its triangles are not the face's: the vertices are in another order or the mesh differs");
  }
  return mesh.restPositions().leftCols(n);
}

model::FitTarget readLandmarkTarget(const std::filesystem::path& landmarksPath, const model::Face& face,
                                    const std::filesystem::path& meshPath)
{
  const std::string where = landmarksPath.string();
  if (face.landmarks.empty())
  {
    throw std::runtime_error(where + ": the face has no landmarks to fit by (the default face and a project rigged by "
                                     "`mien rig` have them; place them with Tools ▸ Landmarks)");
  }
  model::LoadedProject mesh;
  if (!meshPath.empty())
  {
    mesh = loadDocument(meshPath);
  }
  const int meshVertices = meshPath.empty() ? -1 : mesh.document.face.mesh.vertexCount();
  const model::LandmarkFile file = model::loadLandmarksFile(where, meshVertices);
  if (file.landmarks.empty())
  {
    throw std::runtime_error(where + ": no landmarks to fit");
  }
  model::FitTarget target;
  target.positions.resize(3, file.landmarks.size());
  for (const model::Landmark& l : file.landmarks.list())
  {
    const model::Landmark* own = face.landmarks.find(l.name);
    if (own == nullptr)
    {
      std::string names;
      for (const model::Landmark& o : face.landmarks.list())
      {
        names += (names.empty() ? "" : ", ") + o.name;
      }
      throw std::runtime_error(where + ": landmark " + l.name + ": the face has no landmark of that name (it has " +
                               names + ")");
    }
    if (own->vertex < 0)
    {
      throw std::runtime_error(where + ": landmark " + l.name +
                               ": the face's own is a point, not a vertex; place it on the skin (Tools ▸ Landmarks)");
    }
    if (l.vertex >= 0 && meshPath.empty())
    {
      throw std::runtime_error(where + ": landmark " + l.name + ": a vertex index (" + std::to_string(l.vertex) +
                               ") names a place on a mesh: give the mesh with --target, or a point [x, y, z]");
    }
    target.positions.col(static_cast<Eigen::Index>(target.vertices.size())) =
      l.vertex >= 0 ? Eigen::Vector3f(mesh.document.face.mesh.restPositions().col(l.vertex)) : l.point;
    target.vertices.push_back(own->vertex);
  }
  return target;
}

model::FitTarget readPointsTarget(const std::filesystem::path& path, const model::Face& face)
{
  // 64 bytes a point is generous; a file beyond what a mesh of the largest size could need is refused.
  const std::string text = model::readInputFile(path, 64 * model::limits::maxVertices);
  model::TextScanner scan(text, path.string(), 1, " \t\r\f\v,;");
  const int n = face.mesh.vertexCount();
  std::vector<Eigen::Vector3f> points;
  model::FitTarget target;
  std::unordered_set<int> seen;
  bool first = true;
  while (scan.nextLine())
  {
    const std::string_view lead = scan.token();
    long long vertex = 0;
    if (!model::parseWhole(lead, vertex))
    {
      if (first && !lead.empty() && std::isalpha(static_cast<unsigned char>(lead.front())))
      {
        first = false; // the columns' names
        continue;
      }
      scan.fail("expected a vertex index, then x y z; found \"" + std::string(lead) + "\"");
    }
    first = false;
    if (vertex < 0 || vertex >= n)
    {
      scan.fail("vertex " + std::to_string(vertex) + ": the face has vertices 0 to " + std::to_string(n - 1));
    }
    if (!seen.insert(static_cast<int>(vertex)).second)
    {
      scan.fail("vertex " + std::to_string(vertex) + " is given twice");
    }
    Eigen::Vector3f p;
    p.x() = scan.coordinate("x");
    p.y() = scan.coordinate("y");
    p.z() = scan.coordinate("z");
    if (!scan.atLineEnd())
    {
      scan.fail("expected four columns (vertex x y z); found more");
    }
    points.push_back(p);
    target.vertices.push_back(static_cast<int>(vertex));
  }
  if (points.empty())
  {
    throw model::FileFormatError(path.string() + ": no points (expected lines \"VERTEX X Y Z\")");
  }
  target.positions.resize(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    target.positions.col(static_cast<Eigen::Index>(i)) = points[i];
  }
  return target;
}

} // namespace mien::app
