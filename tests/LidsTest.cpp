// The default head's lids (core/model/generator/Lids.cpp): an upper margin with a thickness,
// a crease above the upper lid, a dark lash line, a lining that closes the eyes' corners, and
// upper lids that follow the gaze's pitch in the pose, and lashes that close with them.

#include "model/generator/Lids.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mien::model
{
namespace
{

const MeshPart* findPart(const Face& face, const std::string& name)
{
  for (const MeshPart& part : face.parts)
  {
    if (part.name == name)
    {
      return &part;
    }
  }
  return nullptr;
}

// The left eye's upper rim in the middle: the lowest vertex of full weight in the lid's tag within
// 2 of the eye's vertical through its centre.
int upperLidMiddle(const Face& face)
{
  const Tag* tag = face.tags.find(tagnames::leftEyelid);
  const Eigen::Vector3f centre = face.rig.leftEyeCentre;
  int best = -1;
  float lowest = 1e9f;
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    const Eigen::Vector3f p = face.mesh.restPositions().col(tag->vertices[i]);
    if (tag->weights[i] > 0.999f && std::fabs(p.x() - centre.x()) < 2.0f && p.y() < lowest)
    {
      lowest = p.y();
      best = tag->vertices[i];
    }
  }
  return best;
}

// The vertices of a part's triangles, ascending.
std::vector<int> partVertices(const Face& face, const std::string& name)
{
  std::vector<int> vertices;
  if (const MeshPart* part = findPart(face, name))
  {
    for (int t : part->triangles)
    {
      for (int c = 0; c < 3; ++c)
      {
        vertices.push_back(face.mesh.triangles()(c, t));
      }
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

PosedFace pose(const Document& doc, std::initializer_list<std::pair<const char*, float>> values)
{
  const PrimitiveSet set = doc.buildPrimitives();
  PrimitiveValues v = set.defaults();
  for (const auto& [name, value] : values)
  {
    v[static_cast<size_t>(*set.find(name))] = value;
  }
  PosedFace posed;
  PoseEvaluator(doc.face).evaluate(v, posed);
  return posed;
}

TEST(Lids, UpperLidsFollowTheGazesPitch)
{
  const Document doc = defaultDocument({.triangles = 8000});
  ASSERT_GT(doc.face.rig.lidsFollowGaze, 0.2f);
  ASSERT_LT(doc.face.rig.lidsFollowGaze, 0.7f);
  const int lid = upperLidMiddle(doc.face);
  ASSERT_GE(lid, 0);
  const float rest = doc.face.mesh.restPositions()(1, lid);
  const float up = pose(doc, {{"left_eye_x", -25.0f}}).positions(1, lid);
  const float down = pose(doc, {{"left_eye_x", 20.0f}}).positions(1, lid);
  EXPECT_GT(up - rest, 1.0f) << "the lid rises when the eye looks up";
  EXPECT_LT(down - rest, -1.0f) << "and falls when it looks down";
  // It is the lid primitive moved by the fraction of the pitch, in both evaluation paths.
  const float follow = doc.face.rig.lidsFollowGaze;
  const PosedFace byGaze = pose(doc, {{"left_eye_x", -25.0f}, {"left_eyelid", 10.0f}});
  Document still = doc;
  still.face.rig.lidsFollowGaze = 0.0f;
  const PosedFace byLid = pose(still, {{"left_eye_x", -25.0f}, {"left_eyelid", 10.0f - 25.0f * follow}});
  EXPECT_TRUE(byGaze.positions.isApprox(byLid.positions, 1e-5f));
  const PrimitiveSet set = doc.buildPrimitives();
  PrimitiveValues v = set.defaults();
  v[static_cast<size_t>(*set.find("left_eye_x"))] = -25.0f;
  PosedFace reference;
  PoseEvaluator::evaluateReference(doc.face, v, reference);
  EXPECT_NEAR(reference.positions(1, lid), up, 1e-3f);
  // The right lid does not move with the left eye.
  const Eigen::Vector3f rightCentre = doc.face.rig.rightEyeCentre;
  const PosedFace posed = pose(doc, {{"left_eye_x", -25.0f}});
  for (int i = 0; i < doc.face.mesh.vertexCount(); ++i)
  {
    if ((doc.face.mesh.restPositions().col(i) - rightCentre).norm() < 20.0f)
    {
      ASSERT_TRUE(posed.positions.col(i).isApprox(doc.face.mesh.restPositions().col(i), 1e-5f)) << i;
    }
  }
}

TEST(Lids, TheFollowIsSavedWithTheRig)
{
  const Document doc = defaultDocument({.triangles = 2000});
  const LoadedProject loaded = parseProject(projectToText(doc), "lids", {});
  EXPECT_EQ(loaded.document.face.rig.lidsFollowGaze, doc.face.rig.lidsFollowGaze);
  EXPECT_NE(projectToText(doc).find("gaze_follow"), std::string::npos);
  Document still = doc;
  still.face.rig.lidsFollowGaze = 0.0f;
  EXPECT_EQ(projectToText(still).find("gaze_follow"), std::string::npos) << "left out when the lids keep still";
}

TEST(Lids, HaveAMarginACreaseAndALashLine)
{
  const Face face = defaultDocument({.triangles = 30000}).face;
  const Eigen::Vector3f centre = face.rig.leftEyeCentre;
  const float ball = (face.leftEye.restPositions().colwise() - centre).colwise().norm().minCoeff();
  const int lid = upperLidMiddle(face);
  ASSERT_GE(lid, 0);
  // The rim is the lowest full-weight vertex, off the eyeball; the lid's skin a little above it
  // stands proud of it (the margin's thickness).
  const Eigen::Vector3f rim = face.mesh.restPositions().col(lid);
  const float rimDistance = std::hypot(rim.y() - centre.y(), rim.z() - centre.z());
  EXPECT_GT(rimDistance, ball + 1.0f);
  EXPECT_LT(rimDistance, ball + 2.5f);
  float skinAbove = 0;
  for (int v : partVertices(face, "skin"))
  {
    const Eigen::Vector3f p = face.mesh.restPositions().col(v);
    if (std::fabs(p.x() - centre.x()) < 2.0f && p.z() > centre.z())
    {
      const float above = p.y() - rim.y();
      if (above > 1.5f && above < 4.0f)
      {
        skinAbove = std::max(skinAbove, std::hypot(p.y() - centre.y(), p.z() - centre.z()));
      }
    }
  }
  EXPECT_GT(skinAbove - rimDistance, 0.5f) << "the margin has a thickness";
  // The lash line: the upper rim is dark, the lid's skin above it is not.
  const float lashLuminance = face.skinColours.col(lid).mean();
  EXPECT_LT(lashLuminance, 0.3f);
  EXPECT_GT(face.skinColours.col(lid).maxCoeff(), 0.0f);
}

TEST(Lids, TheCreaseIsAGrooveAboveTheUpperLidAndAFoldAboveIt)
{
  const HeadParameters parameters;
  const detail::HeadBuilder h(parameters);
  const detail::EyeFit fit{0.0f, h.eyeHalfWidth_ + 3.0f, h.eyeRadius_ + 1.8f, h.eyeRadius_ + 1.0f};
  // The offset shapeLid gives the skin above the middle of the upper rim, by height above it.
  float deepest = 0;
  float deepestAt = 0;
  float proudest = 0;
  for (float above = 0.25f; above < 12.0f; above += 0.25f)
  {
    Eigen::Vector3f p(h.eyeX_, h.eyeUp_ + above, 10.0f);
    detail::shapeLid(h, fit, 1.0f, 0.0f, p.y(), false, p);
    const float offset = p.z() - 10.0f;
    if (offset < deepest)
    {
      deepest = offset;
      deepestAt = above;
    }
    proudest = std::max(proudest, offset);
  }
  EXPECT_LT(deepest, -0.6f);
  EXPECT_GT(deepestAt, 3.0f);
  EXPECT_LT(deepestAt, 6.0f);
  EXPECT_GT(proudest, 0.1f) << "the fold above it";
  // Not at the corners, and not on the lower lid.
  Eigen::Vector3f corner(h.eyeX_ + h.eyeHalfWidth_, 3.6f, 10.0f);
  detail::shapeLid(h, fit, 1.0f, h.eyeHalfWidth_, 3.6f, false, corner);
  EXPECT_FLOAT_EQ(corner.z(), 10.0f);
  Eigen::Vector3f lower(h.eyeX_, -h.eyeDown_ - 3.6f, 10.0f);
  detail::shapeLid(h, fit, 1.0f, 0.0f, lower.y(), false, lower);
  EXPECT_FLOAT_EQ(lower.z(), 10.0f);
}

TEST(Lids, ALiningClosesTheCornersBehindTheMarginsAndInsideTheBall)
{
  const Face face = defaultDocument({.triangles = 30000}).face;
  const MeshPart* lining = findPart(face, "conjunctiva");
  ASSERT_NE(lining, nullptr);
  EXPECT_TRUE(lining->muscles) << "it follows the lids' skin under the muscles";
  const Eigen::Vector3f centre = face.rig.leftEyeCentre;
  const float ball = (face.leftEye.restPositions().colwise() - centre).colwise().norm().minCoeff();
  float outerMost = 0;
  float innerMost = 0;
  int insideBall = 0;
  int inFront = 0;
  for (int t : lining->triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3f p = face.mesh.restPositions().col(face.mesh.triangles()(c, t));
      if (p.x() < 0)
      {
        continue;
      }
      const float dx = p.x() - centre.x();
      outerMost = std::max(outerMost, dx);
      innerMost = std::min(innerMost, dx);
      const float r = (p - centre).norm();
      // Where the ball is in front, the lining is inside it; elsewhere it is in front of the eye's
      // centre (no hole into the head).
      if (std::fabs(dx) < 0.8f * ball)
      {
        insideBall += r < ball ? 1 : 0;
        inFront += r < ball ? 0 : 1;
      }
      else
      {
        EXPECT_GT(p.z(), centre.z() + 2.0f);
      }
    }
  }
  EXPECT_EQ(inFront, 0);
  EXPECT_GT(insideBall, 0);
  // It reaches both corners, past the ball's sides.
  EXPECT_GT(outerMost, ball + 2.0f);
  EXPECT_LT(innerMost, -ball - 2.0f);
}

// The lashes: their own part, rooted on the upper margins, each vertex in its side's eyelid tag
// with the rim's weight, so they turn with the lid: up and out at rest, down with it at Blink.
TEST(Lids, LashesRideOnTheUpperMarginsAndCloseWithTheLids)
{
  const Document doc = defaultDocument({.triangles = 30000});
  const Face& face = doc.face;
  const MeshPart* part = findPart(face, "lashes");
  ASSERT_NE(part, nullptr);
  EXPECT_TRUE(part->muscles) << "they stay on the lid's skin as the muscles move it";
  const std::vector<int> lashes = partVertices(face, "lashes");
  ASSERT_GT(lashes.size(), 200u);
  const Tag* left = face.tags.find(tagnames::leftEyelid);
  const Tag* right = face.tags.find(tagnames::rightEyelid);
  const auto weightIn = [](const Tag* tag, int v) {
    const auto it = std::find(tag->vertices.begin(), tag->vertices.end(), v);
    return it == tag->vertices.end() ? 0.0f : tag->weights[static_cast<size_t>(it - tag->vertices.begin())];
  };
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  int middle = 0;
  for (int v : lashes)
  {
    const Eigen::Vector3f p = rest.col(v);
    const bool onLeft = p.x() > 0;
    const Eigen::Vector3f centre = onLeft ? face.rig.leftEyeCentre : face.rig.rightEyeCentre;
    EXPECT_GT(weightIn(onLeft ? left : right, v), 0.3f) << "lash vertex " << v;
    EXPECT_EQ(weightIn(onLeft ? right : left, v), 0.0f) << "lash vertex " << v;
    EXPECT_GT(p.z(), centre.z()) << "in front of the eye";
    EXPECT_GT(p.y(), centre.y() + 1.0f) << "on the upper lid";
    middle += std::fabs(p.x() - centre.x()) < 3.0f ? 1 : 0;
  }
  EXPECT_GT(middle, 20) << "lashes along the middle of the lid";
  // At Blink the lashes go down with the lid, most in the middle of the eye.
  const PrimitiveSet set = doc.buildPrimitives();
  PosedFace blink;
  PoseEvaluator(face).evaluate(toValues(*doc.library.find("Blink"), set), blink);
  float drop = 0.0f;
  for (int v : lashes)
  {
    drop += rest(1, v) - blink.positions(1, v);
  }
  EXPECT_GT(drop / static_cast<float>(lashes.size()), 4.0f);
}

} // namespace
} // namespace mien::model
