#pragma once
// `mien info --check`: where a face's skin passes through itself, at rest and in each library
// expression. A mesh from elsewhere often intersects in the file itself (ICT-FaceKit's lash cards
// pass through its lids, its eye shells through the skin); those pairs are the file's own, said
// once and by the parts they join, and each pose is judged by the pairs it adds.

#include "model/document/Document.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

// Intersecting triangle pairs between two parts (the same name twice: within one part).
struct PartPairCount
{
  std::string first;
  std::string second;
  size_t pairs = 0;
};

struct PoseIntersections
{
  std::string pose;                       // "rest" or the expression's name
  std::vector<std::pair<int, int>> pairs; // new in this pose (at rest: all), at most the limit
  bool truncated = false;                 // the search stopped at the limit
  std::vector<PartPairCount> byParts;     // the pairs by the parts they join, most first
  size_t inHiddenParts = 0;               // of `pairs`, those with a triangle of a hidden part
  // Where the first few pairs are in the pose (each pair's first triangle's centre), so a report
  // can point at them without posing the face again.
  std::vector<Eigen::Vector3f> firstCentres;
  // Of the pairs between drawn parts, the file's own interpenetration moved by the pose: those with
  // a triangle that already crosses another at rest, and those between two connected pieces of the
  // mesh that already pass through each other at rest (ICT's gums through its mouth socket, its
  // upper teeth through the lower). A pose shifts such pieces against each other, and the pairs of
  // triangles that cross change, though no piece passes through one it was clear of. A piece
  // through itself is never the file's unless one of the two triangles crossed at rest. None at
  // rest, where every pair is the file's.
  size_t inFileCrossings = 0;
  std::vector<PartPairCount> freshByParts; // the pairs that are neither hidden nor the file's, by parts
  // The pairs between parts that are drawn (a hidden part's, such as a lash card's, are not seen).
  size_t drawn() const { return pairs.size() - inHiddenParts; }
  // The pairs between drawn parts whose triangles were both clear at rest: crossings the pose made.
  size_t fresh() const { return drawn() - inFileCrossings; }
};

struct IntersectionCheck
{
  PoseIntersections rest;
  std::vector<PoseIntersections> expressions; // in the library's order; pairs not at rest only
};

// The name of the part each triangle is in ("skin" for a face without parts, "" for triangles
// no part holds).
std::vector<std::string> trianglePartNames(const Face& face);

// `limit` bounds the pairs searched for in each pose (at rest and posed).
IntersectionCheck checkIntersections(const Document& doc, size_t limit = 200000);

} // namespace mien::model
