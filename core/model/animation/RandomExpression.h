#pragma once
// The book's random mode: a seeded generator of plausible expressions. Arbitrary values on
// every muscle make grimaces, so a proposal is built the way faces move: one or two of the
// library's expressions mixed with random weights, a little asymmetric variation on the active
// muscles, an occasional blink or jaw drop, and a small random gaze and head turn. Values stay
// inside each primitive's usual range. The same seed gives the same sequence.

#include "model/animation/Expression.h"

#include <cstdint>
#include <random>

namespace mien::model
{

class RandomExpressionGenerator
{
public:
  explicit RandomExpressionGenerator(std::uint64_t seed = 1);

  void reseed(std::uint64_t seed);
  // The next proposal. Library entries whose values are all default (Neutral) are not used as
  // ingredients; with none left, muscles are drawn directly (in symmetric pairs).
  Expression next(const ExpressionLibrary& library, const PrimitiveSet& primitives);

private:
  std::mt19937_64 rng_;
  int count_ = 0;
};

} // namespace mien::model
