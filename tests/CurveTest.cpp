// Tests for the keyframe-curve model. Expected values are worked out by hand in the comments.

#include "model/animation/Curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

using mien::model::Curve;
using mien::model::CurveError;
using mien::model::curveFromJson;
using mien::model::Extrapolation;
using mien::model::HandleType;
using mien::model::Interpolation;
using mien::model::Key;
using mien::model::toJson;
using nlohmann::json;

namespace
{

Key key(double t, double v, Interpolation interp = Interpolation::Bezier, HandleType handle = HandleType::AutoClamped,
        double in = 0, double out = 0)
{
  Key k;
  k.time = t;
  k.value = v;
  k.interpolation = interp;
  k.handle = handle;
  k.inSlope = in;
  k.outSlope = out;
  return k;
}

Key freeKey(double t, double v, double in, double out)
{
  return key(t, v, Interpolation::Bezier, HandleType::Free, in, out);
}

Curve linearCurve(std::initializer_list<std::pair<double, double>> points)
{
  Curve c;
  for (const auto& [t, v] : points)
  {
    c.insertKey(key(t, v, Interpolation::Linear));
  }
  return c;
}

// Asserts that curveFromJson throws a CurveError whose message contains `expected`.
void expectError(const json& j, const std::string& expected, const std::string& where = "/c")
{
  try
  {
    (void)curveFromJson(j, where);
    ADD_FAILURE() << "no error for " << j.dump() << ", expected: " << expected;
  }
  catch (const CurveError& e)
  {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
      << "message: " << e.what() << "\nexpected to contain: " << expected;
  }
}

json validKey(double t)
{
  return {{"t", t}, {"v", 1.0}};
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Empty and single-key curves

TEST(Curve, EmptyCurveEvaluatesToZero)
{
  Curve c;
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.evaluate(-5), 0.0);
  EXPECT_EQ(c.evaluate(0), 0.0);
  EXPECT_EQ(c.evaluate(1e6), 0.0);
  EXPECT_EQ(c.startTime(), 0.0);
  EXPECT_EQ(c.endTime(), 0.0);
  c.setPreExtrapolation(Extrapolation::Linear); // must not touch keys that aren't there
  c.setPostExtrapolation(Extrapolation::Cycle);
  EXPECT_EQ(c.evaluate(3), 0.0);
}

TEST(Curve, SingleKeyIsConstantInEveryMode)
{
  for (const Extrapolation e : {Extrapolation::Constant, Extrapolation::Linear, Extrapolation::Cycle})
  {
    Curve c;
    c.setPreExtrapolation(e);
    c.setPostExtrapolation(e);
    c.insertKey(key(2, 5)); // AutoClamped: no neighbours -> slope 0
    EXPECT_EQ(c.keys()[0].inSlope, 0.0);
    EXPECT_EQ(c.evaluate(-10), 5.0);
    EXPECT_EQ(c.evaluate(2), 5.0);
    EXPECT_EQ(c.evaluate(100), 5.0);
    EXPECT_EQ(c.startTime(), 2.0);
    EXPECT_EQ(c.endTime(), 2.0);
  }
}

TEST(Curve, SingleFreeKeyExtrapolatesLinearlyWithItsSlopes)
{
  Curve c;
  c.insertKey(freeKey(2, 5, /*in*/ 1, /*out*/ 2));
  EXPECT_EQ(c.evaluate(0), 5.0); // Constant by default
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.evaluate(0), 3.0); // 5 + 1 * (0 - 2)
  EXPECT_DOUBLE_EQ(c.evaluate(4), 9.0); // 5 + 2 * (4 - 2)
  EXPECT_DOUBLE_EQ(c.evaluate(2), 5.0);
}

// ---------------------------------------------------------------------------------------------
// Interpolation

TEST(Curve, ConstantInterpolationHoldsUntilNextKey)
{
  Curve c;
  c.insertKey(key(0, 1, Interpolation::Constant));
  c.insertKey(key(2, 3, Interpolation::Constant));
  c.insertKey(key(4, -1, Interpolation::Constant));
  EXPECT_EQ(c.evaluate(0), 1.0);
  EXPECT_EQ(c.evaluate(1), 1.0);
  EXPECT_EQ(c.evaluate(1.999), 1.0);
  EXPECT_EQ(c.evaluate(2), 3.0);
  EXPECT_EQ(c.evaluate(3.5), 3.0);
  EXPECT_EQ(c.evaluate(4), -1.0);
}

TEST(Curve, LinearInterpolation)
{
  const Curve c = linearCurve({{0, 0}, {2, 4}, {3, 1}});
  EXPECT_DOUBLE_EQ(c.evaluate(0), 0.0);
  EXPECT_DOUBLE_EQ(c.evaluate(0.5), 1.0);
  EXPECT_DOUBLE_EQ(c.evaluate(1), 2.0);
  EXPECT_DOUBLE_EQ(c.evaluate(2), 4.0);
  EXPECT_DOUBLE_EQ(c.evaluate(2.5), 2.5); // halfway from 4 to 1
  EXPECT_DOUBLE_EQ(c.evaluate(3), 1.0);
}

TEST(Curve, SegmentUsesInterpolationOfItsLeftKey)
{
  Curve c;
  c.insertKey(key(0, 0, Interpolation::Linear));
  c.insertKey(key(1, 2, Interpolation::Constant));
  c.insertKey(key(2, 0, Interpolation::Linear));
  EXPECT_DOUBLE_EQ(c.evaluate(0.5), 1.0); // linear 0 -> 2
  EXPECT_DOUBLE_EQ(c.evaluate(1.5), 2.0); // held at 2
  EXPECT_DOUBLE_EQ(c.evaluate(2), 0.0);
}

TEST(Curve, BezierFlatHandlesIsSmoothstep)
{
  Curve c;
  c.insertKey(freeKey(0, 0, 0, 0));
  c.insertKey(freeKey(1, 1, 0, 0));
  // 3s^2 - 2s^3
  EXPECT_DOUBLE_EQ(c.evaluate(0), 0.0);
  EXPECT_DOUBLE_EQ(c.evaluate(0.25), 0.15625);
  EXPECT_DOUBLE_EQ(c.evaluate(0.5), 0.5);
  EXPECT_DOUBLE_EQ(c.evaluate(0.75), 0.84375);
  EXPECT_DOUBLE_EQ(c.evaluate(1), 1.0);
}

TEST(Curve, BezierUsesOutSlopeOfLeftAndInSlopeOfRightKey)
{
  Curve c;
  // Segment [0, 3] from 1 to 4; outSlope 3 at the left key, inSlope 0 at the right one.
  // The other slopes are deliberately wild to show they are not used.
  c.insertKey(freeKey(0, 1, /*in*/ -50, /*out*/ 3));
  c.insertKey(freeKey(3, 4, /*in*/ 0, /*out*/ 50));
  // As a cubic Bezier with handles a third long: P = 1, 1 + 3*1 = 4, 4 - 0*1 = 4, 4.
  // At s = 1/3: (8*1 + 12*4 + 6*4 + 1*4) / 27 = 84/27 = 28/9.
  EXPECT_DOUBLE_EQ(c.evaluate(1), 28.0 / 9.0);
  // At s = 1/2: (1 + 3*4 + 3*4 + 4) / 8 = 29/8.
  EXPECT_DOUBLE_EQ(c.evaluate(1.5), 29.0 / 8.0);
  EXPECT_DOUBLE_EQ(c.evaluate(0), 1.0);
  EXPECT_DOUBLE_EQ(c.evaluate(3), 4.0);
}

TEST(Curve, BezierSymmetricHump)
{
  Curve c;
  // From 0 to 0 over [0, 2], leaving with slope 1 and arriving with slope -1.
  // Bezier points 0, 2/3, 2/3, 0. s=1/2: (0 + 2 + 2 + 0)/8 = 0.5;
  // s=1/4: 3*(9/16)(1/4)(2/3) + 3*(3/4)(1/16)(2/3) = 9/32 + 3/32 = 0.375.
  c.insertKey(freeKey(0, 0, 0, 1));
  c.insertKey(freeKey(2, 0, -1, 0));
  EXPECT_DOUBLE_EQ(c.evaluate(1), 0.5);
  EXPECT_DOUBLE_EQ(c.evaluate(0.5), 0.375);
  EXPECT_DOUBLE_EQ(c.evaluate(1.5), 0.375);
}

// ---------------------------------------------------------------------------------------------
// Handle types

TEST(Curve, FreeHandlesKeepBothSlopes)
{
  Curve c;
  c.insertKey(freeKey(0, 0, 5, 2));
  c.insertKey(freeKey(1, 1, -3, 7));
  EXPECT_EQ(c.keys()[0].inSlope, 5.0);
  EXPECT_EQ(c.keys()[0].outSlope, 2.0);
  EXPECT_EQ(c.keys()[1].inSlope, -3.0);
  EXPECT_EQ(c.keys()[1].outSlope, 7.0);
}

TEST(Curve, AlignedHandlesTakeTheOutSlope)
{
  Curve c;
  c.insertKey(key(0, 0, Interpolation::Bezier, HandleType::Aligned, /*in*/ 5, /*out*/ 2));
  EXPECT_EQ(c.keys()[0].inSlope, 2.0);
  EXPECT_EQ(c.keys()[0].outSlope, 2.0);
  // setKey applies the same rule.
  c.setKey(0, key(0, 0, Interpolation::Bezier, HandleType::Aligned, 1, -4));
  EXPECT_EQ(c.keys()[0].inSlope, -4.0);
  EXPECT_EQ(c.keys()[0].outSlope, -4.0);
}

TEST(Curve, AutoSlopeIsCatmullRomInsideAndFlatAtEnds)
{
  Curve c;
  for (const auto& [t, v] : {std::pair{0.0, 0.0}, {1.0, 2.0}, {3.0, 3.0}})
  {
    c.insertKey(key(t, v, Interpolation::Bezier, HandleType::Auto));
  }
  // Interior: (3 - 0) / (3 - 0) = 1; ends flat under Constant extrapolation.
  EXPECT_DOUBLE_EQ(c.keys()[1].inSlope, 1.0);
  EXPECT_DOUBLE_EQ(c.keys()[1].outSlope, 1.0);
  EXPECT_EQ(c.keys()[0].outSlope, 0.0);
  EXPECT_EQ(c.keys()[2].inSlope, 0.0);

  // Linear extrapolation: the end keys take the one-sided difference.
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.keys()[0].outSlope, 2.0); // (2 - 0) / 1
  EXPECT_DOUBLE_EQ(c.keys()[2].inSlope, 0.5);  // (3 - 2) / 2
  EXPECT_DOUBLE_EQ(c.evaluate(-1), -2.0);      // 0 + 2 * (-1)
  EXPECT_DOUBLE_EQ(c.evaluate(5), 4.0);        // 3 + 0.5 * 2

  // Back to Constant: the ends go flat again.
  c.setPreExtrapolation(Extrapolation::Constant);
  EXPECT_EQ(c.keys()[0].outSlope, 0.0);
}

TEST(Curve, AutoSlopesFollowEdits)
{
  Curve c;
  c.insertKey(key(0, 0, Interpolation::Bezier, HandleType::Auto));
  c.insertKey(key(4, 4, Interpolation::Bezier, HandleType::Auto));
  c.insertKey(key(2, 0, Interpolation::Bezier, HandleType::Auto));
  EXPECT_DOUBLE_EQ(c.keys()[1].outSlope, 1.0); // (4 - 0) / 4
  // Inserting a key between changes its neighbours' slopes.
  c.insertKey(key(3, 1, Interpolation::Bezier, HandleType::Auto));
  EXPECT_DOUBLE_EQ(c.keys()[1].outSlope, 1.0 / 3.0); // (1 - 0) / (3 - 0)
  EXPECT_DOUBLE_EQ(c.keys()[2].outSlope, 2.0);       // (4 - 0) / (4 - 2)
  // Removing it restores them.
  c.removeKey(2);
  EXPECT_DOUBLE_EQ(c.keys()[1].outSlope, 1.0);
  // Removing the last key makes the middle one an end key: flat.
  c.removeKey(2);
  EXPECT_EQ(c.keys()[1].inSlope, 0.0);
}

TEST(Curve, AutoClampedIsFlatAtExtremumAndNeverOvershoots)
{
  Curve autoCurve;
  Curve clamped;
  for (const auto& [t, v] : {std::pair{0.0, 0.0}, {1.0, 2.0}, {3.0, 1.0}})
  {
    autoCurve.insertKey(key(t, v, Interpolation::Bezier, HandleType::Auto));
    clamped.insertKey(key(t, v, Interpolation::Bezier, HandleType::AutoClamped));
  }
  // Key 1 is a maximum. Auto gives (1 - 0) / 3 = 1/3; AutoClamped gives 0.
  EXPECT_DOUBLE_EQ(autoCurve.keys()[1].outSlope, 1.0 / 3.0);
  EXPECT_EQ(clamped.keys()[1].inSlope, 0.0);
  EXPECT_EQ(clamped.keys()[1].outSlope, 0.0);

  // Auto overshoots the maximum just after key 1 (it leaves upwards); AutoClamped stays within
  // [0, 2] on the first segment and [1, 2] on the second, sampled densely.
  EXPECT_GT(autoCurve.evaluate(1.2), 2.0);
  for (int i = 0; i <= 3000; ++i)
  {
    const double t = i / 1000.0;
    const double v = clamped.evaluate(t);
    if (t <= 1.0)
    {
      EXPECT_GE(v, 0.0) << t;
      EXPECT_LE(v, 2.0) << t;
    }
    else
    {
      EXPECT_GE(v, 1.0) << t;
      EXPECT_LE(v, 2.0) << t;
    }
  }
}

TEST(Curve, AutoClampedLimitsSlopeOnSteepMonotoneData)
{
  Curve autoCurve;
  Curve clamped;
  for (const auto& [t, v] : {std::pair{0.0, 0.0}, {1.0, 0.1}, {2.0, 10.0}})
  {
    autoCurve.insertKey(key(t, v, Interpolation::Bezier, HandleType::Auto));
    clamped.insertKey(key(t, v, Interpolation::Bezier, HandleType::AutoClamped));
  }
  // Catmull-Rom: (10 - 0) / 2 = 5. Limit: 3 * min(0.1 / 1, 9.9 / 1) = 0.3.
  EXPECT_DOUBLE_EQ(autoCurve.keys()[1].outSlope, 5.0);
  EXPECT_DOUBLE_EQ(clamped.keys()[1].outSlope, 0.3);
  // Auto dips below 0 in the first segment: at s = 1/2, 0.5 * 0.1 - 0.125 * 5 = -0.575.
  EXPECT_DOUBLE_EQ(autoCurve.evaluate(0.5), -0.575);
  // AutoClamped: 0.05 - 0.125 * 0.3 = 0.0125, and the whole curve is monotone.
  EXPECT_DOUBLE_EQ(clamped.evaluate(0.5), 0.0125);
  double previous = clamped.evaluate(0);
  for (int i = 1; i <= 2000; ++i)
  {
    const double v = clamped.evaluate(i / 1000.0);
    EXPECT_GE(v, previous) << i;
    previous = v;
  }
  EXPECT_DOUBLE_EQ(previous, 10.0);
}

// ---------------------------------------------------------------------------------------------
// Extrapolation

TEST(Curve, ConstantExtrapolationHoldsEndValues)
{
  const Curve c = linearCurve({{0, 0}, {2, 4}});
  EXPECT_EQ(c.evaluate(-5), 0.0);
  EXPECT_EQ(c.evaluate(-1e9), 0.0);
  EXPECT_EQ(c.evaluate(10), 4.0);
  EXPECT_EQ(c.evaluate(std::numeric_limits<double>::infinity()), 4.0);
}

TEST(Curve, LinearExtrapolationOfLinearSegments)
{
  Curve c = linearCurve({{0, 0}, {2, 4}, {3, 3}});
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.evaluate(-1), -2.0); // first segment's slope 2
  EXPECT_DOUBLE_EQ(c.evaluate(-3), -6.0);
  EXPECT_DOUBLE_EQ(c.evaluate(4), 2.0); // last segment's slope -1
  EXPECT_DOUBLE_EQ(c.evaluate(13), -7.0);
}

TEST(Curve, LinearExtrapolationOfConstantSegmentsIsFlat)
{
  Curve c;
  c.insertKey(key(0, 1, Interpolation::Constant, HandleType::Free, 5, 5));
  c.insertKey(key(2, 3, Interpolation::Constant, HandleType::Free, 5, 5));
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_EQ(c.evaluate(-5), 1.0);
  EXPECT_EQ(c.evaluate(10), 3.0);
}

TEST(Curve, LinearExtrapolationOfBezierUsesEndSlopes)
{
  Curve c;
  c.insertKey(freeKey(0, 0, /*in*/ -1, /*out*/ 7));
  c.insertKey(freeKey(1, 1, /*in*/ 7, /*out*/ 4));
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.evaluate(-2), 2.0); // 0 + (-1)(-2): first key's inSlope
  EXPECT_DOUBLE_EQ(c.evaluate(3), 9.0);  // 1 + 4 * 2: last key's outSlope
}

TEST(Curve, CycleRepeatsOverSeveralPeriodsBothWays)
{
  // Range [1, 4], period 3: 0 at t=1, up to 3 at t=2, down to 0 at t=4.
  Curve c = linearCurve({{1, 0}, {2, 3}, {4, 0}});
  c.setPreExtrapolation(Extrapolation::Cycle);
  c.setPostExtrapolation(Extrapolation::Cycle);
  // After the range: t -> t - 3k.
  EXPECT_DOUBLE_EQ(c.evaluate(4.5), 1.5);  // -> 1.5
  EXPECT_DOUBLE_EQ(c.evaluate(5), 3.0);    // -> 2
  EXPECT_DOUBLE_EQ(c.evaluate(6), 1.5);    // -> 3
  EXPECT_DOUBLE_EQ(c.evaluate(10.5), 1.5); // -> 1.5 (three periods)
  EXPECT_DOUBLE_EQ(c.evaluate(302), 3.0);  // -> 2 (100 periods)
  // Before the range, including negative times.
  EXPECT_DOUBLE_EQ(c.evaluate(0.5), 0.75);    // -> 3.5: 3 - 1.5 * 1.5
  EXPECT_DOUBLE_EQ(c.evaluate(-1), 3.0);      // -> 2
  EXPECT_DOUBLE_EQ(c.evaluate(-2), 0.0);      // -> 1 (a period boundary)
  EXPECT_DOUBLE_EQ(c.evaluate(-6.5), 2.25);   // -> 2.5: 3 - 0.5 * 1.5
  EXPECT_DOUBLE_EQ(c.evaluate(-7.5), 1.5);    // -> 1.5 (three periods back)
  EXPECT_DOUBLE_EQ(c.evaluate(-296.5), 0.75); // -> 3.5 (100 periods back)
  // Inside the range nothing changes.
  EXPECT_DOUBLE_EQ(c.evaluate(3), 1.5);
}

TEST(Curve, PreAndPostExtrapolationAreIndependent)
{
  Curve c = linearCurve({{0, 0}, {1, 2}});
  c.setPreExtrapolation(Extrapolation::Cycle);
  c.setPostExtrapolation(Extrapolation::Linear);
  EXPECT_EQ(c.preExtrapolation(), Extrapolation::Cycle);
  EXPECT_EQ(c.postExtrapolation(), Extrapolation::Linear);
  EXPECT_DOUBLE_EQ(c.evaluate(-0.25), 1.5); // -> 0.75
  EXPECT_DOUBLE_EQ(c.evaluate(3), 6.0);     // 2 + 2 * 2
  c.setPreExtrapolation(Extrapolation::Constant);
  c.setPostExtrapolation(Extrapolation::Cycle);
  EXPECT_DOUBLE_EQ(c.evaluate(-0.25), 0.0);
  EXPECT_DOUBLE_EQ(c.evaluate(3.25), 0.5); // -> 0.25
}

TEST(Curve, NanTimeGivesNan)
{
  const Curve c = linearCurve({{0, 0}, {1, 2}});
  EXPECT_TRUE(std::isnan(c.evaluate(std::numeric_limits<double>::quiet_NaN())));
}

// ---------------------------------------------------------------------------------------------
// Editing

TEST(Curve, InsertKeepsKeysSortedAndReturnsIndex)
{
  Curve c;
  EXPECT_EQ(c.insertKey(key(2, 20)), 0u);
  EXPECT_EQ(c.insertKey(key(0, 0)), 0u);
  EXPECT_EQ(c.insertKey(key(3, 30)), 2u);
  EXPECT_EQ(c.insertKey(key(1, 10)), 1u);
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(c.keys()[i].time, static_cast<double>(i));
    EXPECT_EQ(c.keys()[i].value, 10.0 * static_cast<double>(i));
  }
  EXPECT_EQ(c.startTime(), 0.0);
  EXPECT_EQ(c.endTime(), 3.0);
}

TEST(Curve, InsertAtSameTimeReplaces)
{
  Curve c;
  c.insertKey(key(0, 0));
  c.insertKey(key(1, 5));
  c.insertKey(key(2, 0));
  EXPECT_EQ(c.insertKey(key(1 + 1e-10, 7, Interpolation::Linear)), 1u);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.keys()[1].value, 7.0);
  EXPECT_EQ(c.keys()[1].time, 1 + 1e-10); // the new key's time wins
  EXPECT_EQ(c.keys()[1].interpolation, Interpolation::Linear);
  // 2e-9 away is a different time.
  c.insertKey(key(1 + 2e-9, 8));
  EXPECT_EQ(c.size(), 4u);
}

TEST(Curve, InsertRejectsNonFiniteKeys)
{
  Curve c;
  EXPECT_THROW(c.insertKey(key(std::numeric_limits<double>::quiet_NaN(), 0)), std::invalid_argument);
  EXPECT_THROW(c.insertKey(key(0, std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_TRUE(c.empty());
  EXPECT_THROW(c.removeKey(0), std::out_of_range);
}

TEST(Curve, MoveKeyKeepsOrder)
{
  Curve c = linearCurve({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(c.moveKey(0, 2.5, 9), 2u);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.keys()[0].time, 1.0);
  EXPECT_EQ(c.keys()[1].time, 2.0);
  EXPECT_EQ(c.keys()[2].time, 2.5);
  EXPECT_EQ(c.keys()[2].value, 9.0);
  EXPECT_EQ(c.keys()[2].interpolation, Interpolation::Linear); // the rest of the key is kept
  EXPECT_EQ(c.keys()[3].time, 3.0);
  // Moving backwards past two keys.
  EXPECT_EQ(c.moveKey(3, 0.5, -1), 0u);
  EXPECT_EQ(c.keys()[0].time, 0.5);
  EXPECT_EQ(c.keys()[1].time, 1.0);
  // Moving onto another key's time replaces that key.
  EXPECT_EQ(c.moveKey(0, 2.0, 4), 1u);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.keys()[1].value, 4.0);
  EXPECT_THROW(c.moveKey(7, 0, 0), std::out_of_range);
}

TEST(Curve, SetKeyReordersAndLeavesCurveAloneOnError)
{
  Curve c = linearCurve({{0, 0}, {1, 1}, {2, 2}});
  c.setKey(0, key(5, 50, Interpolation::Constant));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.keys()[2].time, 5.0);
  EXPECT_EQ(c.keys()[2].value, 50.0);
  const Curve before = c;
  EXPECT_THROW(c.setKey(0, key(std::numeric_limits<double>::infinity(), 0)), std::invalid_argument);
  EXPECT_EQ(c, before);
  EXPECT_THROW(c.setKey(3, key(0, 0)), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------
// JSON

TEST(Curve, JsonLayout)
{
  Curve c;
  c.insertKey(key(0.5, -2, Interpolation::Linear, HandleType::Free, 1.25, -3));
  c.setPostExtrapolation(Extrapolation::Cycle);
  const json expected = {
    {"keys", {{{"t", 0.5}, {"v", -2.0}, {"interp", "linear"}, {"handle", "free"}, {"in", 1.25}, {"out", -3.0}}}},
    {"pre", "constant"},
    {"post", "cycle"},
  };
  EXPECT_EQ(toJson(c), expected);
}

TEST(Curve, JsonRoundTripIsExact)
{
  Curve c;
  c.insertKey(key(0.1, 1.0 / 3.0, Interpolation::Bezier, HandleType::AutoClamped));
  c.insertKey(key(0.7, -2.5e-7, Interpolation::Linear, HandleType::Auto));
  c.insertKey(key(1.3, 2.0 / 7.0, Interpolation::Constant, HandleType::Free, 0.1, -1e10));
  c.insertKey(key(2.9, 4.0, Interpolation::Bezier, HandleType::Aligned, 9, 0.123456789));
  c.insertKey(key(3.3, -0.0, Interpolation::Bezier, HandleType::Auto));
  c.setPreExtrapolation(Extrapolation::Linear);
  c.setPostExtrapolation(Extrapolation::Cycle);

  const json j = toJson(c);
  // In memory and through text.
  const Curve back = curveFromJson(j, "");
  EXPECT_EQ(back, c);
  EXPECT_EQ(toJson(back), j);
  const Curve fromText = curveFromJson(json::parse(j.dump()), "/x");
  EXPECT_EQ(fromText, c);
  EXPECT_EQ(toJson(fromText), j);

  const Curve empty;
  EXPECT_EQ(curveFromJson(toJson(empty), ""), empty);
}

TEST(Curve, JsonDefaultsUnsortedKeysAndIntegers)
{
  // Optional fields default; keys are sorted; integer numbers are accepted.
  const json j = {{"keys", {{{"t", 2}, {"v", 4}}, {{"t", 0}, {"v", 0}, {"interp", "linear"}}}}};
  const Curve c = curveFromJson(j, "");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.keys()[0].time, 0.0);
  EXPECT_EQ(c.keys()[0].interpolation, Interpolation::Linear);
  EXPECT_EQ(c.keys()[1].handle, HandleType::AutoClamped);
  EXPECT_EQ(c.preExtrapolation(), Extrapolation::Constant);
  EXPECT_DOUBLE_EQ(c.evaluate(1), 2.0);
}

TEST(Curve, JsonRecomputesAutoSlopes)
{
  // A stale slope on an Auto key is replaced by the computed one, as after any edit.
  const json j = {{"keys",
                   {{{"t", 0}, {"v", 0}, {"handle", "auto"}, {"in", 9}, {"out", 9}},
                    {{"t", 1}, {"v", 1}, {"handle", "auto"}, {"in", 9}, {"out", 9}},
                    {{"t", 2}, {"v", 4}, {"handle", "auto"}, {"in", 9}, {"out", 9}}}}};
  const Curve c = curveFromJson(j, "");
  EXPECT_EQ(c.keys()[0].outSlope, 0.0);
  EXPECT_DOUBLE_EQ(c.keys()[1].outSlope, 2.0); // (4 - 0) / 2
  EXPECT_EQ(c.keys()[2].inSlope, 0.0);
}

TEST(Curve, JsonRejectsNonObjects)
{
  expectError(json::array(), "/c: expected an object");
  expectError(json(3), "/clips/0/curves/jaw: expected an object", "/clips/0/curves/jaw");
  expectError(json::array(), "/: expected an object", "");
}

TEST(Curve, JsonRejectsBadKeysArray)
{
  expectError(json::object(), "/c/keys: missing");
  expectError({{"keys", {{"t", 1}}}}, "/c/keys: expected an array");
  expectError({{"keys", "none"}}, "/c/keys: expected an array");
  expectError({{"keys", {validKey(0), 5}}}, "/c/keys/1: expected an object");
}

TEST(Curve, JsonRejectsBadNumbers)
{
  expectError({{"keys", {validKey(0), validKey(1), validKey(2), {{"t", "3"}, {"v", 1}}}}},
              "/clips/0/curves/jaw/keys/3/t: expected a number, got \"3\"", "/clips/0/curves/jaw");
  expectError({{"keys", {{{"t", 0}, {"v", true}}}}}, "/c/keys/0/v: expected a number, got true");
  expectError({{"keys", {{{"t", std::numeric_limits<double>::quiet_NaN()}, {"v", 0}}}}},
              "/c/keys/0/t: expected a finite number");
  expectError({{"keys", {{{"t", 0}, {"v", 0}, {"in", std::numeric_limits<double>::infinity()}}}}},
              "/c/keys/0/in: expected a finite number");
  expectError({{"keys", {{{"t", 0}, {"v", 0}, {"out", nullptr}}}}}, "/c/keys/0/out: expected a number, got null");
  // Within 1e30 every derived slope stays finite, so the curve saves (JSON has no infinity):
  // values of +-1e300 one second apart once gave an infinite slope, saved as null.
  expectError({{"keys", {{{"t", 0}, {"v", 1e300}}, {{"t", 1}, {"v", -1e300}}}}},
              "/c/keys/0/v: expected a number of at most 1e30 in magnitude");
  expectError({{"keys", {{{"t", -2e30}, {"v", 0}}}}}, "/c/keys/0/t: expected a number of at most 1e30 in magnitude");
  expectError({{"keys", {{{"v", 0}}}}}, "/c/keys/0/t: missing");
  expectError({{"keys", {{{"t", 0}}}}}, "/c/keys/0/v: missing");
}

TEST(Curve, JsonRejectsBadEnums)
{
  expectError({{"keys", {{{"t", 0}, {"v", 0}, {"interp", "cubic"}}}}},
              "/c/keys/0/interp: expected one of \"constant\", \"linear\", \"bezier\"");
  expectError({{"keys", {{{"t", 0}, {"v", 0}, {"handle", 2}}}}},
              "/c/keys/0/handle: expected one of \"free\", \"aligned\", \"auto\", "
              "\"auto_clamped\"");
  expectError({{"keys", json::array()}, {"pre", "mirror"}},
              "/c/pre: expected one of \"constant\", \"linear\", \"cycle\", got \"mirror\"");
  expectError({{"keys", json::array()}, {"post", "Linear"}}, "/c/post: expected one of");
}

TEST(Curve, JsonRejectsDuplicateTimes)
{
  expectError({{"keys", {validKey(1), validKey(2), validKey(1)}}}, "/c/keys/2/t: duplicate time 1.0, keys 0 and 2");
  // Within the tolerance counts as the same time, whatever the order.
  expectError({{"keys", {validKey(5 + 1e-10), validKey(0), validKey(5)}}}, "keys 0 and 2");
}

TEST(Curve, JsonRejectsUnknownFields)
{
  expectError({{"keys", {{{"t", 0}, {"v", 0}, {"tangent", 1}}}}},
              "/c/keys/0/tangent: unknown field (expected one of: t, v, interp, handle, in, out)");
  expectError({{"keys", json::array()}, {"loop", true}}, "/c/loop: unknown field (expected one of: keys, pre, post)");
  expectError({{"keys", json::array()}, {"a/b", 1}}, "/c/a~1b: unknown field");
}

TEST(Curve, JsonRejectsTooManyKeys)
{
  json keys = json::array();
  keys.get_ref<json::array_t&>().resize(Curve::maxKeys + 1);
  expectError({{"keys", std::move(keys)}}, "/c/keys: too many keys (1000001");
}
