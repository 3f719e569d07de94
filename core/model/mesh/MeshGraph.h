#pragma once
// The skin as a graph of its edges: each vertex's neighbours, the connected pieces of a set of
// triangles, and distances over the surface along the edges (a hole such as the mouth is a gap
// the paths go round, which a straight-line distance cannot see).

#include "model/mesh/TriangleMesh.h"

#include <vector>

namespace mien::model
{

// Each vertex's neighbours along the triangles' edges, ascending and without repeats.
std::vector<std::vector<int>> vertexNeighbours(const TriangleMesh& mesh);

// The connected pieces of some of the mesh's triangles (joined where they share a vertex), each as
// its vertices in ascending order; the pieces ordered by their lists.
std::vector<std::vector<int>> connectedPieces(const TriangleMesh& mesh, const std::vector<int>& triangles);

// Groups of two or more vertices at exactly one place (the default head's lips meet along such
// pairs: a seam the triangles do not join), each ascending, the groups in order of place.
std::vector<std::vector<int>> coincidentVertices(const Eigen::Matrix3Xf& positions);

// The length of the shortest path along the edges from the nearest of `sources` to each vertex,
// through the vertices `allowed` marks (every vertex when it is empty); +infinity where no such
// path is shorter than `limit`. `neighbours` is vertexNeighbours(mesh).
std::vector<float> edgeDistances(const TriangleMesh& mesh, const std::vector<std::vector<int>>& neighbours,
                                 const std::vector<int>& sources, const std::vector<char>& allowed = {},
                                 float limit = 3.4e38f);

} // namespace mien::model
