#include "model/mesh/TriangleMesh.h"

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace mien::model
{

TriangleMesh::TriangleMesh(Eigen::Matrix3Xf restPositions, Eigen::Matrix3Xi triangles)
  : rest_(std::move(restPositions))
  , triangles_(std::move(triangles))
{
  const int n = vertexCount();
  for (int v = 0; v < n; ++v)
  {
    if (!rest_.col(v).allFinite())
    {
      throw std::invalid_argument("vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  vtOffsets_.assign(static_cast<size_t>(n) + 1, 0);
  for (int t = 0; t < triangleCount(); ++t)
  {
    const auto tri = triangles_.col(t);
    for (int c = 0; c < 3; ++c)
    {
      if (tri[c] < 0 || tri[c] >= n)
      {
        throw std::invalid_argument("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(tri[c]) +
                                    ", but there are " + std::to_string(n) + " vertices");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      throw std::invalid_argument("triangle " + std::to_string(t) + " repeats a vertex");
    }
    for (int c = 0; c < 3; ++c)
    {
      ++vtOffsets_[static_cast<size_t>(tri[c]) + 1];
    }
  }
  for (int v = 0; v < n; ++v)
  {
    vtOffsets_[static_cast<size_t>(v) + 1] += vtOffsets_[static_cast<size_t>(v)];
  }
  vtTriangles_.resize(static_cast<size_t>(vtOffsets_.back()));
  std::vector<int> fill(vtOffsets_.begin(), vtOffsets_.end() - 1);
  for (int t = 0; t < triangleCount(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      vtTriangles_[static_cast<size_t>(fill[static_cast<size_t>(triangles_(c, t))]++)] = t;
    }
  }
  Eigen::Matrix3Xf normals;
  computeVertexNormals(rest_, normals); // restNormals_ is still empty here: fallback is +z
  restNormals_ = std::move(normals);
  restCrosses_.resize(3, triangleCount());
  for (int t = 0; t < triangleCount(); ++t)
  {
    restCrosses_.col(t) = triangleCross(rest_, t);
  }
}

Eigen::Vector3f TriangleMesh::vertexNormal(const Eigen::Matrix3Xf& positions, int v,
                                           const Eigen::Vector3f& fallback) const
{
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  const int end = vtOffsets_[static_cast<size_t>(v) + 1];
  for (int i = vtOffsets_[static_cast<size_t>(v)]; i < end; ++i)
  {
    sum += triangleCross(positions, vtTriangles_[static_cast<size_t>(i)]);
  }
  return normalFromSum(sum, fallback);
}

void TriangleMesh::computeVertexNormals(const Eigen::Matrix3Xf& positions, Eigen::Matrix3Xf& normals) const
{
  normals.resize(3, vertexCount());
  // Before restNormals_ exists (construction), isolated vertices fall back to +z.
  const bool haveRest = restNormals_.cols() == vertexCount();
  for (int v = 0; v < vertexCount(); ++v)
  {
    const Eigen::Vector3f fallback = haveRest ? Eigen::Vector3f(restNormals_.col(v)) : Eigen::Vector3f::UnitZ();
    normals.col(v) = vertexNormal(positions, v, fallback);
  }
}

} // namespace mien::model
