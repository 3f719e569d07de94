#include "model/animation/Clip.h"

#include <algorithm>
#include <limits>

namespace mien::model
{

double Clip::startTime() const
{
  bool any = false;
  double t = 0;
  for (const auto& [primitive, curve] : curves)
  {
    if (!curve.empty())
    {
      t = any ? std::min(t, curve.startTime()) : curve.startTime();
      any = true;
    }
  }
  return t;
}

double Clip::endTime() const
{
  bool any = false;
  double t = 0;
  for (const auto& [primitive, curve] : curves)
  {
    if (!curve.empty())
    {
      t = any ? std::max(t, curve.endTime()) : curve.endTime();
      any = true;
    }
  }
  return t;
}

PrimitiveValues Clip::evaluate(double time, const PrimitiveSet& primitives, PrimitiveValues base,
                               std::vector<std::string>* unknown) const
{
  base.resize(static_cast<size_t>(primitives.size()), 0.0f);
  for (const auto& [primitive, curve] : curves)
  {
    if (const auto index = primitives.find(primitive))
    {
      if (!curve.empty())
      {
        // A finite double beyond float's range does not convert (undefined behaviour); a
        // curve can reach one by extrapolating far enough, so it saturates instead.
        constexpr double largest = std::numeric_limits<float>::max();
        base[static_cast<size_t>(*index)] = static_cast<float>(std::clamp(curve.evaluate(time), -largest, largest));
      }
    }
    else if (unknown != nullptr)
    {
      unknown->push_back(primitive);
    }
  }
  return base;
}

} // namespace mien::model
