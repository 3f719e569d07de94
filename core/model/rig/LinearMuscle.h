#pragma once
// Waters' linear muscle (Waters 1987, as in his SimpleFace code): a vector from the bony
// attachment (tail) to the insertion in the skin (head) that pulls the skin inside a cone of
// half-angle `zone` around it towards the tail, fading out radially between the fall-off start
// and end distances.

#include "model/base/Trig.h"
#include "model/rig/Muscle.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace mien::model
{

// The name the linear muscle had before a muscle had a kind. Waters' oracle tests keep it; new
// code says Muscle.
using LinearMuscle = Muscle;

// The linear kind: everything the per-vertex step needs, computed once per muscle and pose.
struct MuscleKernel
{
  Eigen::Vector3f tail;
  Eigen::Vector3f axis; // head - tail
  float axisLength;
  float zoneRadians;
  float cosZone;
  float k; // contraction * scale
  float start;
  float end;
  float reachSquared; // end² with a little slack: a cheap, conservative first test
  // The soft edge (Muscle::edgeSoftness): the angular term a = 1 - cos α / cos Ω runs from
  // 1 - 1 / cos Ω on the axis to 0 at the edge; where it is within `edge` of 0 it becomes
  // a² (a + 2 edge) (-1 / edge²), which is 0 with slope 0 at the edge and meets a with its slope
  // at a = -edge. Off (soft false) the kernel is Waters' bit for bit.
  bool soft;
  float edge;      // edgeSoftness (1 / cos Ω - 1), > 0 where soft
  float edgeTwice; // 2 edge
  float edgeScale; // -1 / edge²
  // The soft end (Muscle::endSoftness): where the radial term r is below `endEase` it becomes
  // r² (2 endEase - r) / endEase², 0 with slope 0 at the fall-off end, meeting r with its value
  // and slope at r = endEase. Off, the kernel is Waters' bit for bit.
  bool endSoft;
  float endEase;
  float endEaseTwice;
  float endEaseScale; // 1 / endEase²
  // The soft tail (Muscle::tailSoftness): closer to the tail than `tailReach` the radial term is
  // multiplied by q² (3 - 2q), q = d / tailReach. Off (tailReach 0), Waters' bit for bit.
  float tailReach;

  MuscleKernel(const Muscle& m, float contraction)
    : tail(m.tail)
    , axis(m.head - m.tail)
    , axisLength(axis.norm())
    , zoneRadians(m.zoneDegrees * std::numbers::pi_v<float> / 180.0f)
    , cosZone(std::cos(zoneRadians))
    , k(contraction * m.scale)
    , start(m.falloffStart)
    , end(m.falloffEnd)
    , reachSquared(m.falloffEnd * m.falloffEnd * 1.0001f)
    , edge(std::clamp(m.edgeSoftness, 0.0f, 1.0f) * (1.0f / cosZone - 1.0f))
    , edgeTwice(2.0f * edge)
    , edgeScale(edge > 0.0f ? -1.0f / (edge * edge) : 0.0f)
    , endEase(std::clamp(m.endSoftness, 0.0f, 1.0f))
    , endEaseTwice(2.0f * endEase)
    , endEaseScale(endEase > 0.0f ? 1.0f / (endEase * endEase) : 0.0f)
    , tailReach(std::clamp(m.tailSoftness, 0.0f, 1.0f) * axisLength)
  {
    soft = edge > 0.0f && std::isfinite(edgeScale);
    endSoft = endEase > 0.0f && std::isfinite(endEaseScale);
  }

  // The angular term 1 - cos α / cos Ω, eased in over the soft edge (the lanes repeat these
  // operations in this order).
  float angularTerm(float cosAlpha) const
  {
    const float a = 1.0f - cosAlpha / cosZone;
    if (soft && a > -edge)
    {
      return a * a * (a + edgeTwice) * edgeScale;
    }
    return a;
  }

  // The radial term r, eased to its end over the soft end (the lanes repeat these operations).
  float radialEnd(float r) const
  {
    if (endSoft && r < endEase)
    {
      return r * r * (endEaseTwice - r) * endEaseScale;
    }
    return r;
  }

  // The radial term eased in from the tail over the soft tail (the lanes repeat these operations).
  float fromTail(float radial, float d) const
  {
    if (d < tailReach)
    {
      const float q = d / tailReach;
      return radial * (q * q * (3.0f - 2.0f * q));
    }
    return radial;
  }

  // Moves the vertex at p = {x, y, z} as Waters' model says, or returns false when p is out of
  // reach. The one formula both the reference loop and the fast evaluator call, so they agree
  // exactly (the fall-off's cosine is model/base/Trig.h's, which the evaluator's lanes repeat).
  bool displace(float* p) const
  {
    const float bx = p[0] - tail.x();
    const float by = p[1] - tail.y();
    const float bz = p[2] - tail.z();
    const float d2 = bx * bx + by * by + bz * bz;
    if (d2 > reachSquared)
    {
      return false;
    }
    const float d = std::sqrt(d2);
    if (d > end || d == 0.0f || axisLength == 0.0f)
    {
      return false;
    }
    const float cosAlpha = (axis.x() * bx + axis.y() * by + axis.z() * bz) / (axisLength * d);
    if (cosAlpha < cosZone)
    {
      return false;
    }
    const float angular = k * angularTerm(cosAlpha);
    const float radial = fromTail(radialEnd((d < start || end <= start)
                                              ? 1.0f
                                              : cosine(std::numbers::pi_v<float> / 2.0f * (d - start) / (end - start))),
                                  d);
    const float f = angular * radial;
    p[0] += f * bx;
    p[1] += f * by;
    p[2] += f * bz;
    return true;
  }

  // False only when no point of the box can be moved: the box lies beyond the fall-off end, or
  // outside the cone of influence (tested on the box's bounding sphere, with a margin so that
  // rounding in displace() can never disagree).
  bool mayReach(const Eigen::AlignedBox3f& box) const
  {
    if (box.squaredExteriorDistance(tail) > reachSquared)
    {
      return false;
    }
    const Eigen::Vector3f toCentre = box.center() - tail;
    const float distance = toCentre.norm();
    const float radius = 0.5f * box.diagonal().norm();
    if (distance <= radius || axisLength == 0.0f)
    {
      return true;
    }
    const float limit = zoneRadians + std::asin(radius / distance) + 1e-3f;
    if (limit >= std::numbers::pi_v<float>)
    {
      return true;
    }
    return axis.dot(toCentre) >= std::cos(limit) * axisLength * distance;
  }
};

} // namespace mien::model
