#pragma once
// The sphincter's per-vertex step (Parke & Waters' elliptical sphincter; docs/muscles.md has the
// formula and its symbols). With c the centre, (u, v, n) the ellipse's frame, lx and ly its
// semi-axes, D the depth and k the contraction times the scale, a vertex p with
//   x = (p - c)·u,  y = (p - c)·v,  w = (p - c)·n,  r = √((x/lx)² + (y/ly)²)
// moves, when r < 1 and |w| < D, to
//   p' = p - k · F(r) · cos(π/2 · |w| / D) · (x u + y v)
// with F(r) = 1 - r (the book's profile) or cos(π/2 · r): towards the centre's axis, in the
// plane; its distance from the plane (w) is kept.

#include "model/base/Trig.h"
#include "model/rig/Muscle.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace mien::model
{

struct SphincterKernel
{
  Eigen::Vector3f centre;
  Eigen::Vector3f u, v, n; // the frame: u along lx, v along ly, n the normal
  float lx, ly, depth;
  bool cosineProfile;
  float k;            // contraction * scale; 0 for a shape shapeFault() refuses (moves nothing)
  float reachSquared; // the bounding sphere about the centre, with a little slack

  SphincterKernel(const Muscle& m, float contraction);

  // Moves the vertex at p = {x, y, z}, or returns false when it is out of reach (or at the centre,
  // where there is nothing to squeeze). The one formula the reference loop and the evaluator call.
  bool displace(float* p) const
  {
    const float bx = p[0] - centre.x();
    const float by = p[1] - centre.y();
    const float bz = p[2] - centre.z();
    const float w = n.x() * bx + n.y() * by + n.z() * bz;
    const float aw = std::fabs(w);
    if (!(aw < depth))
    {
      return false;
    }
    const float x = u.x() * bx + u.y() * by + u.z() * bz;
    const float y = v.x() * bx + v.y() * by + v.z() * bz;
    const float xr = x / lx;
    const float yr = y / ly;
    const float r2 = xr * xr + yr * yr;
    if (!(r2 < 1.0f) || r2 == 0.0f)
    {
      return false;
    }
    const float r = std::sqrt(r2);
    const float halfPi = std::numbers::pi_v<float> / 2.0f;
    const float profile = cosineProfile ? cosine(halfPi * r) : 1.0f - r;
    const float f = k * profile * cosine(halfPi * aw / depth);
    p[0] -= f * (x * u.x() + y * v.x());
    p[1] -= f * (x * u.y() + y * v.y());
    p[2] -= f * (x * u.z() + y * v.z());
    return true;
  }

  // False only when no point of the box can be moved: the box lies outside the sphere about the
  // centre that holds the ellipse's slab.
  bool mayReach(const Eigen::AlignedBox3f& box) const
  {
    return k != 0.0f && box.squaredExteriorDistance(centre) <= reachSquared;
  }
};

} // namespace mien::model
