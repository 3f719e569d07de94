#include "model/animation/MorphAnimation.h"

#include <algorithm>

namespace mien::model
{

Eigen::VectorXf morphWeightsAt(const MorphAnimation& animation, double time)
{
  const auto& t = animation.times;
  if (t.empty() || animation.weights.cols() == 0)
  {
    return Eigen::VectorXf::Zero(animation.weights.rows());
  }
  if (time <= t.front())
  {
    return animation.weights.col(0);
  }
  if (time >= t.back())
  {
    return animation.weights.col(animation.weights.cols() - 1);
  }
  const auto after = std::upper_bound(t.begin(), t.end(), time);
  const Eigen::Index i = std::distance(t.begin(), after);
  const double span = t[static_cast<size_t>(i)] - t[static_cast<size_t>(i - 1)];
  const float u = span > 0 ? static_cast<float>((time - t[static_cast<size_t>(i - 1)]) / span) : 1.0f;
  return (1.0f - u) * animation.weights.col(i - 1) + u * animation.weights.col(i);
}

} // namespace mien::model
