#include "common/TargetShape.h"

#include "common/DocumentLoader.h"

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

} // namespace mien::app
