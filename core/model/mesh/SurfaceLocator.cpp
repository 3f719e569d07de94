#include "model/mesh/SurfaceLocator.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mien::model
{

Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c, Eigen::Vector3f& barycentric)
{
  const Eigen::Vector3f ab = b - a;
  const Eigen::Vector3f ac = c - a;
  const Eigen::Vector3f ap = p - a;
  const float d1 = ab.dot(ap);
  const float d2 = ac.dot(ap);
  if (d1 <= 0.0f && d2 <= 0.0f)
  {
    barycentric = {1, 0, 0};
    return a;
  }
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp);
  const float d4 = ac.dot(bp);
  if (d3 >= 0.0f && d4 <= d3)
  {
    barycentric = {0, 1, 0};
    return b;
  }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
  {
    const float v = d1 / (d1 - d3);
    barycentric = {1 - v, v, 0};
    return a + v * ab;
  }
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp);
  const float d6 = ac.dot(cp);
  if (d6 >= 0.0f && d5 <= d6)
  {
    barycentric = {0, 0, 1};
    return c;
  }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
  {
    const float w = d2 / (d2 - d6);
    barycentric = {1 - w, 0, w};
    return a + w * ac;
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
  {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    barycentric = {0, 1 - w, w};
    return b + w * (c - b);
  }
  const float sum = va + vb + vc;
  if (!(sum > 0.0f)) // a degenerate triangle: its nearest corner
  {
    const float da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
    barycentric = da <= db && da <= dc ? Eigen::Vector3f(1, 0, 0)
                  : db <= dc           ? Eigen::Vector3f(0, 1, 0)
                                       : Eigen::Vector3f(0, 0, 1);
    return barycentric.x() * a + barycentric.y() * b + barycentric.z() * c;
  }
  const float v = vb / sum;
  const float w = vc / sum;
  barycentric = {1 - v - w, v, w};
  return a + ab * v + ac * w;
}

SurfaceLocator::SurfaceLocator(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                               std::vector<int> triangleIds)
  : positions_(positions)
  , triangles_(triangles)
  , ids_(std::move(triangleIds))
{
  const int n = static_cast<int>(triangles_.cols());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Eigen::Vector3f> centres(n);
  normals_.resize(3, n);
  for (int t = 0; t < n; ++t)
  {
    const Eigen::Vector3f a = positions_.col(triangles_(0, t));
    const Eigen::Vector3f cross = (positions_.col(triangles_(1, t)) - a).cross(positions_.col(triangles_(2, t)) - a);
    const float length = cross.norm();
    normals_.col(t) = length > 0.0f ? Eigen::Vector3f(cross / length) : Eigen::Vector3f::Zero();
    centres[t] =
      (positions_.col(triangles_(0, t)) + positions_.col(triangles_(1, t)) + positions_.col(triangles_(2, t))) / 3.0f;
  }
  nodes_.reserve(n > 0 ? 2 * n / 4 + 8 : 1);
  // Distances this close count as equal (float noise on the mesh's scale).
  if (positions_.cols() > 0)
  {
    const float diagonal = (positions_.rowwise().maxCoeff() - positions_.rowwise().minCoeff()).norm();
    tieSquared_ = 1e-10f * diagonal * diagonal;
  }
  if (n > 0)
  {
    build(0, n, centres);
  }
}

int SurfaceLocator::build(int first, int count, std::vector<Eigen::Vector3f>& centres)
{
  Node node{Eigen::Vector3f::Constant(3.4e38f), Eigen::Vector3f::Constant(-3.4e38f), first, count, -1, -1};
  for (int i = first; i < first + count; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3f q = positions_.col(triangles_(k, order_[i]));
      node.lo = node.lo.cwiseMin(q);
      node.hi = node.hi.cwiseMax(q);
    }
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  constexpr int leafSize = 4;
  if (count <= leafSize)
  {
    nodes_[index].first = first;
    nodes_[index].count = count;
    nodes_[index].left = nodes_[index].right = -1;
    return index;
  }
  int axis = 0;
  (node.hi - node.lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
  const int left = build(first, half, centres);
  const int right = build(first + half, count - half, centres);
  nodes_[index].first = 0;
  nodes_[index].count = 0;
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

namespace
{
float boxDistanceSquared(const Eigen::Vector3f& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi)
{
  const Eigen::Vector3f d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0f);
  return d.squaredNorm();
}
} // namespace

SurfacePoint SurfaceLocator::closest(const Eigen::Vector3f& p, float maxDistance) const
{
  return search(p, nullptr, 0.0f, maxDistance);
}

SurfacePoint SurfaceLocator::closestFacing(const Eigen::Vector3f& p, const Eigen::Vector3f& normal, float minDot,
                                           float maxDistance) const
{
  return search(p, &normal, minDot, maxDistance);
}

SurfacePoint SurfaceLocator::search(const Eigen::Vector3f& p, const Eigen::Vector3f* normal, float minDot,
                                    float maxDistance) const
{
  SurfacePoint best;
  if (nodes_.empty())
  {
    return best;
  }
  float bestSquared = maxDistance < 1.8e19f ? maxDistance * maxDistance : 3.4e38f;
  // An explicit stack, nearer child last so it is searched first.
  float bestDot = -2.0f;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = nodes_[stack[--top]];
    if (boxDistanceSquared(p, node.lo, node.hi) > bestSquared)
    {
      continue;
    }
    if (node.count > 0)
    {
      for (int i = node.first; i < node.first + node.count; ++i)
      {
        const int t = order_[i];
        if (normal != nullptr && normals_.col(t).dot(*normal) < minDot)
        {
          continue;
        }
        Eigen::Vector3f bary;
        const Eigen::Vector3f q =
          closestPointOnTriangle(p, positions_.col(triangles_(0, t)), positions_.col(triangles_(1, t)),
                                 positions_.col(triangles_(2, t)), bary);
        const float d2 = (q - p).squaredNorm();
        // Facing: of two triangles as near (a point on a seam where two surfaces touch), the one
        // facing more the way asked.
        const float dot = normal != nullptr ? normals_.col(t).dot(*normal) : 0.0f;
        const float tie = tieSquared_;
        if (d2 < bestSquared - tie || (d2 <= bestSquared + tie && (best.triangle < 0 || dot > bestDot)))
        {
          bestDot = dot;
          bestSquared = d2;
          best.triangle = ids_.empty() ? t : ids_[t];
          best.barycentric = bary;
          best.point = q;
        }
      }
      continue;
    }
    const float dl = boxDistanceSquared(p, nodes_[node.left].lo, nodes_[node.left].hi);
    const float dr = boxDistanceSquared(p, nodes_[node.right].lo, nodes_[node.right].hi);
    if (dl < dr)
    {
      stack[top++] = node.right;
      stack[top++] = node.left;
    }
    else
    {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  if (best.triangle >= 0)
  {
    best.distance = std::sqrt(bestSquared);
  }
  return best;
}

} // namespace mien::model
