#pragma once
// The dynamic level: a clip holds one keyframe curve per animated primitive (by name).
// Evaluating it at time t gives a pose.

#include "model/animation/Curve.h"
#include "model/rig/Primitive.h"

#include <map>
#include <string>
#include <vector>

namespace mien::model
{

struct Clip
{
  std::string name;
  double fps = 30.0;                   // the frame rate keys snap to and playback uses
  std::map<std::string, Curve> curves; // primitive name -> curve

  double startTime() const; // earliest key over all curves (0 when there are none)
  double endTime() const;   // latest key over all curves (0 when there are none)

  // `base` overridden by every curve whose primitive the set knows. Curves of unknown
  // primitives are appended to `unknown` when given.
  PrimitiveValues evaluate(double time, const PrimitiveSet& primitives, PrimitiveValues base,
                           std::vector<std::string>* unknown = nullptr) const;

  bool operator==(const Clip&) const = default;
};

} // namespace mien::model
