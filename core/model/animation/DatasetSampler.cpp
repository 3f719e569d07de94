#include "model/animation/DatasetSampler.h"

#include "model/animation/RandomExpression.h"

#include <algorithm>
#include <random>

namespace mien::model
{
namespace
{

std::uint64_t splitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

PrimitiveValues independentValues(std::uint64_t itemSeed, const PrimitiveSet& primitives)
{
  std::mt19937_64 rng(itemSeed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  PrimitiveValues values = primitives.defaults();
  for (int i = 0; i < primitives.size(); ++i)
  {
    // Both draws every time, so that item i's values do not depend on how many moved before.
    const float move = unit(rng);
    const float where = unit(rng);
    if (move < 1.0f / 3.0f)
    {
      const PrimitiveInfo& info = primitives[i];
      values[static_cast<size_t>(i)] = info.usualMin + where * (info.usualMax - info.usualMin);
    }
  }
  return values;
}

} // namespace

std::optional<DatasetSampler> datasetSamplerFromName(std::string_view name)
{
  if (name == "library-mix")
  {
    return DatasetSampler::libraryMix;
  }
  if (name == "random")
  {
    return DatasetSampler::random;
  }
  return std::nullopt;
}

std::string datasetSamplerName(DatasetSampler sampler)
{
  return sampler == DatasetSampler::libraryMix ? "library-mix" : "random";
}

std::uint64_t datasetItemSeed(std::uint64_t seed, std::uint64_t index)
{
  return splitMix64(seed ^ splitMix64(index));
}

PrimitiveValues datasetItemValues(DatasetSampler sampler, std::uint64_t seed, std::uint64_t index,
                                  const ExpressionLibrary& library, const PrimitiveSet& primitives)
{
  const std::uint64_t itemSeed = datasetItemSeed(seed, index);
  if (sampler == DatasetSampler::random)
  {
    return independentValues(itemSeed, primitives);
  }
  RandomExpressionGenerator generator(itemSeed);
  return toValues(generator.next(library, primitives), primitives);
}

} // namespace mien::model
