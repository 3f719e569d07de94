// The sheet against values worked out by hand (docs/muscles.md derives the formula):
//   s = (p - o)·f, t = (p - o)·a, w = (p - o)·n,
//   p' = p - k G(s; Sa, L) G(|t|; Sc, W/2) cos(π/2 |w|/D) s f for 0 < s < L, |t| < W/2, |w| < D.

#include "model/rig/MuscleKernels.h"
#include "support/MuscleChecks.h"

#include <gtest/gtest.h>

namespace mien::model
{
namespace
{

// A frontalis: attached along the x axis at the origin, fibres running down (-y) for L = 6, width
// W = 4, depth 1; full pull up to Sa = 3 along and Sc = 1 across. The frame: f = (0, -1, 0),
// n = (0, 0, 1), a = n × f = (1, 0, 0).
Muscle brow()
{
  Muscle m;
  m.name = "Frontalis";
  m.kind = MuscleKind::Sheet;
  m.sheet.origin = Eigen::Vector3f::Zero();
  m.sheet.fibre = -Eigen::Vector3f::UnitY();
  m.sheet.normal = Eigen::Vector3f::UnitZ();
  m.sheet.width = 4;
  m.sheet.length = 6;
  m.sheet.depth = 1;
  m.sheet.falloffAlong = 3;
  m.sheet.falloffAcross = 1;
  return m;
}

using testing::displaced;
using testing::expectNear;

TEST(Sheet, TheKindMakesASheetKernel)
{
  EXPECT_TRUE(std::holds_alternative<SheetKernel>(muscleKernel(brow(), 1.0f)));
}

TEST(Sheet, InTheFullPullAVertexMovesAShareOfItsDistanceFromTheAttachmentEdge)
{
  // (0, -2, 0): s = 2 < Sa, t = 0, w = 0: all weights 1; k = 0.5 pulls by 0.5 × 2 = 1 along -f (up).
  expectNear(displaced(brow(), 0.5f, {0, -2, 0}), {0, -1, 0});
}

TEST(Sheet, TheFallOffAlongTheFibresIsACosine)
{
  // (0, -4.5, 0): s = 4.5, G = cos(π/2 × 1.5/3) = 0.7071068; k = 0.5: 0.5 × 0.7071068 × 4.5 = 1.5909903.
  expectNear(displaced(brow(), 0.5f, {0, -4.5f, 0}), {0, -2.9090097f, 0});
}

TEST(Sheet, TheFallOffAcrossTheFibresIsACosineAndNothingMovesAcross)
{
  // (1.5, -2, 0): |t| = 1.5, G = cos(π/2 × 0.5/1) = 0.7071068; k = 0.5: 0.5 × 0.7071068 × 2 = 0.7071068.
  expectNear(displaced(brow(), 0.5f, {1.5f, -2, 0}), {1.5f, -1.2928932f, 0});
  expectNear(displaced(brow(), 0.5f, {-1.5f, -2, 0}), {-1.5f, -1.2928932f, 0}); // either side alike
}

TEST(Sheet, OffThePlaneTheDepthFadesThePullAndTheDistanceFromThePlaneIsKept)
{
  // (0, -2, 0.5): w = 0.5, cos(π/4) = 0.7071068; k = 0.5: 0.5 × 0.7071068 × 2 = 0.7071068.
  expectNear(displaced(brow(), 0.5f, {0, -2, 0.5f}), {0, -1.2928932f, 0.5f});
}

TEST(Sheet, TheEdgesAndOutsideDoNotMove)
{
  for (const Eigen::Vector3f& p : {
         Eigen::Vector3f(0, 0, 0),   // on the attachment edge, s = 0
         Eigen::Vector3f(1, 1, 0),   // behind it
         Eigen::Vector3f(0, -6, 0),  // the far end, s = L
         Eigen::Vector3f(0, -7, 0),  // beyond it
         Eigen::Vector3f(2, -2, 0),  // a side edge, |t| = W/2
         Eigen::Vector3f(-3, -2, 0), // beyond the other
         Eigen::Vector3f(0, -2, 1),  // |w| = D
         Eigen::Vector3f(0, -2, -2), // behind the sheet, beyond the depth
       })
  {
    EXPECT_EQ(displaced(brow(), 1.0f, p), p) << p.transpose();
  }
}

TEST(Sheet, ZeroContractionMovesNothingNegativePushesAwayAndScaleMultiplies)
{
  const Eigen::Vector3f p(0, -2, 0);
  EXPECT_EQ(displaced(brow(), 0.0f, p), p);
  EXPECT_FALSE(movesAnything(muscleKernel(brow(), 0.0f)));
  expectNear(displaced(brow(), -0.5f, p), {0, -3, 0}); // away from the attachment edge by 1
  Muscle scaled = brow();
  scaled.scale = 2;
  EXPECT_EQ(displaced(scaled, 0.25f, {0.7f, -4, 0.1f}), displaced(brow(), 0.5f, {0.7f, -4, 0.1f}));
}

TEST(Sheet, WithoutFallOffStartsThePullFadesFromTheMiddleAndTheEdge)
{
  Muscle m = brow();
  m.sheet.falloffAlong = 0;
  m.sheet.falloffAcross = 0;
  // (1, -3, 0): G(3; 0, 6) = cos(π/4), G(1; 0, 2) = cos(π/4): 0.5; k = 1: 0.5 × 3 = 1.5.
  expectNear(displaced(m, 1.0f, {1, -3, 0}), {1, -1.5f, 0});
}

TEST(Sheet, DegenerateShapesAreRefusedByNameAndMoveNothing)
{
  struct Case
  {
    const char* what;
    void (*spoil)(SheetShape&);
    const char* field;
    const char* expected;
  };
  const Case cases[] = {
    {"zero width", [](SheetShape& s) { s.width = 0; }, "width", "a width > 0"},
    {"negative length", [](SheetShape& s) { s.length = -1; }, "length", "a length > 0"},
    {"infinite length", [](SheetShape& s) { s.length = INFINITY; }, "length", "a length > 0"},
    {"no depth", [](SheetShape& s) { s.depth = -0.0f; }, "depth", "a depth > 0"},
    {"fall-off past the end", [](SheetShape& s) { s.falloffAlong = 7; }, "falloff_along", "a distance in [0, length]"},
    {"negative fall-off", [](SheetShape& s) { s.falloffAlong = -1; }, "falloff_along", "a distance in [0, length]"},
    {"fall-off past the side", [](SheetShape& s) { s.falloffAcross = 2.5f; }, "falloff_across",
     "a distance in [0, width / 2]"},
    {"zero fibre", [](SheetShape& s) { s.fibre = Eigen::Vector3f::Zero(); }, "fibre", "a non-zero direction"},
    {"zero normal", [](SheetShape& s) { s.normal = Eigen::Vector3f::Zero(); }, "normal", "a non-zero direction"},
    {"fibre along the normal",
     [](SheetShape& s) {
       s.fibre = {0, 0, 2};
     },
     "fibre", "a direction not along the normal"},
  };
  for (const Case& c : cases)
  {
    Muscle m = brow();
    c.spoil(m.sheet);
    const std::optional<MuscleFault> fault = shapeFault(m);
    ASSERT_TRUE(fault) << c.what;
    EXPECT_EQ(fault->field, c.field) << c.what;
    EXPECT_EQ(fault->expected, c.expected) << c.what;
    const Eigen::Vector3f p(0.5f, -2, 0.1f);
    EXPECT_FALSE(movesAnything(muscleKernel(m, 1.0f))) << c.what;
    EXPECT_EQ(displaced(m, 1.0f, p), p) << c.what;
  }
  EXPECT_FALSE(shapeFault(brow()));
}

} // namespace
} // namespace mien::model
