#include "model/rig/Rig.h"

#include "model/base/Smoothstep.h"

#include <algorithm>

namespace mien::model
{

float headTurnWeight(const std::optional<NeckFade>& fade, const Eigen::Vector3f& rest)
{
  if (!fade)
  {
    return 1.0f;
  }
  return smoothstep(fade->bottom, fade->top, rest.y());
}

int Rig::findMuscle(const std::string& name) const
{
  for (size_t i = 0; i < muscles.size(); ++i)
  {
    if (muscles[i].name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

const Eigen::Vector3f& Rig::pivot(Pivot which) const
{
  switch (which)
  {
    case Pivot::JawHinge: return jaw.pivot;
    case Pivot::JawAxis: return jaw.axis;
    case Pivot::LeftEyelid: return leftEyelid.pivot;
    case Pivot::RightEyelid: return rightEyelid.pivot;
    case Pivot::LeftEyeCentre: return leftEyeCentre;
    case Pivot::RightEyeCentre: return rightEyeCentre;
    case Pivot::Neck: break;
  }
  return neckPivot;
}

Eigen::Vector3f& Rig::pivot(Pivot which)
{
  return const_cast<Eigen::Vector3f&>(static_cast<const Rig&>(*this).pivot(which));
}

const char* pivotName(Pivot pivot)
{
  switch (pivot)
  {
    case Pivot::JawHinge: return "jaw hinge";
    case Pivot::JawAxis: return "jaw axis";
    case Pivot::LeftEyelid: return "left eyelid pivot";
    case Pivot::RightEyelid: return "right eyelid pivot";
    case Pivot::LeftEyeCentre: return "left eye centre";
    case Pivot::RightEyeCentre: return "right eye centre";
    case Pivot::Neck: break;
  }
  return "neck pivot";
}

Pivot mirroredPivot(Pivot pivot)
{
  switch (pivot)
  {
    case Pivot::LeftEyelid: return Pivot::RightEyelid;
    case Pivot::RightEyelid: return Pivot::LeftEyelid;
    case Pivot::LeftEyeCentre: return Pivot::RightEyeCentre;
    case Pivot::RightEyeCentre: return Pivot::LeftEyeCentre;
    default: return pivot;
  }
}

std::optional<std::string> wrinkleFault(const Rig& rig, int vertexCount)
{
  std::vector<char> listed(static_cast<size_t>(std::max(0, vertexCount)), 0);
  for (const Wrinkle& w : rig.wrinkles)
  {
    const std::string which = "wrinkle \"" + w.name + "\"";
    if (rig.findMuscle(w.muscle) < 0)
    {
      return which + ": the rig has no muscle \"" + w.muscle + "\"";
    }
    if (w.depths.size() != w.vertices.size())
    {
      return which + ": " + std::to_string(w.depths.size()) + " depths for " + std::to_string(w.vertices.size()) +
             " vertices";
    }
    std::fill(listed.begin(), listed.end(), 0);
    for (const int v : w.vertices)
    {
      if (v < 0 || v >= vertexCount)
      {
        return which + " lists vertex " + std::to_string(v) + ", the mesh has " + std::to_string(vertexCount);
      }
      if (listed[static_cast<size_t>(v)] != 0)
      {
        return which + " lists vertex " + std::to_string(v) + " twice";
      }
      listed[static_cast<size_t>(v)] = 1;
    }
  }
  return std::nullopt;
}

} // namespace mien::model
