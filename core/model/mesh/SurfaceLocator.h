#pragma once
// The closest point of a triangle mesh's surface to a query point: a bounding-volume hierarchy
// over the triangles (median splits on the longest axis, leaves of a few triangles), searched
// nearest box first. For landmarks snapped to a surface, a warped face fitted to a scan, and
// tag weights carried from one mesh to another.

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

struct SurfacePoint
{
  int triangle = -1;                                     // -1 when the mesh has no triangles
  Eigen::Vector3f barycentric = Eigen::Vector3f::Zero(); // weights of the triangle's three corners
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  float distance = 0.0f;
};

// The closest point of one triangle to p, with its barycentric weights (Ericson, "Real-Time
// Collision Detection", 5.1.5).
Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c, Eigen::Vector3f& barycentric);

class SurfaceLocator
{
public:
  // `triangles` may be any subset of a mesh's (e.g. one part): `triangleIds` maps them back
  // (empty: the identity). Positions are copied; the locator does not follow a moving mesh.
  SurfaceLocator(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                 std::vector<int> triangleIds = {});

  // The closest surface point (distance no greater than `maxDistance`, else triangle -1).
  SurfacePoint closest(const Eigen::Vector3f& p, float maxDistance = 3.4e38f) const;
  // The closest point on a triangle facing the way `normal` does (their unit normals' dot product
  // at least `minDot`): a point between two touching lips lands on its own lip.
  SurfacePoint closestFacing(const Eigen::Vector3f& p, const Eigen::Vector3f& normal, float minDot,
                             float maxDistance = 3.4e38f) const;
  int triangleCount() const { return static_cast<int>(triangles_.cols()); }

private:
  struct Node
  {
    Eigen::Vector3f lo, hi;
    int first, count; // a leaf's triangles in order_[first, first + count); count 0: inner
    int left, right;
  };
  int build(int first, int count, std::vector<Eigen::Vector3f>& centres);
  SurfacePoint search(const Eigen::Vector3f& p, const Eigen::Vector3f* normal, float minDot, float maxDistance) const;
  Eigen::Matrix3Xf positions_;
  Eigen::Matrix3Xi triangles_;
  std::vector<int> ids_;
  std::vector<int> order_;
  Eigen::Matrix3Xf normals_; // unit normal per triangle (zero for a degenerate one)
  float tieSquared_ = 0.0f;  // squared distances closer than this are ties
  std::vector<Node> nodes_;
};

} // namespace mien::model
