// The handles and outlines of every muscle kind (model/rig/MuscleShapes.h): where each handle
// sits, what dragging it does to the shape, and that no drag makes a shape the kernels refuse.
#include "model/rig/MuscleShapes.h"
#include "support/MuscleChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace
{

using namespace mien;
using namespace mien::model;
using mien::testing::expectNear;

// A sphincter in the z = 0 plane: lx = 2 along x, ly = 1 along y, depth 0.5.
Muscle sphincter()
{
  Muscle m;
  m.name = "ring";
  m.kind = MuscleKind::Sphincter;
  m.sphincter.centre = {1, 2, 3};
  m.sphincter.axis = {1, 0, 0};
  m.sphincter.normal = {0, 0, 1};
  m.sphincter.semiAxisX = 2;
  m.sphincter.semiAxisY = 1;
  m.sphincter.depth = 0.5f;
  return m;
}

// A sheet in the z = 0 plane: fibres along +y from (0, 0, 0), 4 long, 2 wide (a = n × f = -x).
Muscle sheet()
{
  Muscle m;
  m.name = "sheet";
  m.kind = MuscleKind::Sheet;
  m.sheet.origin = {0, 0, 0};
  m.sheet.fibre = {0, 1, 0};
  m.sheet.normal = {0, 0, 1};
  m.sheet.width = 2;
  m.sheet.length = 4;
  m.sheet.depth = 1;
  m.sheet.falloffAlong = 2;
  m.sheet.falloffAcross = 0.5f;
  return m;
}

Eigen::Vector3f handleAt(const Muscle& m, MuscleHandle role)
{
  for (const MuscleHandlePoint& h : muscleHandles(m))
  {
    if (h.role == role)
    {
      return h.position;
    }
  }
  ADD_FAILURE() << "no handle " << muscleHandleName(role);
  return Eigen::Vector3f::Zero();
}

TEST(MuscleShapes, EachKindHasItsHandlesWhereItsShapeIs)
{
  Muscle linear;
  linear.head = {1, 1, 1};
  linear.tail = {2, 2, 2};
  ASSERT_EQ(muscleHandles(linear).size(), 2u);
  expectNear(handleAt(linear, MuscleHandle::Head), {1, 1, 1});
  expectNear(handleAt(linear, MuscleHandle::Tail), {2, 2, 2});

  ASSERT_EQ(muscleHandles(sphincter()).size(), 3u);
  expectNear(handleAt(sphincter(), MuscleHandle::Centre), {1, 2, 3});
  expectNear(handleAt(sphincter(), MuscleHandle::AxisX), {3, 2, 3});
  expectNear(handleAt(sphincter(), MuscleHandle::AxisY), {1, 3, 3}); // v = n × u = +y

  ASSERT_EQ(muscleHandles(sheet()).size(), 6u);
  expectNear(handleAt(sheet(), MuscleHandle::Origin), {0, 0, 0});
  expectNear(handleAt(sheet(), MuscleHandle::FibreEnd), {0, 4, 0});
  expectNear(handleAt(sheet(), MuscleHandle::NearCornerMinus), {1, 0, 0}); // a = n × f = -x
  expectNear(handleAt(sheet(), MuscleHandle::NearCornerPlus), {-1, 0, 0});
  expectNear(handleAt(sheet(), MuscleHandle::FarCornerMinus), {1, 4, 0});
  expectNear(handleAt(sheet(), MuscleHandle::FarCornerPlus), {-1, 4, 0});
}

TEST(MuscleShapes, DraggingASphinctersHandlesMovesTurnsAndStretchesIt)
{
  const Muscle moved = withHandleMoved(sphincter(), MuscleHandle::Centre, {0, 0, 0});
  expectNear(moved.sphincter.centre, {0, 0, 0});
  EXPECT_EQ(moved.sphincter.semiAxisX, 2.0f);

  // The x axis turns to the handle, in the ellipse's plane (the handle's height off it is dropped).
  const Muscle turned = withHandleMoved(sphincter(), MuscleHandle::AxisX, {1, 5, 7});
  EXPECT_NEAR(turned.sphincter.semiAxisX, 3.0f, 1e-6f);
  expectNear(turned.sphincter.axis, {0, 1, 0});
  expectNear(handleAt(turned, MuscleHandle::AxisX), {1, 5, 3});
  expectNear(handleAt(turned, MuscleHandle::AxisY), {0, 2, 3}); // v turned with u: n × y = -x
  EXPECT_EQ(turned.sphincter.semiAxisY, 1.0f);

  // The y handle sets ly alone, from its distance along v.
  const Muscle taller = withHandleMoved(sphincter(), MuscleHandle::AxisY, {4, -1.5f, 9});
  EXPECT_NEAR(taller.sphincter.semiAxisY, 3.5f, 1e-6f);
  EXPECT_EQ(taller.sphincter.semiAxisX, 2.0f);
  expectNear(taller.sphincter.axis, {1, 0, 0});
}

TEST(MuscleShapes, DraggingASheetsHandlesSetsItsDirectionLengthAndWidth)
{
  const Muscle longer = withHandleMoved(sheet(), MuscleHandle::FibreEnd, {0, 0, 8});
  // Along the normal only: no direction in the plane, so nothing changes.
  EXPECT_EQ(longer, sheet());

  const Muscle turned = withHandleMoved(sheet(), MuscleHandle::FibreEnd, {8, 0, 3});
  expectNear(turned.sheet.fibre, {1, 0, 0});
  EXPECT_NEAR(turned.sheet.length, 8.0f, 1e-6f);
  EXPECT_NEAR(turned.sheet.falloffAlong, 4.0f, 1e-6f); // scaled with the length: half of it still
  EXPECT_EQ(turned.sheet.width, 2.0f);

  const Muscle wider = withHandleMoved(sheet(), MuscleHandle::NearCornerPlus, {-3, 1, 0});
  EXPECT_NEAR(wider.sheet.width, 6.0f, 1e-6f);
  EXPECT_NEAR(wider.sheet.falloffAcross, 1.5f, 1e-6f);
  EXPECT_EQ(wider.sheet.length, 4.0f);

  const Muscle corner = withHandleMoved(sheet(), MuscleHandle::FarCornerMinus, {0.5f, 3, 0});
  EXPECT_NEAR(corner.sheet.width, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.sheet.length, 3.0f, 1e-6f);
  EXPECT_FALSE(shapeFault(corner));
}

TEST(MuscleShapes, NoDragMakesAShapeTheKernelsRefuse)
{
  // Onto the centre, the origin, behind the attachment edge, at infinity: the extent stays.
  const std::vector<std::pair<MuscleHandle, Eigen::Vector3f>> drags{
    {MuscleHandle::AxisX, {1, 2, 3}},
    {MuscleHandle::AxisX, {1, 2, 50}},
    {MuscleHandle::AxisY, {7, 2, 3}},
    {MuscleHandle::AxisY, {1, std::numeric_limits<float>::infinity(), 3}},
  };
  for (const auto& [handle, at] : drags)
  {
    const Muscle m = withHandleMoved(sphincter(), handle, at);
    EXPECT_FALSE(shapeFault(m)) << muscleHandleName(handle);
    EXPECT_EQ(m, sphincter()) << muscleHandleName(handle);
  }
  const std::vector<std::pair<MuscleHandle, Eigen::Vector3f>> sheetDrags{
    {MuscleHandle::FibreEnd, {0, 0, 0}},
    {MuscleHandle::NearCornerMinus, {0, 5, 0}},
    {MuscleHandle::FarCornerPlus, {0, -3, 0}}, // behind the edge: the width is 0 too
    {MuscleHandle::FarCornerPlus, {1e-9f, 1e-9f, 0}},
  };
  for (const auto& [handle, at] : sheetDrags)
  {
    const Muscle m = withHandleMoved(sheet(), handle, at);
    EXPECT_FALSE(shapeFault(m)) << muscleHandleName(handle);
    EXPECT_EQ(m, sheet()) << muscleHandleName(handle);
  }
  // A handle of another kind changes nothing.
  EXPECT_EQ(withHandleMoved(sheet(), MuscleHandle::AxisX, {5, 5, 5}), sheet());
  EXPECT_EQ(withHandleMoved(sphincter(), MuscleHandle::Head, {5, 5, 5}), sphincter());
}

TEST(MuscleShapes, OutlinesLieOnTheShapes)
{
  const MuscleOutline ring = muscleOutline(sphincter(), 32);
  ASSERT_EQ(ring.rims.size(), 1u);
  ASSERT_EQ(ring.rims[0].size(), 33u); // closed: the first point again
  for (const Eigen::Vector3f& p : ring.rims[0])
  {
    const float x = (p.x() - 1) / 2;
    const float y = (p.y() - 2) / 1;
    EXPECT_NEAR(x * x + y * y, 1.0f, 1e-5f); // r = 1: the rim
    EXPECT_NEAR(p.z(), 3.0f, 1e-6f);
  }
  EXPECT_EQ(ring.fibres.size(), 8u);
  for (const auto& spoke : ring.fibres) // inward, towards the centre
  {
    EXPECT_LT((spoke[1] - sphincter().sphincter.centre).norm(), (spoke[0] - sphincter().sphincter.centre).norm());
  }
  ASSERT_EQ(ring.falloffs.size(), 2u); // the depth slab's two faces
  EXPECT_NEAR(ring.falloffs[0][0].z(), 2.5f, 1e-6f);
  EXPECT_NEAR(ring.falloffs[1][0].z(), 3.5f, 1e-6f);

  const MuscleOutline rectangle = muscleOutline(sheet(), 64, 5);
  ASSERT_EQ(rectangle.rims.size(), 1u);
  ASSERT_EQ(rectangle.rims[0].size(), 5u);
  expectNear(rectangle.rims[0].front(), rectangle.rims[0].back());
  ASSERT_EQ(rectangle.fibres.size(), 5u);
  for (const auto& fibre : rectangle.fibres) // along +y, the whole length, inside the width
  {
    EXPECT_NEAR(fibre[1].y() - fibre[0].y(), 4.0f, 1e-6f);
    EXPECT_LT(std::fabs(fibre[0].x()), 1.0f);
  }
  EXPECT_EQ(rectangle.falloffs.size(), 3u); // across at 2 along; along at ±0.5 across

  Muscle refused = sheet();
  refused.sheet.width = 0;
  EXPECT_TRUE(muscleOutline(refused).rims.empty());
  EXPECT_EQ(muscleHandles(refused).size(), 1u); // the origin, to drag it out of the way
}

} // namespace
