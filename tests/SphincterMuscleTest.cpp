// The sphincter against values worked out by hand (docs/muscles.md has the formula):
//   x = (p - c)·u, y = (p - c)·v, w = (p - c)·n, r = √((x/lx)² + (y/ly)²),
//   p' = p - k F(r) cos(π/2 |w|/D) (x u + y v) for r < 1 and |w| < D.

#include "model/rig/MuscleKernels.h"
#include "support/MuscleChecks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mien::model
{
namespace
{

// Centred on the origin in the xy plane: lx = 4 along x, ly = 2 along y, depth 1, F(r) = 1 - r.
Muscle mouth()
{
  Muscle m;
  m.name = "Orbicularis_Oris";
  m.kind = MuscleKind::Sphincter;
  m.sphincter.centre = Eigen::Vector3f::Zero();
  m.sphincter.axis = Eigen::Vector3f::UnitX();
  m.sphincter.normal = Eigen::Vector3f::UnitZ();
  m.sphincter.semiAxisX = 4;
  m.sphincter.semiAxisY = 2;
  m.sphincter.depth = 1;
  return m;
}

using testing::displaced;
using testing::expectNear;

TEST(Sphincter, TheKindMakesASphincterKernel)
{
  EXPECT_TRUE(std::holds_alternative<SphincterKernel>(muscleKernel(mouth(), 1.0f)));
}

TEST(Sphincter, OnTheMajorAxisAVertexMovesAShareOfItsDistanceTowardsTheCentre)
{
  // (2, 0, 0): x = 2, r = 2/4 = 0.5, F = 0.5, w = 0; k = 0.5: f = 0.25, moves by 0.25 × 2 = 0.5.
  expectNear(displaced(mouth(), 0.5f, {2, 0, 0}), {1.5f, 0, 0});
}

TEST(Sphincter, OffTheAxesItMovesStraightTowardsTheCentre)
{
  // (2, 1, 0): r = √(0.25 + 0.25) = 0.7071068, F = 0.2928932; k = 1: -(0.5857864, 0.2928932, 0).
  expectNear(displaced(mouth(), 1.0f, {2, 1, 0}), {1.4142136f, 0.7071068f, 0});
}

TEST(Sphincter, OffThePlaneTheDepthFadesThePullAndTheDistanceFromThePlaneIsKept)
{
  // (0, 1, 0.5): y = 1, r = 0.5, F = 0.5, w = 0.5: cos(π/4) = 0.7071068; k = 1: f = 0.3535534.
  expectNear(displaced(mouth(), 1.0f, {0, 1, 0.5f}), {0, 0.6464466f, 0.5f});
}

TEST(Sphincter, TheCosineProfileIsFlatterNearTheCentre)
{
  Muscle m = mouth();
  m.sphincter.profile = SphincterProfile::Cosine;
  // (2, 0, 0): r = 0.5, F = cos(π/4) = 0.7071068; k = 0.5: moves by 0.3535534 × 2 = 0.7071068.
  expectNear(displaced(m, 0.5f, {2, 0, 0}), {1.2928932f, 0, 0});
}

TEST(Sphincter, TheCentreTheRimOutsideAndBeyondTheDepthDoNotMove)
{
  for (const Eigen::Vector3f& p : {
         Eigen::Vector3f(0, 0, 0),     // the centre: nothing to squeeze
         Eigen::Vector3f(0, 0, 0.5f),  // on the centre's axis
         Eigen::Vector3f(4, 0, 0),     // the rim, r = 1 (F = 0)
         Eigen::Vector3f(0, -2, 0),    // the rim on the minor axis
         Eigen::Vector3f(5, 0, 0),     // outside, r = 1.25
         Eigen::Vector3f(3, 1.5f, 0),  // outside, r = 1.06
         Eigen::Vector3f(1, 0, 1),     // |w| = D
         Eigen::Vector3f(1, 0, -1.5f), // behind, beyond the depth
       })
  {
    EXPECT_EQ(displaced(mouth(), 1.0f, p), p) << p.transpose();
  }
}

TEST(Sphincter, ZeroContractionMovesNothingNegativeDilatesAndScaleMultiplies)
{
  const Eigen::Vector3f p(2, 0, 0);
  EXPECT_EQ(displaced(mouth(), 0.0f, p), p);
  EXPECT_FALSE(movesAnything(muscleKernel(mouth(), 0.0f)));
  // k = -0.5: f = -0.25, away from the centre by 0.5.
  expectNear(displaced(mouth(), -0.5f, p), {2.5f, 0, 0});
  Muscle scaled = mouth();
  scaled.scale = 2;
  EXPECT_EQ(displaced(scaled, 0.25f, {1, 0.5f, 0.2f}), displaced(mouth(), 0.5f, {1, 0.5f, 0.2f}));
}

TEST(Sphincter, TheFrameIsTheAxissPartInThePlaneAnywhere)
{
  // Moved to (1, 2, 3) with an axis leaning out of the plane: the same ellipse, moved.
  Muscle m = mouth();
  m.sphincter.centre = {1, 2, 3};
  m.sphincter.axis = {2, 0, 2};
  const Eigen::Vector3f offset(1, 2, 3);
  expectNear(displaced(m, 1.0f, offset + Eigen::Vector3f(2, 1, 0)),
             offset + Eigen::Vector3f(1.4142136f, 0.7071068f, 0));
}

TEST(Sphincter, DegenerateShapesAreRefusedByNameAndMoveNothing)
{
  struct Case
  {
    const char* what;
    void (*spoil)(SphincterShape&);
    const char* field;
    const char* expected;
  };
  const Case cases[] = {
    {"zero semi-axis", [](SphincterShape& s) { s.semiAxisX = 0; }, "semi_axis_x", "a semi-axis > 0"},
    {"negative semi-axis", [](SphincterShape& s) { s.semiAxisY = -1; }, "semi_axis_y", "a semi-axis > 0"},
    {"not a number", [](SphincterShape& s) { s.semiAxisY = std::nanf(""); }, "semi_axis_y", "a semi-axis > 0"},
    {"no depth", [](SphincterShape& s) { s.depth = 0; }, "depth", "a depth > 0"},
    {"zero normal", [](SphincterShape& s) { s.normal = Eigen::Vector3f::Zero(); }, "normal", "a non-zero direction"},
    {"zero axis", [](SphincterShape& s) { s.axis = Eigen::Vector3f::Zero(); }, "axis", "a non-zero direction"},
    {"axis along the normal",
     [](SphincterShape& s) {
       s.axis = {0, 0, -3};
     },
     "axis", "a direction not along the normal"},
  };
  for (const Case& c : cases)
  {
    Muscle m = mouth();
    c.spoil(m.sphincter);
    const std::optional<MuscleFault> fault = shapeFault(m);
    ASSERT_TRUE(fault) << c.what;
    EXPECT_EQ(fault->field, c.field) << c.what;
    EXPECT_EQ(fault->expected, c.expected) << c.what;
    const Eigen::Vector3f p(1, 0.5f, 0.1f);
    EXPECT_FALSE(movesAnything(muscleKernel(m, 1.0f))) << c.what;
    EXPECT_EQ(displaced(m, 1.0f, p), p) << c.what;
  }
  EXPECT_FALSE(shapeFault(mouth()));
}

} // namespace
} // namespace mien::model
