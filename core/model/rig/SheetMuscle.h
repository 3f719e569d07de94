#pragma once
// The sheet's per-vertex step (a derived formula: no published one was found; docs/muscles.md
// derives it from Waters' linear muscle with its tail moved to infinity). With o the middle of
// the attachment edge, (f, a, n) the frame (f along the fibres, a = n × f across them, n the
// normal), L the length, W the width, D the depth and k the contraction times the scale, a vertex
// p with
//   s = (p - o)·f,  t = (p - o)·a,  w = (p - o)·n
// moves, when 0 < s < L, |t| < W/2 and |w| < D, to
//   p' = p - k · G(s; Sa, L) · G(|t|; Sc, W/2) · cos(π/2 · |w| / D) · s · f
// where G(x; S, E) is 1 up to S and cos(π/2 · (x - S)/(E - S)) from S to E (Waters' radial
// fall-off), Sa and Sc the fall-off starts along and across. Along the fibres, towards the
// attachment edge, by a share of its distance from it: the fibres shorten evenly.

#include "model/base/Trig.h"
#include "model/rig/Muscle.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace mien::model
{

struct SheetKernel
{
  Eigen::Vector3f origin;
  Eigen::Vector3f f, a, n; // along the fibres, across them, the normal
  float length, halfWidth, depth;
  float alongStart, acrossStart;
  float k;                // contraction * scale; 0 for a shape shapeFault() refuses (moves nothing)
  Eigen::Vector3f middle; // the rectangle's centre, o + f L/2: the bounding sphere's
  float reachSquared;

  SheetKernel(const Muscle& m, float contraction);

  // Waters' radial fall-off: 1 up to start, a quarter cosine from start to end.
  static float falloff(float x, float start, float end)
  {
    return (x < start || end <= start) ? 1.0f : cosine(std::numbers::pi_v<float> / 2.0f * (x - start) / (end - start));
  }

  // Moves the vertex at p = {x, y, z}, or returns false when it is outside the sheet's box. The
  // one formula the reference loop and the evaluator call.
  bool displace(float* p) const
  {
    const float bx = p[0] - origin.x();
    const float by = p[1] - origin.y();
    const float bz = p[2] - origin.z();
    const float s = f.x() * bx + f.y() * by + f.z() * bz;
    if (!(s > 0.0f && s < length))
    {
      return false;
    }
    const float t = std::fabs(a.x() * bx + a.y() * by + a.z() * bz);
    const float w = std::fabs(n.x() * bx + n.y() * by + n.z() * bz);
    if (!(t < halfWidth && w < depth))
    {
      return false;
    }
    const float pull = k * falloff(s, alongStart, length) * falloff(t, acrossStart, halfWidth) *
                       cosine(std::numbers::pi_v<float> / 2.0f * w / depth) * s;
    p[0] -= pull * f.x();
    p[1] -= pull * f.y();
    p[2] -= pull * f.z();
    return true;
  }

  // False only when no point of the box can be moved: the box lies outside the sphere that holds
  // the sheet's box.
  bool mayReach(const Eigen::AlignedBox3f& box) const
  {
    return k != 0.0f && box.squaredExteriorDistance(middle) <= reachSquared;
  }
};

} // namespace mien::model
