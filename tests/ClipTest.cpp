// Clips: curves by primitive name evaluated into a pose.

#include "model/animation/Clip.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <limits>

namespace mien::model
{
namespace
{

TEST(Clip, EvaluatesEachCurveIntoItsPrimitiveOverTheBase)
{
  const Face face = testing::makeSyntheticFace({.targetVertices = 200});
  const PrimitiveSet set(face.rig);
  Clip clip;
  clip.name = "Open";
  Curve jaw;
  jaw.insertKey({0.0, 0.0, Interpolation::Linear, HandleType::Free, 0, 0});
  jaw.insertKey({2.0, 20.0, Interpolation::Linear, HandleType::Free, 0, 0});
  clip.curves["jaw"] = jaw;
  Curve ghost;
  ghost.insertKey({1.0, 1.0, Interpolation::Constant, HandleType::Free, 0, 0});
  clip.curves["Ghost"] = ghost;

  PrimitiveValues base = set.defaults();
  const int smile = *set.find("Left_Zygomatic_Major");
  base[static_cast<size_t>(smile)] = 0.6f;
  std::vector<std::string> unknown;
  const PrimitiveValues values = clip.evaluate(0.5, set, base, &unknown);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("jaw"))], 5.0f);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(smile)], 0.6f); // not animated: the base value
  EXPECT_EQ(unknown, std::vector<std::string>{"Ghost"});
  EXPECT_DOUBLE_EQ(clip.startTime(), 0.0);
  EXPECT_DOUBLE_EQ(clip.endTime(), 2.0);
  // Constant extrapolation (the default) after the last key.
  EXPECT_FLOAT_EQ(clip.evaluate(9.0, set, base)[static_cast<size_t>(*set.find("jaw"))], 20.0f);
}

TEST(Clip, EmptyClipHasZeroRange)
{
  const Clip clip;
  EXPECT_DOUBLE_EQ(clip.startTime(), 0.0);
  EXPECT_DOUBLE_EQ(clip.endTime(), 0.0);
}

// Far enough out, a curve extrapolates past float's range; the primitive's value saturates
// rather than converting out of range (undefined behaviour).
TEST(Clip, ValuesBeyondFloatRangeSaturate)
{
  Curve curve;
  curve.insertKey({.time = 0, .value = 0, .interpolation = Interpolation::Linear});
  curve.insertKey({.time = 1, .value = 1e30, .interpolation = Interpolation::Linear});
  curve.setPostExtrapolation(Extrapolation::Linear);
  Clip clip;
  clip.curves["jaw"] = curve;
  const PrimitiveSet primitives{Rig{}};
  const size_t jaw = static_cast<size_t>(*primitives.find("jaw"));
  EXPECT_EQ(clip.evaluate(1e20, primitives, primitives.defaults())[jaw], std::numeric_limits<float>::max());
}

} // namespace
} // namespace mien::model
