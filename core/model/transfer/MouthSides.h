#pragma once
// Which lip a vertex of the skin belongs to, for reading a tag's weights across from one face to
// another. Near the mouth a closest-point search cannot tell the lips apart: where the lips of a
// closed mouth meet in front of the opening (ICT-FaceKit's head), a lower-lip vertex near the
// corner lies closer to the other face's upper lip than to its lower lip, and the jaw then tears
// the lower lip into a V. Over the surface the mouth opening is a hole that paths must go round,
// so the lower lip is nearer the lower lip's middle than the upper lip's all the way to the
// corners.

#include "model/mesh/Landmarks.h"
#include "model/mesh/TriangleMesh.h"

#include <vector>

namespace mien::model
{

enum class MouthSide : signed char
{
  Neither, // further from the mouth than the reach, or not on the outer skin
  Upper,
  Lower,
};

// Each vertex's distance along the edges of the outer skin (`outerVertex` marks its vertices) from
// the "upper_lip_inner" and "lower_lip_inner" landmarks (their vertices, or the outer vertices
// nearest their points), reached within `upperReach` and `lowerReach` times the mouth's width
// (left_mouth_corner to right_mouth_corner) and infinite beyond; with the two vertices. Empty
// distances and vertices -1 when a landmark is missing.
struct LipDistances
{
  std::vector<float> fromUpper, fromLower;
  int upperVertex = -1, lowerVertex = -1;
};
LipDistances lipDistances(const TriangleMesh& mesh, const std::vector<char>& outerVertex,
                          const std::vector<std::vector<int>>& neighbours, const Landmarks& landmarks, float upperReach,
                          float lowerReach);

// Each vertex's side, by its distance along the edges of the outer skin (`outerVertex` marks its
// vertices) from the "upper_lip_inner" and "lower_lip_inner" landmarks, within `reach` times the
// mouth's width (left_mouth_corner to right_mouth_corner). All Neither when a landmark is missing.
std::vector<MouthSide> mouthSides(const TriangleMesh& mesh, const std::vector<char>& outerVertex,
                                  const std::vector<std::vector<int>>& neighbours, const Landmarks& landmarks,
                                  float reach = 0.6f);

} // namespace mien::model
