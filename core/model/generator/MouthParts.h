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
};

// "teeth", "gums", "tongue" and "mouth" for this head; about `triangles` is the skin's budget
// (the teeth are rounder on a finer head).
std::vector<PartGeometry> mouthParts(const HeadBuilder& h, int triangles);

// Makes the parts' vertices (those after `skinVertices`) what the parts say: their colours in
// `face.skinColours`, their jaw weights in the jaw's tag (and in no other tag), and the mesh's
// parts: "skin" (the first `skinTriangles` triangles), then one per part, which the muscles do
// not move.
void finishMouthParts(const std::vector<PartGeometry>& parts, int skinVertices, int skinTriangles, Face& face);

} // namespace mien::model::detail
