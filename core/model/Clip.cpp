#include "Clip.h"

#include <algorithm>

namespace mien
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
        base[static_cast<size_t>(*index)] = static_cast<float>(curve.evaluate(time));
      }
    }
    else if (unknown != nullptr)
    {
      unknown->push_back(primitive);
    }
  }
  return base;
}

} // namespace mien
