// The rig transfer's lids at the eyes' corners (transfer/LidSweep): the skin ahead of a closing
// lid is pushed along so that the lid, at the turn that closes the source's eyes, does not pass
// through it. The rule on a few vertices worked out by hand; the default head's closing turn is
// its Blink's; and MediaPipe's face, rigged, closes its eyes and makes every other library
// expression without crossing itself (skipped where
// ../shared/data is absent).

#include "model/transfer/LidSweep.h"

#include "model/document/IntersectionCheck.h"
#include "model/formats/ObjFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/KnownTopologies.h"
#include "model/transfer/RigTransfer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace
{

using namespace mien::model;
namespace fs = std::filesystem;

// A vertex on a circle round the x axis (the hinge's), `degrees` round from +y towards +z, the
// way a positive turn goes (d p/dφ = u × (p − c) with u = +x takes +y to +z).
Eigen::Vector3f onCircle(float along, float radius, float degrees)
{
  const float a = degrees * std::numbers::pi_v<float> / 180.0f;
  return {along, radius * std::cos(a), radius * std::sin(a)};
}

TEST(LidSweep, TheSkinAheadOfAClosingLidIsPushedAlongByWhatTheGapLacks)
{
  // v (weight 1) turns towards u, 10° ahead of it on its circle, and w, 30° ahead; far lies on
  // another circle. At a largest turn of 40°, u must turn at least 1 − 10/40 = 0.75, and is pushed
  // to stay ahead at 5% past it, 42°: 1 − 10/42 = 16/21; then w is in the way (16/21 − 20/40 > 0)
  // and turns 16/21 − 20/42 = 2/7; far is not in the way and stays out of the tag.
  Eigen::Matrix3Xf x(3, 4);
  x.col(0) = onCircle(0, 10, 0);
  x.col(1) = onCircle(0, 10, 10);
  x.col(2) = onCircle(0.1f, 10, 30);
  x.col(3) = onCircle(5, 10, 5);
  Eigen::Matrix3Xi t(3, 2);
  t.col(0) = Eigen::Vector3i(0, 1, 2);
  t.col(1) = Eigen::Vector3i(1, 3, 2);
  Face face;
  face.mesh = TriangleMesh(x, t);
  face.rig.leftEyelid = TagRotation{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "lid"};
  face.tags.set(Tag{"lid", {0}, {1.0f}});
  const std::vector<char> skin(4, 1);
  EXPECT_EQ(pushSkinAheadOfLid(face, face.rig.leftEyelid, 40.0f, skin), 2);
  const Tag* tag = face.tags.find("lid");
  ASSERT_EQ(tag->vertices.size(), 3u);
  EXPECT_EQ(tag->weights[0], 1.0f);
  EXPECT_EQ(tag->vertices[1], 1);
  EXPECT_NEAR(tag->weights[1], 16.0f / 21.0f, 1e-4f);
  EXPECT_EQ(tag->vertices[2], 2);
  EXPECT_NEAR(tag->weights[2], 2.0f / 7.0f, 1e-4f);
  // Nothing in the way: nothing changes.
  Face clear = face;
  clear.tags.set(Tag{"lid", {0}, {1.0f}});
  EXPECT_EQ(pushSkinAheadOfLid(clear, clear.rig.leftEyelid, 5.0f, skin), 0);
  EXPECT_EQ(clear.tags.find("lid")->vertices.size(), 1u);
}

TEST(LidSweep, TheDefaultHeadsClosingTurnIsItsBlinks)
{
  const Document doc = defaultDocument();
  const Face& face = doc.face;
  const Eigen::Matrix3Xf& x = face.mesh.restPositions();
  const float closing = closingDegrees(face.rig.leftEyelid, x.col(face.landmarks.find("left_upper_lid")->vertex),
                                       x.col(face.landmarks.find("left_lower_lid")->vertex));
  EXPECT_NEAR(closing, doc.library.find("Blink")->values.at("left_eyelid"), 0.5f);
}

TEST(LidSweep, MediaPipesRiggedFaceClosesItsEyesWithoutCrossings)
{
  const fs::path file = fs::path(MIEN_SHARED_DATA) / "mediapipe" / "canonical_face_model.obj";
  if (!fs::exists(file))
  {
    GTEST_SKIP() << "MediaPipe's face is not beside the checkout (" << file << ")";
  }
  const Face target = meshOnlyFace(readObj(file));
  const auto known = recogniseTopology(target.mesh);
  ASSERT_TRUE(known.has_value());
  const Document source = defaultDocument();
  Document rigged;
  rigged.face = transferRig(source.face, target, known->landmarks, transferOptionsFor(*known));
  rigged.library = source.library;
  const IntersectionCheck check = checkIntersections(rigged);
  // Blink and Wink add 47 and 24 crossing pairs without the skin ahead pushed along (on the
  // default head with its lids' thickness and lining), 18 and 9 with it guarding the closing turn
  // itself, none guarding 5% past it (the pushed skin then stays ahead of the lid rather than
  // landing on it); no other expression any.
  for (const PoseIntersections& pose : check.expressions)
  {
    EXPECT_EQ(pose.fresh(), 0u) << pose.pose;
  }
}

} // namespace
