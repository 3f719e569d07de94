// The source's mouth carried into a target that has none (see MouthInterior.h).
#include "model/transfer/MouthInterior.h"

#include "model/base/Strings.h"
#include "model/transfer/RigTransfer.h"

#include <algorithm>
#include <map>
#include <utility>

namespace mien::model
{
bool hasMouthInterior(const Face& face)
{
  return std::any_of(face.parts.begin(), face.parts.end(),
                     [](const MeshPart& part) { return isMouthPartName(part.name); });
}

std::vector<std::string> carryMouthInterior(const Face& source, const SpaceWarp& warp, Face& out)
{
  std::vector<const MeshPart*> carried;
  for (const MeshPart& part : source.parts)
  {
    if (isMouthPartName(part.name) && !part.triangles.empty())
    {
      carried.push_back(&part);
    }
  }
  if (carried.empty() || hasMouthInterior(out))
  {
    return {};
  }
  const int oldVertices = out.mesh.vertexCount();
  const int oldTriangles = out.mesh.triangleCount();
  if (out.parts.empty())
  {
    MeshPart skin{"skin", {}, std::nullopt};
    skin.triangles.resize(static_cast<size_t>(oldTriangles));
    for (int t = 0; t < oldTriangles; ++t)
    {
      skin.triangles[static_cast<size_t>(t)] = t;
    }
    out.parts.push_back(std::move(skin));
  }
  // Each carried part's vertices, numbered after the target's in the order first met.
  std::map<int, int> newIndex;
  std::vector<int> sourceVertex;
  std::vector<int> corners;
  for (const MeshPart* part : carried)
  {
    for (int t : part->triangles)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int v = source.mesh.triangles()(c, t);
        const auto [it, added] = newIndex.try_emplace(v, oldVertices + static_cast<int>(sourceVertex.size()));
        if (added)
        {
          sourceVertex.push_back(v);
        }
        corners.push_back(it->second);
      }
    }
  }
  const int added = static_cast<int>(sourceVertex.size());
  Eigen::Matrix3Xf positions(3, oldVertices + added);
  positions.leftCols(oldVertices) = out.mesh.restPositions();
  for (int i = 0; i < added; ++i)
  {
    positions.col(oldVertices + i) = warp(source.mesh.restPositions().col(sourceVertex[static_cast<size_t>(i)]));
  }
  Eigen::Matrix3Xi triangles(3, oldTriangles + static_cast<Eigen::Index>(corners.size() / 3));
  triangles.leftCols(oldTriangles) = out.mesh.triangles();
  for (size_t i = 0; i < corners.size(); ++i)
  {
    triangles(static_cast<Eigen::Index>(i % 3), oldTriangles + static_cast<Eigen::Index>(i / 3)) = corners[i];
  }
  out.mesh = TriangleMesh(std::move(positions), std::move(triangles));

  // The parts, in the source's order, their triangles after the target's.
  int triangle = oldTriangles;
  for (const MeshPart* part : carried)
  {
    MeshPart copy{part->name, {}, part->colour, false};
    for (size_t t = 0; t < part->triangles.size(); ++t)
    {
      copy.triangles.push_back(triangle++);
    }
    out.parts.push_back(std::move(copy));
  }
  // The per-vertex arrays grow with the mesh: the source's colours where the target has colours
  // of its own (else the parts' colours show), no texture (UV 0) and no morph target moves them.
  if (out.skinColours.cols() == oldVertices)
  {
    out.skinColours.conservativeResize(3, oldVertices + added);
    for (int i = 0; i < added; ++i)
    {
      const int v = sourceVertex[static_cast<size_t>(i)];
      out.skinColours.col(oldVertices + i) = source.skinColours.cols() > v
                                               ? Eigen::Vector3f(source.skinColours.col(v))
                                               : carried.front()->colour.value_or(Eigen::Vector3f(0.5f, 0.2f, 0.2f));
    }
  }
  if (out.uvs.cols() == oldVertices)
  {
    out.uvs.conservativeResize(2, oldVertices + added);
    out.uvs.rightCols(added).setZero();
  }
  for (MorphTarget& morph : out.morphTargets)
  {
    morph.deltas.conservativeResize(3, oldVertices + added);
    morph.deltas.rightCols(added).setZero();
  }
  // The jaw's tag takes what it takes on the source.
  const Tag* sourceJaw = source.tags.find(source.rig.jaw.tag);
  Tag* jaw = out.tags.find(out.rig.jaw.tag);
  int onJaw = 0;
  if (sourceJaw != nullptr && jaw != nullptr)
  {
    std::vector<std::pair<int, float>> entries; // after the target's own, ascending
    for (size_t i = 0; i < sourceJaw->vertices.size(); ++i)
    {
      if (const auto it = newIndex.find(sourceJaw->vertices[i]); it != newIndex.end())
      {
        entries.emplace_back(it->second, sourceJaw->weights[i]);
      }
    }
    std::sort(entries.begin(), entries.end());
    for (const auto& [vertex, weight] : entries)
    {
      jaw->vertices.push_back(vertex);
      jaw->weights.push_back(weight);
    }
    onJaw = static_cast<int>(entries.size());
  }
  std::string names;
  for (const MeshPart* part : carried)
  {
    names += (names.empty() ? "" : ", ") + part->name;
  }
  return {"mouth: the target has no mouth parts; the source's (" + names + ", " + std::to_string(added) +
          " vertices, " + std::to_string(onJaw) + " on the jaw) carried in behind its lips"};
}

} // namespace mien::model
