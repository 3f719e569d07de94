#include "model/rig/SheetMuscle.h"

#include <cmath>

namespace mien::model
{

SheetKernel::SheetKernel(const Muscle& m, float contraction)
  : origin(m.sheet.origin)
  , f(Eigen::Vector3f::UnitY())
  , a(Eigen::Vector3f::UnitX())
  , n(Eigen::Vector3f::UnitZ())
  , length(0.0f) // with k = 0 below: a refused shape reaches nothing
  , halfWidth(0.0f)
  , depth(0.0f)
  , alongStart(0.0f)
  , acrossStart(0.0f)
  , k(0.0f)
  , middle(m.sheet.origin)
  , reachSquared(0.0f)
{
  const std::optional<MuscleFrame> frame = muscleFrame(m.sheet.fibre, m.sheet.normal);
  if (shapeFault(m) || !frame || m.kind != MuscleKind::Sheet)
  {
    return;
  }
  f = frame->u;
  a = frame->v; // n × f
  n = frame->n;
  length = m.sheet.length;
  halfWidth = 0.5f * m.sheet.width;
  depth = m.sheet.depth;
  alongStart = m.sheet.falloffAlong;
  acrossStart = m.sheet.falloffAcross;
  k = contraction * m.scale;
  middle = (origin.cast<double>() + f.cast<double>() * (0.5 * length)).cast<float>();
  const double l = 0.5 * length;
  const double h = halfWidth;
  const double d = depth;
  // Slack for rounding: relative to the radius, and to the coordinates' size (where middle is).
  const double radius = std::sqrt(l * l + h * h + d * d) * 1.001 + 1e-5 * middle.cwiseAbs().maxCoeff();
  reachSquared = static_cast<float>(radius * radius);
}

} // namespace mien::model
