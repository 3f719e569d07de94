#pragma once
// A muscle's per-vertex step, whatever its kind: the kernel of its kind, built once per muscle
// and pose. The reference loop and the fast evaluator both run these, so they agree exactly.

#include "model/rig/LinearMuscle.h"
#include "model/rig/SheetMuscle.h"
#include "model/rig/SphincterMuscle.h"

#include <variant>

namespace mien::model
{

using AnyMuscleKernel = std::variant<MuscleKernel, SphincterKernel, SheetKernel>;

inline AnyMuscleKernel muscleKernel(const Muscle& m, float contraction)
{
  switch (m.kind)
  {
    case MuscleKind::Sphincter: return SphincterKernel(m, contraction);
    case MuscleKind::Sheet: return SheetKernel(m, contraction);
    case MuscleKind::Linear: break;
  }
  return MuscleKernel(m, contraction);
}

// Whether the kernel can move anything: a zero contraction (or a shape refused by shapeFault,
// whose kernel has k = 0) moves nothing.
inline bool movesAnything(const AnyMuscleKernel& kernel)
{
  return std::visit([](const auto& k) { return k.k != 0.0f; }, kernel);
}

// Moves one vertex as the kernel says; false when it is out of reach.
inline bool displace(const AnyMuscleKernel& kernel, float* p)
{
  return std::visit([p](const auto& k) { return k.displace(p); }, kernel);
}

} // namespace mien::model
