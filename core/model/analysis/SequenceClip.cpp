#include "model/analysis/SequenceClip.h"

#include <cmath>
#include <stdexcept>

namespace mien::model
{
namespace
{

// Marks in `keep` the samples of [first, last] a polyline through the kept ones needs, so that
// no sample is further than `tolerance` from it (Douglas–Peucker; first and last are kept).
void simplify(const std::vector<double>& v, size_t first, size_t last, double tolerance, std::vector<bool>& keep)
{
  if (last <= first + 1)
  {
    return;
  }
  double worst = -1;
  size_t at = first;
  for (size_t i = first + 1; i < last; ++i)
  {
    const double t = static_cast<double>(i - first) / static_cast<double>(last - first);
    const double line = v[first] + t * (v[last] - v[first]);
    const double off = std::fabs(v[i] - line);
    if (off > worst)
    {
      worst = off;
      at = i;
    }
  }
  if (worst > tolerance)
  {
    keep[at] = true;
    simplify(v, first, at, tolerance, keep);
    simplify(v, at, last, tolerance, keep);
  }
}

} // namespace

Clip clipFromFrames(std::string name, const std::vector<PrimitiveValues>& frames, const PrimitiveSet& primitives,
                    double fps, double tolerance)
{
  if (!(fps > 0) || !std::isfinite(fps))
  {
    throw std::invalid_argument("the frame rate must be a number > 0");
  }
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
  {
    throw std::invalid_argument("the key tolerance must be a number >= 0");
  }
  if (frames.empty())
  {
    throw std::invalid_argument("a clip needs at least one frame");
  }
  Clip clip;
  clip.name = std::move(name);
  clip.fps = fps;
  for (int p = 0; p < primitives.size(); ++p)
  {
    const PrimitiveInfo& info = primitives[p];
    // A primitive that never leaves its default by more than the tolerance gets no curve: the
    // fit's last digits on primitives the take does not use are not animation.
    const double range = info.usualMax > info.usualMin ? static_cast<double>(info.usualMax) - info.usualMin : 1.0;
    const double still = std::max(tolerance * range, 1e-5);
    std::vector<double> values;
    bool moves = false;
    for (const PrimitiveValues& frame : frames)
    {
      if (frame.size() != static_cast<size_t>(primitives.size()))
      {
        throw std::invalid_argument("a frame has " + std::to_string(frame.size()) + " values; the rig has " +
                                    std::to_string(primitives.size()) + " primitives");
      }
      values.push_back(frame[static_cast<size_t>(p)]);
      moves = moves || std::fabs(frame[static_cast<size_t>(p)] - info.defaultValue) > still;
    }
    if (!moves)
    {
      continue;
    }
    std::vector<bool> keep(values.size(), tolerance == 0.0);
    keep.front() = true;
    keep.back() = true;
    simplify(values, 0, values.size() - 1, tolerance * range, keep);
    Curve& curve = clip.curves[info.name];
    for (size_t f = 0; f < values.size(); ++f)
    {
      if (keep[f])
      {
        Key key;
        key.time = static_cast<double>(f) / fps;
        key.value = values[f];
        key.interpolation = Interpolation::Linear;
        curve.insertKey(key);
      }
    }
  }
  return clip;
}

} // namespace mien::model
