#include "model/mesh/MeshGraph.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace mien::model
{

std::vector<std::vector<int>> vertexNeighbours(const TriangleMesh& mesh)
{
  std::vector<std::vector<int>> result(static_cast<size_t>(mesh.vertexCount()));
  const Eigen::Matrix3Xi& t = mesh.triangles();
  for (Eigen::Index i = 0; i < t.cols(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      result[static_cast<size_t>(t(k, i))].push_back(t((k + 1) % 3, i));
      result[static_cast<size_t>(t(k, i))].push_back(t((k + 2) % 3, i));
    }
  }
  for (auto& list : result)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return result;
}

std::vector<std::vector<int>> connectedPieces(const TriangleMesh& mesh, const std::vector<int>& triangles)
{
  // Union-find over the vertices, with path halving.
  std::vector<int> parent(static_cast<size_t>(mesh.vertexCount()));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v) {
    while (parent[static_cast<size_t>(v)] != v)
    {
      parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
      v = parent[static_cast<size_t>(v)];
    }
    return v;
  };
  std::vector<char> on(static_cast<size_t>(mesh.vertexCount()), 0);
  for (const int t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      on[static_cast<size_t>(mesh.triangles()(k, t))] = 1;
    }
    for (int k = 1; k < 3; ++k)
    {
      parent[static_cast<size_t>(root(mesh.triangles()(k, t)))] = root(mesh.triangles()(0, t));
    }
  }
  std::unordered_map<int, std::vector<int>> byRoot;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (on[static_cast<size_t>(v)])
    {
      byRoot[root(v)].push_back(v);
    }
  }
  std::vector<std::vector<int>> result;
  result.reserve(byRoot.size());
  for (auto& [r, list] : byRoot)
  {
    result.push_back(std::move(list));
  }
  std::sort(result.begin(), result.end());
  return result;
}

std::vector<float> edgeDistances(const TriangleMesh& mesh, const std::vector<std::vector<int>>& neighbours,
                                 const std::vector<int>& sources, const std::vector<char>& allowed, float limit)
{
  const float infinity = std::numeric_limits<float>::infinity();
  std::vector<float> distance(static_cast<size_t>(mesh.vertexCount()), infinity);
  const auto open = [&](int v) { return allowed.empty() || allowed[static_cast<size_t>(v)] != 0; };
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const int s : sources)
  {
    if (s >= 0 && s < mesh.vertexCount() && open(s))
    {
      distance[static_cast<size_t>(s)] = 0.0f;
      queue.emplace(0.0f, s);
    }
  }
  const Eigen::Matrix3Xf& x = mesh.restPositions();
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<size_t>(v)])
    {
      continue; // a stale entry: v was reached by a shorter path since
    }
    for (const int u : neighbours[static_cast<size_t>(v)])
    {
      const float through = d + (x.col(u) - x.col(v)).norm();
      if (open(u) && through < distance[static_cast<size_t>(u)] && through < limit)
      {
        distance[static_cast<size_t>(u)] = through;
        queue.emplace(through, u);
      }
    }
  }
  return distance;
}

std::vector<std::vector<int>> coincidentVertices(const Eigen::Matrix3Xf& positions)
{
  std::map<std::array<float, 3>, std::vector<int>> at;
  for (Eigen::Index v = 0; v < positions.cols(); ++v)
  {
    at[{positions(0, v), positions(1, v), positions(2, v)}].push_back(static_cast<int>(v));
  }
  std::vector<std::vector<int>> groups;
  for (auto& [place, vertices] : at)
  {
    if (vertices.size() > 1)
    {
      groups.push_back(std::move(vertices));
    }
  }
  return groups;
}

} // namespace mien::model
