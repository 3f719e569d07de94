#pragma once
// The poses of a synthetic dataset: item i of a dataset seeded S is a function of (S, i) alone,
// so any process can make any item, and a dataset split over K shards (item i in shard i mod K)
// is the same, item for item, as one made in a single run.

#include "model/animation/Expression.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mien::model
{

enum class DatasetSampler
{
  // The workstation's random mode (RandomExpressionGenerator): one or two library expressions
  // mixed with random weights, a little asymmetry, an occasional blink, a small gaze and turn.
  libraryMix,
  // Every primitive on its own: each is moved with probability 1/3, uniformly within its usual
  // range (the rest stay at their defaults). Wider coverage of the space, and stranger faces.
  random,
};

std::optional<DatasetSampler> datasetSamplerFromName(std::string_view name);
std::string datasetSamplerName(DatasetSampler sampler);

// The seed of item `index`: a 64-bit mix (SplitMix64) of the dataset's seed and the index.
std::uint64_t datasetItemSeed(std::uint64_t seed, std::uint64_t index);

// The primitive values of item `index`.
PrimitiveValues datasetItemValues(DatasetSampler sampler, std::uint64_t seed, std::uint64_t index,
                                  const ExpressionLibrary& library, const PrimitiveSet& primitives);

} // namespace mien::model
