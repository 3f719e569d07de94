#include "model/rig/SphincterMuscle.h"

#include <algorithm>
#include <cmath>

namespace mien::model
{

SphincterKernel::SphincterKernel(const Muscle& m, float contraction)
  : centre(m.sphincter.centre)
  , u(Eigen::Vector3f::UnitX())
  , v(Eigen::Vector3f::UnitY())
  , n(Eigen::Vector3f::UnitZ())
  , lx(1.0f)
  , ly(1.0f)
  , depth(0.0f) // with k = 0 below: a refused shape reaches nothing
  , cosineProfile(m.sphincter.profile == SphincterProfile::Cosine)
  , k(0.0f)
  , reachSquared(0.0f)
{
  const std::optional<MuscleFrame> frame = muscleFrame(m.sphincter.axis, m.sphincter.normal);
  if (shapeFault(m) || !frame || m.kind != MuscleKind::Sphincter)
  {
    return;
  }
  u = frame->u;
  v = frame->v;
  n = frame->n;
  lx = m.sphincter.semiAxisX;
  ly = m.sphincter.semiAxisY;
  depth = m.sphincter.depth;
  k = contraction * m.scale;
  const double inPlane = std::max(lx, ly);
  // Slack for rounding: relative to the radius, and to the coordinates' size (where the centre is).
  const double radius =
    std::sqrt(inPlane * inPlane + static_cast<double>(depth) * depth) * 1.001 + 1e-5 * centre.cwiseAbs().maxCoeff();
  reachSquared = static_cast<float>(radius * radius);
}

} // namespace mien::model
