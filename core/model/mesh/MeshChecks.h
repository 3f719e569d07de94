#pragma once
// Checks of a mesh: pairs of triangles that pass through each other (used by the default face's
// tests, at rest and in every library expression, and by `mien info --check`), and where its
// triangles meet other than as a surface does (reported for every imported file).

#include "model/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

// Pairs (a < b) of triangles that intersect, triangles sharing a vertex excepted (they touch by
// construction). Two triangles intersect when an edge of one crosses the other; coplanar
// overlaps are not reported. A uniform grid over the triangles' boxes keeps it near-linear.
// Stops after `limit` pairs.
std::vector<std::pair<int, int>> selfIntersections(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                                                   size_t limit = 100);

// Where the triangles do not form a 2-manifold: edges that three or more triangles share, and
// vertices where triangles meet at the vertex only (the triangles around it fall into more than
// one fan joined by edges). Scans and game meshes are often like this; Mien's mesh holds such
// triangles as they are (a half-edge mesh could not), so this only counts them.
struct ManifoldReport
{
  size_t nonManifoldEdges = 0;
  size_t nonManifoldVertices = 0;

  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
};
ManifoldReport manifoldReport(const TriangleMesh& mesh);

// The importers' warning for a mesh that is not manifold ("<name>: ... kept as written"), or none.
std::optional<std::string> nonManifoldWarning(const TriangleMesh& mesh, const std::string& name);

} // namespace mien::model
