#include "model/animation/RandomExpression.h"

#include <algorithm>

namespace mien::model
{

RandomExpressionGenerator::RandomExpressionGenerator(std::uint64_t seed)
  : rng_(seed)
{
}

void RandomExpressionGenerator::reseed(std::uint64_t seed)
{
  rng_.seed(seed);
  count_ = 0;
}

Expression RandomExpressionGenerator::next(const ExpressionLibrary& library, const PrimitiveSet& primitives)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<const Expression*> ingredients;
  for (const Expression& e : library.expressions())
  {
    const bool acts = std::any_of(e.values.begin(), e.values.end(), [&](const auto& kv) {
      const auto i = primitives.find(kv.first);
      return i && kv.second != primitives[*i].defaultValue;
    });
    if (acts)
    {
      ingredients.push_back(&e);
    }
  }
  PrimitiveValues values = primitives.defaults();
  const auto set = [&](int i, float v) {
    const PrimitiveInfo& info = primitives[i];
    values[static_cast<size_t>(i)] =
      std::clamp(v, std::min(info.usualMin, info.usualMax), std::max(info.usualMin, info.usualMax));
  };
  if (!ingredients.empty())
  {
    std::uniform_int_distribution<size_t> pick(0, ingredients.size() - 1);
    const int parts = ingredients.size() > 1 && unit(rng_) < 0.4f ? 2 : 1;
    std::vector<std::pair<const Expression*, float>> mix;
    for (int p = 0; p < parts; ++p)
    {
      mix.emplace_back(ingredients[pick(rng_)], parts == 1 ? 0.55f + 0.5f * unit(rng_) : 0.35f + 0.4f * unit(rng_));
    }
    const PrimitiveValues mixed = toValues(blend({}, mix), primitives);
    for (int i = 0; i < primitives.size(); ++i)
    {
      set(i, mixed[static_cast<size_t>(i)]);
    }
    // Faces are never exactly symmetric: active muscles vary a little, each side on its own.
    for (int i = 0; i < primitives.layout().muscleCount(); ++i)
    {
      if (values[static_cast<size_t>(i)] != 0.0f)
      {
        set(i, values[static_cast<size_t>(i)] * (0.85f + 0.3f * unit(rng_)));
      }
    }
  }
  else
  {
    // No library to draw on: two or three symmetric muscle pairs at moderate contraction.
    const int muscles = primitives.layout().muscleCount();
    if (muscles > 0)
    {
      std::uniform_int_distribution<int> pick(0, muscles - 1);
      for (int n = 0; n < 2 + static_cast<int>(unit(rng_) * 2); ++n)
      {
        const int i = pick(rng_);
        const PrimitiveInfo& info = primitives[i];
        const float v = info.usualMin + (0.2f + 0.5f * unit(rng_)) * (info.usualMax - info.usualMin);
        set(i, v);
        if (const auto mirror = primitives.find(info.mirror))
        {
          set(*mirror, v * (0.85f + 0.3f * unit(rng_)));
        }
      }
    }
  }
  // Gaze and head: small, shared by both eyes so the eyes never diverge.
  const auto small = [&](float range) { return (unit(rng_) * 2.0f - 1.0f) * range; };
  const float gazeX = small(10.0f);
  const float gazeY = small(15.0f);
  for (const auto& [name, v] : {std::pair{primnames::leftEyeX, gazeX}, std::pair{primnames::rightEyeX, gazeX},
                                std::pair{primnames::leftEyeY, gazeY}, std::pair{primnames::rightEyeY, gazeY},
                                std::pair{primnames::headX, small(6.0f)}, std::pair{primnames::headY, small(10.0f)}})
  {
    if (const auto i = primitives.find(name))
    {
      set(*i, values[static_cast<size_t>(*i)] + v);
    }
  }
  ++count_;
  return fromValues("Random " + std::to_string(count_), values, primitives);
}

} // namespace mien::model
