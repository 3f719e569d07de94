#include "model/mesh/MeshChecks.h"

#include "model/base/FileFormatError.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace mien::model
{
namespace
{

// Whether the segment p→q crosses triangle (a, b, c), strictly inside both (Möller–Trumbore in
// double precision, with a small margin so that edges merely touching do not count).
bool segmentCrosses(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  constexpr double margin = 1e-9;
  const Eigen::Vector3d d = q - p;
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::fabs(det) < 1e-18)
  {
    return false; // parallel (or coplanar): not counted
  }
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = p - a;
  const double u = inv * s.dot(h);
  if (u <= margin || u >= 1.0 - margin)
  {
    return false;
  }
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = inv * d.dot(qv);
  if (v <= margin || u + v >= 1.0 - margin)
  {
    return false;
  }
  const double t = inv * e2.dot(qv);
  return t > margin && t < 1.0 - margin;
}

bool trianglesCross(const Eigen::Vector3d (&a)[3], const Eigen::Vector3d (&b)[3])
{
  for (int i = 0; i < 3; ++i)
  {
    if (segmentCrosses(a[i], a[(i + 1) % 3], b[0], b[1], b[2]) ||
        segmentCrosses(b[i], b[(i + 1) % 3], a[0], a[1], a[2]))
    {
      return true;
    }
  }
  return false;
}

} // namespace

std::vector<std::pair<int, int>> selfIntersections(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                                                   size_t limit)
{
  std::vector<std::pair<int, int>> found;
  const int count = static_cast<int>(triangles.cols());
  if (count < 2)
  {
    return found;
  }
  // Cells about the size of an average triangle's box.
  Eigen::AlignedBox3f all;
  double extent = 0.0;
  std::vector<Eigen::AlignedBox3f> boxes(static_cast<size_t>(count));
  for (int t = 0; t < count; ++t)
  {
    Eigen::AlignedBox3f& box = boxes[static_cast<size_t>(t)];
    for (int c = 0; c < 3; ++c)
    {
      box.extend(Eigen::Vector3f(positions.col(triangles(c, t))));
    }
    all.extend(box);
    extent += box.diagonal().maxCoeff();
  }
  const float cell = std::max(1e-6f, static_cast<float>(2.0 * extent / count));
  const auto key = [](long x, long y, long z) { return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L); };
  std::unordered_map<long, std::vector<int>> grid;
  const auto cellOf = [&](float value, float origin) { return static_cast<long>(std::floor((value - origin) / cell)); };
  const Eigen::Vector3f origin = all.min();
  for (int t = 0; t < count; ++t)
  {
    const Eigen::AlignedBox3f& box = boxes[static_cast<size_t>(t)];
    for (long x = cellOf(box.min().x(), origin.x()); x <= cellOf(box.max().x(), origin.x()); ++x)
      for (long y = cellOf(box.min().y(), origin.y()); y <= cellOf(box.max().y(), origin.y()); ++y)
        for (long z = cellOf(box.min().z(), origin.z()); z <= cellOf(box.max().z(), origin.z()); ++z)
          grid[key(x, y, z)].push_back(t);
  }
  std::vector<int> seen(static_cast<size_t>(count), -1); // last triangle each was tested against
  for (int a = 0; a < count && found.size() < limit; ++a)
  {
    const Eigen::AlignedBox3f& box = boxes[static_cast<size_t>(a)];
    const auto ta = triangles.col(a);
    Eigen::Vector3d pa[3];
    for (int c = 0; c < 3; ++c)
    {
      pa[c] = positions.col(ta[c]).cast<double>();
    }
    for (long x = cellOf(box.min().x(), origin.x()); x <= cellOf(box.max().x(), origin.x()); ++x)
      for (long y = cellOf(box.min().y(), origin.y()); y <= cellOf(box.max().y(), origin.y()); ++y)
        for (long z = cellOf(box.min().z(), origin.z()); z <= cellOf(box.max().z(), origin.z()); ++z)
        {
          const auto cellTriangles = grid.find(key(x, y, z));
          if (cellTriangles == grid.end())
          {
            continue;
          }
          for (const int b : cellTriangles->second)
          {
            if (b <= a || seen[static_cast<size_t>(b)] == a || !box.intersects(boxes[static_cast<size_t>(b)]))
            {
              continue;
            }
            seen[static_cast<size_t>(b)] = a;
            const auto tb = triangles.col(b);
            bool shared = false;
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) shared = shared || ta[i] == tb[j];
            if (shared)
            {
              continue;
            }
            Eigen::Vector3d pb[3];
            for (int c = 0; c < 3; ++c)
            {
              pb[c] = positions.col(tb[c]).cast<double>();
            }
            if (trianglesCross(pa, pb) && found.size() < limit)
            {
              found.emplace_back(a, b);
            }
          }
        }
  }
  return found;
}

namespace
{

size_t countNonManifoldEdges(const Eigen::Matrix3Xi& triangles)
{
  std::vector<uint64_t> edges;
  edges.reserve(3 * static_cast<size_t>(triangles.cols()));
  for (Eigen::Index t = 0; t < triangles.cols(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto a = static_cast<uint32_t>(triangles(k, t));
      const auto b = static_cast<uint32_t>(triangles((k + 1) % 3, t));
      edges.push_back(static_cast<uint64_t>(std::min(a, b)) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  size_t count = 0;
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    count += j - i > 2 ? 1 : 0;
    i = j;
  }
  return count;
}

// The triangles around `v` joined into fans by the edges (v, w) they share: more than one fan is
// a vertex where surfaces touch at a point.
bool isNonManifoldVertex(const TriangleMesh& mesh, int v, std::vector<std::pair<int, int>>& around,
                         std::vector<int>& parent)
{
  const auto& offsets = mesh.vertexTriangleOffsets();
  const auto& list = mesh.vertexTriangles();
  const int begin = offsets[static_cast<size_t>(v)];
  const int count = offsets[static_cast<size_t>(v) + 1] - begin;
  if (count < 2)
  {
    return false;
  }
  around.clear();
  parent.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    parent[static_cast<size_t>(i)] = i;
    const int t = list[static_cast<size_t>(begin + i)];
    for (int k = 0; k < 3; ++k)
    {
      const int w = mesh.triangles()(k, t);
      if (w != v)
      {
        around.emplace_back(w, i);
      }
    }
  }
  std::sort(around.begin(), around.end());
  const auto root = [&](int i) {
    while (parent[static_cast<size_t>(i)] != i)
    {
      i = parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    }
    return i;
  };
  int fans = count;
  for (size_t i = 1; i < around.size(); ++i)
  {
    if (around[i].first == around[i - 1].first)
    {
      const int a = root(around[i].second);
      const int b = root(around[i - 1].second);
      if (a != b)
      {
        parent[static_cast<size_t>(a)] = b;
        --fans;
      }
    }
  }
  return fans > 1;
}

} // namespace

ManifoldReport manifoldReport(const TriangleMesh& mesh)
{
  ManifoldReport report;
  report.nonManifoldEdges = countNonManifoldEdges(mesh.triangles());
  std::vector<std::pair<int, int>> around;
  std::vector<int> parent;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    report.nonManifoldVertices += isNonManifoldVertex(mesh, v, around, parent) ? 1 : 0;
  }
  return report;
}

std::optional<std::string> nonManifoldWarning(const TriangleMesh& mesh, const std::string& name)
{
  const ManifoldReport report = manifoldReport(mesh);
  if (report.manifold())
  {
    return std::nullopt;
  }
  return name + ": the mesh is not manifold (" + countOf(report.nonManifoldEdges, "edge") +
         " shared by three or more faces, " + countOf(report.nonManifoldVertices, "vertex", "vertices") +
         " where faces meet at the vertex only): every face is kept as written";
}

} // namespace mien::model
