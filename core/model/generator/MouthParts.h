#pragma once
// Internal to the head generator (a detail, not model API): what is inside the mouth. Teeth on
// two dental arches behind the lips (the upper fixed to the skull, the lower on the jaw), the gums
// over their roots, a tongue on the floor of the mouth (on the jaw) and the mouth's lining, a
// bowl open towards the lips, dark and darker towards the throat. Each is a part of the skin mesh
// (after the skin's own triangles) that the muscles do not move (MeshPart::muscles): only the
// jaw's tag and the head do.

#include "model/generator/HeadShape.h"
#include "model/rig/Face.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace mien::model::detail
{

struct PartGeometry
{
  std::string name;
  Eigen::Vector3f colour;               // the part's colour (MeshPart::colour)
  std::vector<Eigen::Vector3f> points;  // mm at size 1
  std::vector<Eigen::Vector3f> colours; // per vertex: the colour, shaded towards the back
  std::vector<float> jaw;               // per vertex: its weight in the jaw's tag
  std::vector<int> triangles;           // corners, three by three, into `points`
  bool muscles = false;                 // whether the muscles move it (MeshPart::muscles)
  std::vector<float> lid = {};          // per vertex (or empty): its weight in its side's eyelid tag
};

// The triangles of an open sheet whose (rows + 1) x (columns + 1) points were added from `first`
// on, row by row: two per cell, wound one way or (`flip`) the other.
inline void addSheetTriangles(PartGeometry& g, int first, int rows, int columns, bool flip)
{
  const auto at = [&](int i, int j) { return first + i * (columns + 1) + j; };
  for (int i = 0; i < rows; ++i)
  {
    for (int j = 0; j < columns; ++j)
    {
      if (!flip)
      {
        g.triangles.insert(g.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        g.triangles.insert(g.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
      else
      {
        g.triangles.insert(g.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        g.triangles.insert(g.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      }
    }
  }
}

// A closed surface from a grid of rings (rings x around) between two poles: `position(v, u)` with
// v in (0, 1) from the first pole to the second and u in [0, 1) around. Wound so that the normals
// point out of it (`inward`: into it).
template <typename Position>
void addClosed(PartGeometry& g, int rings, int around, Position position, bool inward = false)
{
  const int first = static_cast<int>(g.points.size());
  g.points.push_back(position(0.0f, 0.0f));
  for (int r = 1; r < rings; ++r)
  {
    for (int a = 0; a < around; ++a)
    {
      g.points.push_back(position(static_cast<float>(r) / static_cast<float>(rings),
                                  static_cast<float>(a) / static_cast<float>(around)));
    }
  }
  g.points.push_back(position(1.0f, 0.0f));
  const int last = static_cast<int>(g.points.size()) - 1;
  const auto ring = [&](int r, int a) { return first + 1 + (r - 1) * around + (a % around); };
  const size_t firstCorner = g.triangles.size();
  for (int a = 0; a < around; ++a)
  {
    g.triangles.insert(g.triangles.end(), {first, ring(1, a + 1), ring(1, a)});
    g.triangles.insert(g.triangles.end(), {last, ring(rings - 1, a), ring(rings - 1, a + 1)});
    for (int r = 1; r + 1 < rings; ++r)
    {
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r, a + 1), ring(r + 1, a + 1)});
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r + 1, a + 1), ring(r + 1, a)});
    }
  }
  // Which way the parametrisation turned: the signed volume says.
  double volume = 0;
  for (size_t c = firstCorner; c < g.triangles.size(); c += 3)
  {
    const Eigen::Vector3d p0 = g.points[static_cast<size_t>(g.triangles[c])].cast<double>();
    const Eigen::Vector3d p1 = g.points[static_cast<size_t>(g.triangles[c + 1])].cast<double>();
    const Eigen::Vector3d p2 = g.points[static_cast<size_t>(g.triangles[c + 2])].cast<double>();
    volume += p0.dot(p1.cross(p2));
  }
  if ((volume < 0) != inward)
  {
    for (size_t c = firstCorner; c < g.triangles.size(); c += 3)
    {
      std::swap(g.triangles[c + 1], g.triangles[c + 2]);
    }
  }
}

// "teeth", "gums", "tongue" and "mouth" for this head; about `triangles` is the skin's budget
// (the teeth are rounder on a finer head).
std::vector<PartGeometry> mouthParts(const HeadBuilder& h, int triangles);

// Makes the parts' vertices (those after `skinVertices`) what the parts say: their colours in
// `face.skinColours`, their jaw weights in the jaw's tag (and in no other tag), and the mesh's
// parts: "skin" (the first `skinTriangles` triangles), then one per part, which the muscles do
// not move.
void finishMouthParts(const std::vector<PartGeometry>& parts, int skinVertices, int skinTriangles, Face& face);

} // namespace mien::model::detail
