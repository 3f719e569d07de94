#pragma once
// A triangle mesh over shared vertices: rest positions and topology, fixed once built.
// Posed positions live outside (see PosedFace), so "reset" is simply evaluating from rest again.

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

class TriangleMesh
{
public:
  TriangleMesh() = default;
  // Throws std::invalid_argument when an index is out of range, a triangle repeats a vertex or a
  // coordinate is not finite: a mesh that exists is always valid.
  TriangleMesh(Eigen::Matrix3Xf restPositions, Eigen::Matrix3Xi triangles);

  int vertexCount() const { return static_cast<int>(rest_.cols()); }
  int triangleCount() const { return static_cast<int>(triangles_.cols()); }
  bool empty() const { return rest_.cols() == 0; }

  const Eigen::Matrix3Xf& restPositions() const { return rest_; }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }
  // Area-weighted vertex normals of the rest shape (see computeVertexNormals).
  const Eigen::Matrix3Xf& restNormals() const { return restNormals_; }

  // Vertex -> incident triangles, in compressed rows: the triangles around vertex v are
  // vertexTriangles()[vertexTriangleOffsets()[v] .. vertexTriangleOffsets()[v + 1]).
  const std::vector<int>& vertexTriangleOffsets() const { return vtOffsets_; }
  const std::vector<int>& vertexTriangles() const { return vtTriangles_; }

  // Vertex normals are area-weighted: the sum of the un-normalised cross products of the
  // triangles around a vertex (twice their area times their unit normal), normalised.
  // First a triangle's cross product:
  Eigen::Vector3f triangleCross(const Eigen::Matrix3Xf& positions, int t) const
  {
    const auto tri = triangles_.col(t);
    const Eigen::Vector3f p0 = positions.col(tri[0]);
    return (positions.col(tri[1]) - p0).cross(positions.col(tri[2]) - p0);
  }
  // ... then the normal of a vertex from the sum of its triangles' crosses, in the order of
  // vertexTriangles(); a vertex with no area around it gets `fallback`.
  static Eigen::Vector3f normalFromSum(const Eigen::Vector3f& sum, const Eigen::Vector3f& fallback)
  {
    const float length = sum.norm();
    return length > 0.0f ? Eigen::Vector3f(sum / length) : fallback;
  }
  Eigen::Vector3f vertexNormal(const Eigen::Matrix3Xf& positions, int v, const Eigen::Vector3f& fallback) const;
  // All vertex normals, serially: the reference the fast evaluator must reproduce exactly.
  void computeVertexNormals(const Eigen::Matrix3Xf& positions, Eigen::Matrix3Xf& normals) const;
  const Eigen::Matrix3Xf& restTriangleCrosses() const { return restCrosses_; }

  bool operator==(const TriangleMesh& other) const
  {
    // Eigen's == needs equal sizes.
    return rest_.cols() == other.rest_.cols() && triangles_.cols() == other.triangles_.cols() && rest_ == other.rest_ &&
           triangles_ == other.triangles_;
  }

private:
  Eigen::Matrix3Xf rest_;
  Eigen::Matrix3Xi triangles_;
  Eigen::Matrix3Xf restNormals_;
  Eigen::Matrix3Xf restCrosses_;
  std::vector<int> vtOffsets_;
  std::vector<int> vtTriangles_;
};

} // namespace mien::model
