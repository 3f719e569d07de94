#include "model/rig/Primitive.h"

#include "model/base/Strings.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace mien::model
{
namespace
{

// A muscle's group from its name: a guess that only affects how sliders are grouped.
std::string groupForMuscle(const std::string& name)
{
  const std::string lower = toLower(name);
  if (containsAny(lower, {"frontalis", "corrugator", "corigator", "brow", "procerus", "supercilii"}))
  {
    return "brow";
  }
  if (containsAny(lower, {"zygomatic", "nasi"}))
  {
    return "cheeks";
  }
  if (containsAny(lower, {"oculi"}))
  {
    return "eyes";
  }
  return "mouth";
}

struct FixedPrimitive
{
  const char* name;
  PrimitiveKind kind;
  const char* group;
  float usualMin;
  float usualMax;
  const char* mirror;
  float mirrorSign;
};

// Rotations about x (pitch) keep their sign under a left/right mirror; about y (yaw) they flip.
constexpr std::array<FixedPrimitive, 9> fixedPrimitives{{
  {primnames::jaw, PrimitiveKind::Jaw, "jaw", 0, 30, primnames::jaw, 1},
  // Below 0 the upper lid rises above its rest (FACS AU5, the library's Fear and Surprise).
  {primnames::leftEyelid, PrimitiveKind::LeftEyelid, "eyelids", -15, 60, primnames::rightEyelid, 1},
  {primnames::rightEyelid, PrimitiveKind::RightEyelid, "eyelids", -15, 60, primnames::leftEyelid, 1},
  {primnames::leftEyeX, PrimitiveKind::LeftEyeX, "gaze", -30, 30, primnames::rightEyeX, 1},
  {primnames::leftEyeY, PrimitiveKind::LeftEyeY, "gaze", -30, 30, primnames::rightEyeY, -1},
  {primnames::rightEyeX, PrimitiveKind::RightEyeX, "gaze", -30, 30, primnames::leftEyeX, 1},
  {primnames::rightEyeY, PrimitiveKind::RightEyeY, "gaze", -30, 30, primnames::leftEyeY, -1},
  {primnames::headX, PrimitiveKind::HeadX, "head", -30, 30, primnames::headX, 1},
  {primnames::headY, PrimitiveKind::HeadY, "head", -45, 45, primnames::headY, -1},
}};

// The table and the enum are one order: PrimitiveLayout::of counts on it.
constexpr bool tableFollowsEnum()
{
  for (size_t i = 0; i < fixedPrimitives.size(); ++i)
  {
    if (static_cast<size_t>(fixedPrimitives[i].kind) != i + 1)
    {
      return false;
    }
  }
  return fixedPrimitives.size() == static_cast<size_t>(PrimitiveLayout::fixedCount);
}
static_assert(tableFollowsEnum(), "fixedPrimitives must list the fixed kinds in PrimitiveKind's order");

} // namespace

PrimitiveSet::PrimitiveSet(const Rig& rig)
{
  layout_ = PrimitiveLayout(rig);
  infos_.reserve(rig.muscles.size() + fixedPrimitives.size());
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const Muscle& m = rig.muscles[i];
    PrimitiveInfo info;
    info.name = m.name;
    info.kind = PrimitiveKind::Muscle;
    info.muscle = static_cast<int>(i);
    info.unit = "contraction";
    info.group = groupForMuscle(m.name);
    info.usualMin = 0;
    // A sphincter at 1 draws the skin near its centre onto the centre, a sheet at 1 the skin in its
    // full pull onto the attachment edge; beyond, they carry it through (docs/muscles.md).
    info.usualMax = m.kind == MuscleKind::Linear ? 2.0f : 1.0f;
    // A muscle whose partner is missing mirrors onto itself rather than onto nothing.
    info.mirror = (!m.mirror.empty() && rig.findMuscle(m.mirror) >= 0) ? m.mirror : m.name;
    infos_.push_back(std::move(info));
  }
  for (const FixedPrimitive& f : fixedPrimitives)
  {
    PrimitiveInfo info;
    info.name = f.name;
    info.kind = f.kind;
    info.unit = "degrees";
    info.group = f.group;
    info.usualMin = f.usualMin;
    info.usualMax = f.usualMax;
    info.mirror = f.mirror;
    info.mirrorSign = f.mirrorSign;
    infos_.push_back(std::move(info));
  }
}

std::optional<int> PrimitiveSet::find(const std::string& name) const
{
  for (size_t i = 0; i < infos_.size(); ++i)
  {
    if (infos_[i].name == name)
    {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

PrimitiveValues PrimitiveSet::defaults() const
{
  PrimitiveValues values;
  values.reserve(infos_.size());
  for (const PrimitiveInfo& info : infos_)
  {
    values.push_back(info.defaultValue);
  }
  return values;
}

bool PrimitiveSet::isReservedName(const std::string& name)
{
  return std::any_of(fixedPrimitives.begin(), fixedPrimitives.end(),
                     [&](const FixedPrimitive& f) { return name == f.name; });
}

} // namespace mien::model
