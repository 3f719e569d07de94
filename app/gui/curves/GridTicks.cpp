#include "gui/curves/GridTicks.h"

#include <algorithm>
#include <cmath>

namespace mien::gui
{

double niceStep(double minStep)
{
  const double magnitude = std::pow(10.0, std::floor(std::log10(minStep)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
  {
    if (m * magnitude >= minStep * (1 - 1e-9))
    {
      return m * magnitude;
    }
  }
  return 10 * magnitude;
}

std::vector<double> ticksBetween(double from, double to, double step)
{
  std::vector<double> ticks;
  if (!(step > 0) || !(to >= from))
  {
    return ticks;
  }
  const double first = std::ceil(from / step - 1e-9);
  const double last = std::floor(to / step + 1e-9);
  // A guard against absurd ranges: a view never needs more lines than pixels.
  if (last - first > 10000)
  {
    return ticks;
  }
  for (double i = first; i <= last; ++i)
  {
    const double v = i * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v); // no "-0"
  }
  return ticks;
}

QString tickLabel(double value, double step)
{
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
  return QString::number(value, 'f', decimals);
}

} // namespace mien::gui
