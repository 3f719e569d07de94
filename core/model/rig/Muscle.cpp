#include "model/rig/Muscle.h"

#include <Eigen/Geometry>

#include <cmath>

namespace mien::model
{
namespace
{

bool isZero(const Eigen::Vector3f& v)
{
  return v.cast<double>().squaredNorm() == 0.0;
}

bool positive(float value)
{
  return value > 0.0f && std::isfinite(value);
}

std::optional<MuscleFault> directionsFault(const Eigen::Vector3f& axis, const char* axisField,
                                           const Eigen::Vector3f& normal)
{
  if (isZero(normal))
  {
    return MuscleFault{"normal", "a non-zero direction"};
  }
  if (isZero(axis))
  {
    return MuscleFault{axisField, "a non-zero direction"};
  }
  if (!muscleFrame(axis, normal))
  {
    return MuscleFault{axisField, "a direction not along the normal"};
  }
  return std::nullopt;
}

std::optional<MuscleFault> sphincterFault(const SphincterShape& s)
{
  if (!positive(s.semiAxisX))
  {
    return MuscleFault{"semi_axis_x", "a semi-axis > 0"};
  }
  if (!positive(s.semiAxisY))
  {
    return MuscleFault{"semi_axis_y", "a semi-axis > 0"};
  }
  if (!positive(s.depth))
  {
    return MuscleFault{"depth", "a depth > 0"};
  }
  return directionsFault(s.axis, "axis", s.normal);
}

std::optional<MuscleFault> sheetFault(const SheetShape& s)
{
  if (!positive(s.width))
  {
    return MuscleFault{"width", "a width > 0"};
  }
  if (!positive(s.length))
  {
    return MuscleFault{"length", "a length > 0"};
  }
  if (!positive(s.depth))
  {
    return MuscleFault{"depth", "a depth > 0"};
  }
  if (!(s.falloffAlong >= 0.0f && s.falloffAlong <= s.length))
  {
    return MuscleFault{"falloff_along", "a distance in [0, length]"};
  }
  if (!(s.falloffAcross >= 0.0f && s.falloffAcross <= 0.5f * s.width))
  {
    return MuscleFault{"falloff_across", "a distance in [0, width / 2]"};
  }
  return directionsFault(s.fibre, "fibre", s.normal);
}

Eigen::Vector3f reflected(const Eigen::Vector3f& v)
{
  return {-v.x(), v.y(), v.z()};
}

} // namespace

std::optional<MuscleFault> shapeFault(const Muscle& muscle)
{
  switch (muscle.kind)
  {
    case MuscleKind::Sphincter: return sphincterFault(muscle.sphincter);
    case MuscleKind::Sheet: return sheetFault(muscle.sheet);
    case MuscleKind::Linear: break;
  }
  return std::nullopt;
}

std::optional<MuscleFrame> muscleFrame(const Eigen::Vector3f& axis, const Eigen::Vector3f& normal)
{
  const Eigen::Vector3d a = axis.cast<double>();
  const Eigen::Vector3d n = normal.cast<double>();
  const double aLength = a.norm();
  const double nLength = n.norm();
  if (!(aLength > 0.0 && nLength > 0.0 && std::isfinite(aLength) && std::isfinite(nLength)))
  {
    return std::nullopt;
  }
  const Eigen::Vector3d unitNormal = n / nLength;
  const Eigen::Vector3d inPlane = a / aLength - (a / aLength).dot(unitNormal) * unitNormal;
  const double inPlaneLength = inPlane.norm();
  if (!(inPlaneLength > 1e-6)) // the axis lies along the normal (within a millionth of a radian)
  {
    return std::nullopt;
  }
  const Eigen::Vector3d u = inPlane / inPlaneLength;
  return MuscleFrame{u.cast<float>(), unitNormal.cross(u).cast<float>(), unitNormal.cast<float>()};
}

Muscle reflectedAcrossX(const Muscle& muscle)
{
  // Only the shape of the muscle's kind: the others are not in the project file (they load at
  // their defaults), so reflecting them too would make a mirrored muscle differ from itself
  // saved and loaded (a linear muscle's unused sphincter axis turned to -x).
  Muscle m = muscle;
  switch (muscle.kind)
  {
    case MuscleKind::Linear:
      m.head = reflected(muscle.head);
      m.tail = reflected(muscle.tail);
      break;
    // A reflection turns the frame left-handed: v = n × u then points the other way, which the
    // shapes do not notice (the ellipse and the rectangle are symmetric about their axes).
    case MuscleKind::Sphincter:
      m.sphincter.centre = reflected(muscle.sphincter.centre);
      m.sphincter.axis = reflected(muscle.sphincter.axis);
      m.sphincter.normal = reflected(muscle.sphincter.normal);
      break;
    case MuscleKind::Sheet:
      m.sheet.origin = reflected(muscle.sheet.origin);
      m.sheet.fibre = reflected(muscle.sheet.fibre);
      m.sheet.normal = reflected(muscle.sheet.normal);
      break;
  }
  return m;
}

const char* sideName(Side side)
{
  switch (side)
  {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Centre: break;
  }
  return "centre";
}

const char* muscleKindName(MuscleKind kind)
{
  switch (kind)
  {
    case MuscleKind::Sphincter: return "sphincter";
    case MuscleKind::Sheet: return "sheet";
    case MuscleKind::Linear: break;
  }
  return "linear";
}

const char* sphincterProfileName(SphincterProfile profile)
{
  return profile == SphincterProfile::Cosine ? "cosine" : "linear";
}

} // namespace mien::model
