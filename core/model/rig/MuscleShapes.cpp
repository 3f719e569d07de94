#include "model/rig/MuscleShapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace mien::model
{
namespace
{

// A drag may not shrink an extent below this share of what it was: the shape stays one the
// kernels accept and the handle stays where it can be grabbed again.
constexpr float smallestShare = 1e-3f;

bool usable(float extent, float was)
{
  return std::isfinite(extent) && extent > smallestShare * was && extent > 0.0f;
}

std::optional<MuscleFrame> frameOf(const Muscle& m)
{
  if (shapeFault(m))
  {
    return std::nullopt;
  }
  return m.kind == MuscleKind::Sphincter ? muscleFrame(m.sphincter.axis, m.sphincter.normal)
                                         : muscleFrame(m.sheet.fibre, m.sheet.normal);
}

Eigen::Vector3f inPlane(const Eigen::Vector3f& d, const Eigen::Vector3f& n)
{
  return d - d.dot(n) * n;
}

void moveSphincterHandle(SphincterShape& s, const MuscleFrame& frame, MuscleHandle handle, const Eigen::Vector3f& p)
{
  const Eigen::Vector3f d = p - s.centre;
  if (handle == MuscleHandle::AxisX)
  {
    // The axis turns to the handle (in the plane) and lx becomes its distance: v turns with u.
    const Eigen::Vector3f along = inPlane(d, frame.n);
    const float lx = along.norm();
    if (usable(lx, s.semiAxisX))
    {
      s.axis = along / lx;
      s.semiAxisX = lx;
    }
  }
  else if (handle == MuscleHandle::AxisY)
  {
    const float ly = std::fabs(d.dot(frame.v));
    if (usable(ly, s.semiAxisY))
    {
      s.semiAxisY = ly;
    }
  }
}

void setSheetLength(SheetShape& s, float length)
{
  if (usable(length, s.length))
  {
    s.falloffAlong = std::min(s.falloffAlong * (length / s.length), length);
    s.length = length;
  }
}

void setSheetWidth(SheetShape& s, float width)
{
  if (usable(width, s.width))
  {
    s.falloffAcross = std::min(s.falloffAcross * (width / s.width), 0.5f * width);
    s.width = width;
  }
}

void moveSheetHandle(SheetShape& s, const MuscleFrame& frame, MuscleHandle handle, const Eigen::Vector3f& p)
{
  const Eigen::Vector3f d = p - s.origin;
  switch (handle)
  {
    case MuscleHandle::FibreEnd: {
      // The fibres turn to the handle (in the plane) and the length becomes its distance.
      const Eigen::Vector3f along = inPlane(d, frame.n);
      const float length = along.norm();
      if (usable(length, s.length))
      {
        s.fibre = along / length;
        setSheetLength(s, length);
      }
      break;
    }
    case MuscleHandle::NearCornerMinus:
    case MuscleHandle::NearCornerPlus: setSheetWidth(s, 2.0f * std::fabs(d.dot(frame.v))); break;
    case MuscleHandle::FarCornerMinus:
    case MuscleHandle::FarCornerPlus:
      setSheetWidth(s, 2.0f * std::fabs(d.dot(frame.v)));
      setSheetLength(s, d.dot(frame.u));
      break;
    default: break;
  }
}

std::vector<Eigen::Vector3f> ellipse(const Eigen::Vector3f& centre, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
                                     float lx, float ly, int segments)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i)
  {
    const double angle = 2.0 * std::numbers::pi * (i % segments) / segments;
    points.push_back(centre + static_cast<float>(lx * std::cos(angle)) * u +
                     static_cast<float>(ly * std::sin(angle)) * v);
  }
  return points;
}

MuscleOutline sphincterOutline(const SphincterShape& s, const MuscleFrame& frame, int segments)
{
  MuscleOutline outline;
  outline.rims.push_back(ellipse(s.centre, frame.u, frame.v, s.semiAxisX, s.semiAxisY, segments));
  // Eight spokes from the rim a quarter of the way in: the skin is pulled towards the centre.
  for (int i = 0; i < 8; ++i)
  {
    const double angle = 2.0 * std::numbers::pi * i / 8.0;
    const Eigen::Vector3f rim = s.centre + static_cast<float>(s.semiAxisX * std::cos(angle)) * frame.u +
                                static_cast<float>(s.semiAxisY * std::sin(angle)) * frame.v;
    outline.fibres.push_back({rim, s.centre + 0.75f * (rim - s.centre)});
  }
  for (const float w : {-s.depth, s.depth})
  {
    outline.falloffs.push_back(ellipse(s.centre + w * frame.n, frame.u, frame.v, s.semiAxisX, s.semiAxisY, segments));
  }
  return outline;
}

MuscleOutline sheetOutline(const SheetShape& s, const MuscleFrame& frame, int fibres)
{
  const Eigen::Vector3f& f = frame.u;
  const Eigen::Vector3f& a = frame.v;
  const float half = 0.5f * s.width;
  const Eigen::Vector3f far = s.length * f;
  MuscleOutline outline;
  outline.rims.push_back({s.origin - half * a, s.origin + half * a, s.origin + half * a + far,
                          s.origin - half * a + far, s.origin - half * a});
  for (int i = 0; i < fibres; ++i)
  {
    const float t = -half + s.width * (static_cast<float>(i) + 0.5f) / static_cast<float>(fibres);
    outline.fibres.push_back({s.origin + t * a, s.origin + t * a + far});
  }
  if (s.falloffAlong > 0.0f && s.falloffAlong < s.length)
  {
    const Eigen::Vector3f at = s.origin + s.falloffAlong * f;
    outline.falloffs.push_back({at - half * a, at + half * a});
  }
  if (s.falloffAcross > 0.0f && s.falloffAcross < half)
  {
    for (const float t : {-s.falloffAcross, s.falloffAcross})
    {
      outline.falloffs.push_back({s.origin + t * a, s.origin + t * a + far});
    }
  }
  return outline;
}

} // namespace

const char* muscleHandleName(MuscleHandle handle)
{
  switch (handle)
  {
    case MuscleHandle::Head: return "head";
    case MuscleHandle::Tail: return "tail";
    case MuscleHandle::Centre: return "centre";
    case MuscleHandle::AxisX: return "axis x";
    case MuscleHandle::AxisY: return "axis y";
    case MuscleHandle::Origin: return "origin";
    case MuscleHandle::FibreEnd: return "fibre end";
    case MuscleHandle::NearCornerMinus:
    case MuscleHandle::NearCornerPlus: return "near corner";
    case MuscleHandle::FarCornerMinus:
    case MuscleHandle::FarCornerPlus: return "far corner";
  }
  return "handle";
}

std::vector<MuscleHandlePoint> muscleHandles(const Muscle& m)
{
  switch (m.kind)
  {
    case MuscleKind::Linear: return {{MuscleHandle::Head, m.head}, {MuscleHandle::Tail, m.tail}};
    case MuscleKind::Sphincter: {
      const SphincterShape& s = m.sphincter;
      const std::optional<MuscleFrame> frame = frameOf(m);
      if (!frame)
      {
        return {{MuscleHandle::Centre, s.centre}};
      }
      return {{MuscleHandle::Centre, s.centre},
              {MuscleHandle::AxisX, s.centre + s.semiAxisX * frame->u},
              {MuscleHandle::AxisY, s.centre + s.semiAxisY * frame->v}};
    }
    case MuscleKind::Sheet: {
      const SheetShape& s = m.sheet;
      const std::optional<MuscleFrame> frame = frameOf(m);
      if (!frame)
      {
        return {{MuscleHandle::Origin, s.origin}};
      }
      const Eigen::Vector3f across = 0.5f * s.width * frame->v;
      const Eigen::Vector3f far = s.origin + s.length * frame->u;
      return {{MuscleHandle::Origin, s.origin},
              {MuscleHandle::FibreEnd, far},
              {MuscleHandle::NearCornerMinus, s.origin - across},
              {MuscleHandle::NearCornerPlus, s.origin + across},
              {MuscleHandle::FarCornerMinus, far - across},
              {MuscleHandle::FarCornerPlus, far + across}};
    }
  }
  return {};
}

Muscle withHandleMoved(const Muscle& muscle, MuscleHandle handle, const Eigen::Vector3f& position)
{
  Muscle m = muscle;
  if (!position.allFinite())
  {
    return m;
  }
  switch (m.kind)
  {
    case MuscleKind::Linear:
      if (handle == MuscleHandle::Head)
      {
        m.head = position;
      }
      else if (handle == MuscleHandle::Tail)
      {
        m.tail = position;
      }
      break;
    case MuscleKind::Sphincter:
      if (handle == MuscleHandle::Centre)
      {
        m.sphincter.centre = position;
      }
      else if (const std::optional<MuscleFrame> frame = frameOf(m))
      {
        moveSphincterHandle(m.sphincter, *frame, handle, position);
      }
      break;
    case MuscleKind::Sheet:
      if (handle == MuscleHandle::Origin)
      {
        m.sheet.origin = position;
      }
      else if (const std::optional<MuscleFrame> frame = frameOf(m))
      {
        moveSheetHandle(m.sheet, *frame, handle, position);
      }
      break;
  }
  return m;
}

MuscleOutline muscleOutline(const Muscle& m, int segments, int fibres)
{
  segments = std::max(segments, 3);
  fibres = std::max(fibres, 1);
  if (m.kind == MuscleKind::Linear)
  {
    return {{}, {{m.tail, m.head}}, {}};
  }
  const std::optional<MuscleFrame> frame = frameOf(m);
  if (!frame)
  {
    return {};
  }
  return m.kind == MuscleKind::Sphincter ? sphincterOutline(m.sphincter, *frame, segments)
                                         : sheetOutline(m.sheet, *frame, fibres);
}

} // namespace mien::model
