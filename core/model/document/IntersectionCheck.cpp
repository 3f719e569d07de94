#include "model/document/IntersectionCheck.h"

#include "model/mesh/MeshChecks.h"
#include "model/mesh/MeshGraph.h"
#include "model/pose/PoseEvaluator.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

namespace mien::model
{

std::vector<std::string> trianglePartNames(const Face& face)
{
  std::vector<std::string> names(static_cast<size_t>(face.mesh.triangleCount()), face.parts.empty() ? "skin" : "");
  for (const MeshPart& part : face.parts)
  {
    for (const int t : part.triangles)
    {
      if (t >= 0 && t < face.mesh.triangleCount())
      {
        names[static_cast<size_t>(t)] = part.name;
      }
    }
  }
  return names;
}

namespace
{

std::vector<PartPairCount> countByParts(const std::vector<std::pair<int, int>>& pairs,
                                        const std::vector<std::string>& partOf)
{
  std::map<std::pair<std::string, std::string>, size_t> counts;
  for (const auto& [a, b] : pairs)
  {
    std::string x = partOf[static_cast<size_t>(a)], y = partOf[static_cast<size_t>(b)];
    if (y < x)
    {
      std::swap(x, y);
    }
    ++counts[{x, y}];
  }
  std::vector<PartPairCount> result;
  for (const auto& [names, n] : counts)
  {
    result.push_back({names.first, names.second, n});
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const PartPairCount& l, const PartPairCount& r) { return l.pairs > r.pairs; });
  return result;
}

Eigen::Vector3f triangleCentre(const TriangleMesh& mesh, const Eigen::Matrix3Xf& positions, int t)
{
  const auto tri = mesh.triangles().col(t);
  return (positions.col(tri[0]) + positions.col(tri[1]) + positions.col(tri[2])) / 3.0f;
}

// The centres of the first `count` pairs' first triangles in `positions`.
std::vector<Eigen::Vector3f> firstCentres(const std::vector<std::pair<int, int>>& pairs, const TriangleMesh& mesh,
                                          const Eigen::Matrix3Xf& positions, size_t count = 3)
{
  std::vector<Eigen::Vector3f> centres;
  for (size_t i = 0; i < pairs.size() && i < count; ++i)
  {
    centres.push_back(triangleCentre(mesh, positions, pairs[i].first));
  }
  return centres;
}

size_t countHidden(const std::vector<std::pair<int, int>>& pairs, const std::vector<char>& hidden)
{
  return static_cast<size_t>(std::count_if(pairs.begin(), pairs.end(), [&](const std::pair<int, int>& p) {
    return hidden[static_cast<size_t>(p.first)] || hidden[static_cast<size_t>(p.second)];
  }));
}

// Each triangle's connected piece of the mesh (its triangles joined where they share a vertex):
// ICT's gums, each of its teeth, its face with the mouth socket.
std::vector<int> trianglePieces(const TriangleMesh& mesh)
{
  std::vector<int> all(static_cast<size_t>(mesh.triangleCount()));
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> pieceOfVertex(static_cast<size_t>(mesh.vertexCount()), -1);
  const std::vector<std::vector<int>> pieces = connectedPieces(mesh, all);
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    for (const int v : pieces[p])
    {
      pieceOfVertex[static_cast<size_t>(v)] = static_cast<int>(p);
    }
  }
  std::vector<int> pieceOf(all.size());
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    pieceOf[static_cast<size_t>(t)] = pieceOfVertex[static_cast<size_t>(mesh.triangles()(0, t))];
  }
  return pieceOf;
}

} // namespace

IntersectionCheck checkIntersections(const Document& doc, size_t limit)
{
  const TriangleMesh& mesh = doc.face.mesh;
  const std::vector<std::string> partOf = trianglePartNames(doc.face);
  std::vector<char> hidden(static_cast<size_t>(mesh.triangleCount()), 0);
  for (const MeshPart& part : doc.face.parts)
  {
    for (const int t : part.triangles)
    {
      if (part.hidden && t >= 0 && t < mesh.triangleCount())
      {
        hidden[static_cast<size_t>(t)] = 1;
      }
    }
  }
  IntersectionCheck check;
  check.rest.pose = "rest";
  check.rest.pairs = selfIntersections(mesh.restPositions(), mesh.triangles(), limit);
  check.rest.truncated = check.rest.pairs.size() >= limit;
  check.rest.byParts = countByParts(check.rest.pairs, partOf);
  check.rest.inHiddenParts = countHidden(check.rest.pairs, hidden);
  check.rest.firstCentres = firstCentres(check.rest.pairs, mesh, mesh.restPositions());
  const std::set<std::pair<int, int>> atRest(check.rest.pairs.begin(), check.rest.pairs.end());
  std::vector<char> crossesAtRest(static_cast<size_t>(mesh.triangleCount()), 0);
  const std::vector<int> pieceOf = trianglePieces(mesh);
  const auto piecePair = [&](int a, int b) {
    return std::minmax(pieceOf[static_cast<size_t>(a)], pieceOf[static_cast<size_t>(b)]);
  };
  const Eigen::Matrix3Xf& rest = mesh.restPositions();
  // Where two different pieces pass through each other at rest: the centres of their crossing
  // triangles, by the pair of pieces.
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3f>> piecesCrossingAtRest;
  for (const auto& [a, b] : check.rest.pairs) // between drawn parts: a lid through a hidden tear film does not count
  {
    if (!hidden[static_cast<size_t>(a)] && !hidden[static_cast<size_t>(b)])
    {
      crossesAtRest[static_cast<size_t>(a)] = crossesAtRest[static_cast<size_t>(b)] = 1;
      if (pieceOf[static_cast<size_t>(a)] != pieceOf[static_cast<size_t>(b)])
      {
        auto& centres = piecesCrossingAtRest[piecePair(a, b)];
        centres.push_back(triangleCentre(mesh, rest, a));
        centres.push_back(triangleCentre(mesh, rest, b));
      }
    }
  }

  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator evaluator(doc.face);
  PosedFace posed;
  for (const Expression& e : doc.library.expressions())
  {
    evaluator.evaluate(toValues(e, set), posed);
    PoseIntersections pose;
    pose.pose = e.name;
    const auto found = selfIntersections(posed.positions, mesh.triangles(), limit);
    pose.truncated = found.size() >= limit;
    std::copy_if(found.begin(), found.end(), std::back_inserter(pose.pairs),
                 [&](const std::pair<int, int>& p) { return !atRest.count(p); });
    pose.byParts = countByParts(pose.pairs, partOf);
    pose.inHiddenParts = countHidden(pose.pairs, hidden);
    // The fresh pairs first, so that the centres point at what the pose made.
    std::vector<std::pair<int, int>> fresh, others;
    // Two pieces that pass through each other at rest, crossing again no farther from where they
    // did than the pose moved them there (the triangles' corners' travel and their size): that
    // crossing moved, not a new one. Farther (lips through teeth that cross the mouth's lining
    // at the back) it is the pose's.
    const auto nearARestCrossing = [&](int a, int b) {
      if (pieceOf[static_cast<size_t>(a)] == pieceOf[static_cast<size_t>(b)])
      {
        return false;
      }
      const auto crossing = piecesCrossingAtRest.find(piecePair(a, b));
      if (crossing == piecesCrossingAtRest.end())
      {
        return false;
      }
      float reach = 0.0f;
      for (const int t : {a, b})
      {
        const auto c = mesh.triangles().col(t);
        for (int k = 0; k < 3; ++k)
        {
          reach = std::max({reach, (posed.positions.col(c[k]) - rest.col(c[k])).norm(),
                            (rest.col(c[k]) - rest.col(c[(k + 1) % 3])).norm()});
        }
      }
      const float reach2 = 4.0f * reach * reach; // the travel and the size of both triangles
      const Eigen::Vector3f ca = triangleCentre(mesh, rest, a), cb = triangleCentre(mesh, rest, b);
      return std::any_of(crossing->second.begin(), crossing->second.end(), [&](const Eigen::Vector3f& c) {
        return (c - ca).squaredNorm() <= reach2 || (c - cb).squaredNorm() <= reach2;
      });
    };
    for (const auto& p : pose.pairs)
    {
      const auto x = static_cast<size_t>(p.first), y = static_cast<size_t>(p.second);
      const bool file =
        !hidden[x] && !hidden[y] && (crossesAtRest[x] || crossesAtRest[y] || nearARestCrossing(p.first, p.second));
      pose.inFileCrossings += file ? 1 : 0;
      (hidden[x] || hidden[y] || file ? others : fresh).push_back(p);
    }
    pose.freshByParts = countByParts(fresh, partOf);
    pose.pairs = std::move(fresh);
    pose.pairs.insert(pose.pairs.end(), others.begin(), others.end());
    pose.firstCentres = firstCentres(pose.pairs, mesh, posed.positions);
    check.expressions.push_back(std::move(pose));
  }
  return check;
}

} // namespace mien::model
