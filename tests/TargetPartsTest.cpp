// The mesh graph (neighbours, pieces, distances over the surface), the lips told apart over the
// surface, and what the rig transfer makes of a target's own parts: the part ranges a known
// topology gives and its own eyeballs (model/mesh/MeshGraph.h, model/transfer/MouthSides.h,
// model/transfer/TargetParts.h).

#include "model/transfer/TargetParts.h"
#include "model/document/IntersectionCheck.h"
#include "model/formats/ObjFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/HeadGenerator.h"
#include "model/generator/KnownTopologies.h"
#include "model/mesh/MeshGraph.h"
#include "model/pose/PoseEvaluator.h"
#include "model/transfer/LandmarkGuess.h"
#include "model/transfer/MouthSides.h"
#include "model/transfer/RigTransfer.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;

// ICT-FaceKit's head in ../shared/data (absent on a user's machine: the tests that read it skip).
fs::path ictHeadPath()
{
  return fs::path(MIEN_SHARED_DATA) / "ict-facekit" / "generic_neutral_mesh.obj";
}

// A strip of n x 2 vertices (squares of side 1 split into two triangles), optionally with the
// squares from `gapFrom` to `gapTo` left out.
TriangleMesh strip(int n, int gapFrom = -1, int gapTo = -1)
{
  Eigen::Matrix3Xf x(3, 2 * n);
  for (int i = 0; i < n; ++i)
  {
    x.col(2 * i) = Eigen::Vector3f(static_cast<float>(i), 0, 0);
    x.col(2 * i + 1) = Eigen::Vector3f(static_cast<float>(i), 1, 0);
  }
  std::vector<Eigen::Vector3i> tris;
  for (int i = 0; i + 1 < n; ++i)
  {
    if (i >= gapFrom && i < gapTo)
    {
      continue;
    }
    tris.emplace_back(2 * i, 2 * i + 2, 2 * i + 3);
    tris.emplace_back(2 * i, 2 * i + 3, 2 * i + 1);
  }
  Eigen::Matrix3Xi t(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t i = 0; i < tris.size(); ++i)
  {
    t.col(static_cast<Eigen::Index>(i)) = tris[i];
  }
  return TriangleMesh(std::move(x), std::move(t));
}

TEST(MeshGraph, NeighboursPiecesAndDistancesAlongTheEdges)
{
  const TriangleMesh mesh = strip(5);
  const auto around = vertexNeighbours(mesh);
  EXPECT_EQ(around[0], (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(around[9], (std::vector<int>{6, 7, 8}));
  // From vertex 0 along the bottom edge: 1 per square; to the far top corner, the diagonals.
  const std::vector<float> d = edgeDistances(mesh, around, {0});
  EXPECT_FLOAT_EQ(d[8], 4.0f);
  EXPECT_NEAR(d[9], 3.0f + std::numbers::sqrt2_v<float>, 1e-5f);
  EXPECT_FLOAT_EQ(d[1], 1.0f);
  // Bounded: nothing past the limit is reached; a wall of disallowed vertices stops the paths.
  const std::vector<float> near = edgeDistances(mesh, around, {0}, {}, 2.5f);
  EXPECT_TRUE(std::isinf(near[8]));
  EXPECT_FLOAT_EQ(near[4], 2.0f);
  std::vector<char> allowed(10, 1);
  allowed[4] = allowed[5] = 0;
  EXPECT_TRUE(std::isinf(edgeDistances(mesh, around, {0}, allowed)[6]));
  // A gap in the triangles makes two pieces, and no path crosses it.
  const TriangleMesh cut = strip(6, 2, 3);
  std::vector<int> all(static_cast<size_t>(cut.triangleCount()));
  std::iota(all.begin(), all.end(), 0);
  const auto pieces = connectedPieces(cut, all);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0], (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(std::isinf(edgeDistances(cut, vertexNeighbours(cut), {0})[11]));
}

TEST(TargetParts, ASphereFitFindsTheCentreAndRadiusAndRefusesAPlane)
{
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3f centre(3.0f, -2.0f, 7.5f);
  for (int i = 0; i < 40; ++i)
  {
    const float a = 0.37f * static_cast<float>(i), b = 0.11f * static_cast<float>(i) - 2.0f;
    points.push_back(centre +
                     1.25f * Eigen::Vector3f(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)));
  }
  const auto [c, r] = fitSphere(points);
  EXPECT_LT((c - centre).norm(), 1e-4f);
  EXPECT_NEAR(r, 1.25f, 1e-4f);
  for (Eigen::Vector3f& p : points)
  {
    p.z() = 0.0f;
  }
  EXPECT_EQ(fitSphere(points).second, 0.0f);
  EXPECT_EQ(fitSphere({Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX()}).second, 0.0f);
}

// A UV sphere's vertices and triangles appended to `x` and `tris`.
void addSphere(const Eigen::Vector3f& centre, float radius, std::vector<Eigen::Vector3f>& x,
               std::vector<Eigen::Vector3i>& tris)
{
  const int rings = 8, segments = 12, first = static_cast<int>(x.size());
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const float a = std::numbers::pi_v<float> * static_cast<float>(i) / rings;
      const float b = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / segments;
      x.push_back(centre + radius * Eigen::Vector3f(std::sin(a) * std::cos(b), std::cos(a), std::sin(a) * std::sin(b)));
    }
  }
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const int a = first + i * segments + j, b = first + i * segments + (j + 1) % segments;
      tris.emplace_back(a, a + segments, b + segments);
      tris.emplace_back(a, b + segments, b);
    }
  }
}

TEST(TargetParts, TheTargetsOwnEyeballsBecomeTheRigsEyes)
{
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3i> tris;
  const Eigen::Vector3f left(3.1f, 3.6f, 8.0f), right(-3.1f, 3.6f, 8.0f);
  addSphere(Eigen::Vector3f(0, 0, 0), 8.0f, points, tris); // the head
  const int skinTriangles = static_cast<int>(tris.size());
  addSphere(left, 1.2f, points, tris);
  addSphere(right, 1.2f, points, tris);
  Eigen::Matrix3Xf x(3, static_cast<Eigen::Index>(points.size()));
  Eigen::Matrix3Xi t(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    x.col(static_cast<Eigen::Index>(i)) = points[i];
  }
  for (size_t i = 0; i < tris.size(); ++i)
  {
    t.col(static_cast<Eigen::Index>(i)) = tris[i];
  }
  Face face;
  face.mesh = TriangleMesh(std::move(x), std::move(t));
  MeshPart skin{"Skin", {}, std::nullopt, true, false}, eyes{"Eyeballs", {}, std::nullopt, true, false};
  for (int i = 0; i < face.mesh.triangleCount(); ++i)
  {
    (i < skinTriangles ? skin : eyes).triangles.push_back(i);
  }
  face.parts = {skin, eyes};
  // Where the warp put the source's eyes: near, not at, the target's.
  face.rig.leftEyeCentre = left + Eigen::Vector3f(0.2f, -0.1f, -0.3f);
  face.rig.rightEyeCentre = right + Eigen::Vector3f(-0.2f, 0.1f, -0.3f);
  face.rig.leftEyelid.pivot = face.rig.leftEyeCentre;
  const std::vector<std::string> notes = adoptEyeballParts(face, 3.0f);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("target's own"), std::string::npos) << notes[0];
  EXPECT_LT((face.rig.leftEyeCentre - left).norm(), 1e-3f);
  EXPECT_LT((face.rig.rightEyeCentre - right).norm(), 1e-3f);
  EXPECT_LT((face.rig.leftEyelid.pivot - left).norm(), 1e-3f); // the lid pivot moved with its eye
  EXPECT_EQ(face.leftEye.vertexCount(), 9 * 12);
  EXPECT_EQ(face.leftEye.triangleCount(), 8 * 12 * 2);
  EXPECT_GT(face.leftEye.restPositions().row(0).minCoeff(), 0.0f); // the subject's left is +x
  EXPECT_LT(face.rightEye.restPositions().row(0).maxCoeff(), 0.0f);
  EXPECT_TRUE(face.parts[1].hidden);
  EXPECT_FALSE(face.parts[0].hidden);
  // Out of reach of the carried centres, nothing is taken.
  Face far = face;
  far.parts[1].hidden = false;
  far.leftEye = far.rightEye = TriangleMesh();
  far.rig.leftEyeCentre += Eigen::Vector3f(0, 10, 0);
  far.rig.rightEyeCentre += Eigen::Vector3f(0, 10, 0);
  EXPECT_TRUE(adoptEyeballParts(far, 3.0f).empty());
  EXPECT_TRUE(far.leftEye.empty());
  EXPECT_FALSE(far.parts[1].hidden);
}

TEST(TargetParts, ARangeInsideAnOuterPartBecomesItsOwnPart)
{
  Face face;
  face.mesh = strip(8);
  MeshPart skin{"Face", {}, Eigen::Vector3f(1, 0.5f, 0.5f), true, false};
  MeshPart teeth{"Teeth", {}, std::nullopt, true, false};
  for (int i = 0; i < face.mesh.triangleCount(); ++i)
  {
    (i < 10 ? skin : teeth).triangles.push_back(i);
  }
  face.parts = {skin, teeth};
  // Squares 2 and 3 use vertices 4..9: their four triangles become the socket.
  const auto notes = carvePartRanges(face, {{"left_eye_socket", {4, 9}},
                                            {"all_teeth", {10, 15}},     // the whole of Teeth: no change
                                            {"across", {8, 13}},         // over two parts: no change
                                            {"upper_teeth", {12, 15}}}); // inside an inner part: no change
  ASSERT_EQ(notes.size(), 1u);
  ASSERT_EQ(face.parts.size(), 3u);
  EXPECT_EQ(face.parts[2].name, "left_eye_socket");
  EXPECT_EQ(face.parts[2].triangles, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(face.parts[2].colour, skin.colour); // a mouth's would be its lining's dark red
  EXPECT_EQ(face.parts[0].triangles, (std::vector<int>{0, 1, 2, 3, 8, 9}));
  EXPECT_EQ(face.parts[1].triangles.size(), 4u);
}

TEST(TargetParts, TheLidsReachOneRingIntoTheEyeSocketsAtHalfWeight)
{
  // Four squares: the skin's two (vertices 0..5), the socket's two (4..9), joined along 4-5, the
  // lid's margin. The lid takes 2 and 3 fully and the margin at 0.8; the socket's next ring (6, 7)
  // gets half of that, and the ring beyond it (8, 9) nothing.
  Face face;
  face.mesh = strip(5);
  face.parts = {{"Face", {0, 1, 2, 3}, std::nullopt, true, false},
                {"left_eye_socket", {4, 5, 6, 7}, std::nullopt, true, false}};
  face.tags.set(Tag{face.rig.leftEyelid.tag, {2, 3, 4, 5}, {1.0f, 1.0f, 0.8f, 0.8f}});
  Face withoutSockets = face;
  withoutSockets.parts = {{"Face", {0, 1, 2, 3, 4, 5, 6, 7}, std::nullopt, true, false}};
  EXPECT_EQ(carryLidsIntoEyeSockets(withoutSockets), 0);
  EXPECT_EQ(withoutSockets.tags, face.tags);
  EXPECT_EQ(carryLidsIntoEyeSockets(face), 2);
  const Tag* lid = face.tags.find(face.rig.leftEyelid.tag);
  ASSERT_NE(lid, nullptr);
  EXPECT_EQ(lid->vertices, (std::vector<int>{2, 3, 4, 5, 6, 7}));
  EXPECT_FLOAT_EQ(lid->weights[4], 0.4f);
  EXPECT_FLOAT_EQ(lid->weights[5], 0.4f);
}

TEST(TargetParts, AClosedOpeningIsCutOpenAndAnOpenOneIsLeft)
{
  Face face;
  face.mesh = strip(4); // three squares; the middle one (vertices 2, 3, 5, 4) stands for a closed mouth
  face.parts = {{"Face", {0, 1, 2, 3, 4, 5}, std::nullopt, true, false}};
  const std::vector<Opening> mouth{{"mouth", {2, 4, 5, 3}}};
  const auto notes = cutOpenings(face, mouth);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("2 triangles"), std::string::npos) << notes[0];
  EXPECT_EQ(face.mesh.triangleCount(), 4);
  EXPECT_EQ(face.mesh.vertexCount(), 8); // the vertices stay, in their order
  EXPECT_EQ(face.parts[0].triangles, (std::vector<int>{0, 1, 2, 3}));
  // The two sides of the opening are no longer joined across it (in this strip, not at all).
  EXPECT_TRUE(std::isinf(edgeDistances(face.mesh, vertexNeighbours(face.mesh), {2})[4]));
  // Open now: a second cut changes nothing.
  EXPECT_TRUE(cutOpenings(face, mouth).empty());
  EXPECT_EQ(face.mesh.triangleCount(), 4);
}

TEST(MouthSides, EachLipIsItsOwnSideToTheCornersAndTheRestIsNeither)
{
  const Face head = generateHead({.triangles = 8000});
  const std::vector<int> outer = outerTriangles(head);
  const std::vector<char> outerVertex = verticesOf(head.mesh, outer);
  const std::vector<MouthSide> sides = mouthSides(head.mesh, outerVertex, vertexNeighbours(head.mesh), head.landmarks);
  const Eigen::Matrix3Xf& x = head.mesh.restPositions();
  const auto at = [&](const char* name) { return landmarkPosition(*head.landmarks.find(name), x); };
  const auto sideOf = [&](const char* name) { return sides[static_cast<size_t>(head.landmarks.find(name)->vertex)]; };
  EXPECT_EQ(sideOf("upper_lip_outer"), MouthSide::Upper);
  EXPECT_EQ(sideOf("lower_lip_outer"), MouthSide::Lower);
  EXPECT_EQ(sideOf("nasion"), MouthSide::Neither);
  // Near the corners the lips are still told apart by their height about the mouth line.
  const float halfWidth = 0.5f * (at("left_mouth_corner") - at("right_mouth_corner")).norm();
  const float mouthY = at("left_mouth_corner").y();
  int upper = 0, lower = 0, wrong = 0;
  for (int v = 0; v < head.mesh.vertexCount(); ++v)
  {
    const float ax = std::fabs(x(0, v)), dy = x(1, v) - mouthY;
    if (!outerVertex[static_cast<size_t>(v)] || ax < 0.6f * halfWidth || ax > 0.85f * halfWidth ||
        std::fabs(dy) < 0.02f * halfWidth || std::fabs(dy) > 0.3f * halfWidth || x(2, v) < at("left_mouth_corner").z())
    {
      continue;
    }
    const MouthSide s = sides[static_cast<size_t>(v)];
    upper += s == MouthSide::Upper;
    lower += s == MouthSide::Lower;
    wrong += (dy > 0) != (s == MouthSide::Upper);
  }
  EXPECT_GT(upper, 4);
  EXPECT_GT(lower, 4);
  EXPECT_EQ(wrong, 0);
  // Without the lips' landmarks, nothing is told.
  const std::vector<MouthSide> none = mouthSides(head.mesh, outerVertex, vertexNeighbours(head.mesh), Landmarks());
  EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](MouthSide s) { return s == MouthSide::Neither; }));
}

// The vertices of a posed eye that nothing of the drawn skin covers, seen from the front (+z):
// those with no skin triangle over them nearer the viewer.
int uncoveredEyeVertices(const Face& face, const PosedFace& posed, const Eigen::Matrix3Xf& eye)
{
  std::vector<char> drawn(static_cast<size_t>(face.mesh.triangleCount()), 1);
  for (const MeshPart& part : face.parts)
  {
    for (const int t : part.triangles)
    {
      drawn[static_cast<size_t>(t)] = !part.hidden && !isInnerPartName(part.name);
    }
  }
  const Eigen::Vector3f lo = eye.rowwise().minCoeff(), hi = eye.rowwise().maxCoeff();
  std::vector<int> over; // skin triangles whose box overlaps the eye's, seen from the front
  for (int t = 0; t < face.mesh.triangleCount(); ++t)
  {
    Eigen::Vector3f a = posed.positions.col(face.mesh.triangles()(0, t)), b = a;
    for (int k = 1; k < 3; ++k)
    {
      a = a.cwiseMin(posed.positions.col(face.mesh.triangles()(k, t)));
      b = b.cwiseMax(posed.positions.col(face.mesh.triangles()(k, t)));
    }
    if (drawn[static_cast<size_t>(t)] && b.x() >= lo.x() && a.x() <= hi.x() && b.y() >= lo.y() && a.y() <= hi.y())
    {
      over.push_back(t);
    }
  }
  int uncovered = 0;
  for (Eigen::Index v = 0; v < eye.cols(); ++v)
  {
    const Eigen::Vector3f p = eye.col(v);
    bool covered = false;
    for (const int t : over)
    {
      const Eigen::Vector3f a = posed.positions.col(face.mesh.triangles()(0, t));
      const Eigen::Vector3f b = posed.positions.col(face.mesh.triangles()(1, t));
      const Eigen::Vector3f c = posed.positions.col(face.mesh.triangles()(2, t));
      // Barycentric coordinates of p in the triangle's projection on the xy plane.
      const float d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
      if (std::fabs(d) < 1e-12f)
      {
        continue;
      }
      const float u = ((b.y() - c.y()) * (p.x() - c.x()) + (c.x() - b.x()) * (p.y() - c.y())) / d;
      const float w = ((c.y() - a.y()) * (p.x() - c.x()) + (a.x() - c.x()) * (p.y() - c.y())) / d;
      if (u >= 0 && w >= 0 && u + w <= 1 && u * a.z() + w * b.z() + (1 - u - w) * c.z() > p.z())
      {
        covered = true;
        break;
      }
    }
    uncovered += !covered;
  }
  return uncovered;
}

TEST(TargetParts, ICTFaceKitsHeadKeepsItsOwnEyesAndItsLowerLipGoesWithTheJaw)
{
  if (!fs::exists(ictHeadPath()))
  {
    GTEST_SKIP() << "ICT-FaceKit's head is not beside the checkout (" << ictHeadPath() << ")";
  }
  const Face target = meshOnlyFace(readObj(ictHeadPath()));
  const auto known = recogniseTopology(target.mesh);
  ASSERT_TRUE(known.has_value());
  const RigTransferOptions options = transferOptionsFor(*known);
  RigTransferReport report;
  const Document source = defaultDocument(); // as `mien rig` carries it: the full default face
  const Face rigged = transferRig(source.face, target, known->landmarks, options, &report);
  EXPECT_EQ(rigged.mesh.triangleCount(), target.mesh.triangleCount()); // its mouth and eyes are open already
  // Its own eyeballs (sclera and iris, 1570 vertices each), centred in its sockets, turn with the gaze.
  EXPECT_EQ(rigged.leftEye.vertexCount(), 1570);
  EXPECT_EQ(rigged.rightEye.vertexCount(), 1570);
  EXPECT_GT(rigged.rig.leftEyeCentre.x(), 0.0f);
  EXPECT_NEAR(rigged.rig.leftEyeCentre.x(), -rigged.rig.rightEyeCentre.x(), 0.01f);
  // The mouth socket, in its face material, is a part of its own.
  EXPECT_TRUE(
    std::any_of(rigged.parts.begin(), rigged.parts.end(), [](const MeshPart& p) { return p.name == "mouth_socket"; }));
  // The lower lip goes with the jaw most of the way to the corners (it tore into a V when the
  // corners' half of it read the other face's upper lip).
  const Tag* jaw = rigged.tags.find("jaw");
  ASSERT_NE(jaw, nullptr);
  std::vector<float> w(static_cast<size_t>(target.mesh.vertexCount()), 0.0f);
  for (size_t i = 0; i < jaw->vertices.size(); ++i)
  {
    w[static_cast<size_t>(jaw->vertices[i])] = jaw->weights[i];
  }
  const Eigen::Matrix3Xf& x = target.mesh.restPositions();
  const auto at = [&](const char* name) { return landmarkPosition(*known->landmarks.find(name), x); };
  const float halfWidth = 0.5f * (at("left_mouth_corner") - at("right_mouth_corner")).norm();
  const Eigen::Vector3f inner = at("lower_lip_inner"), outer = at("lower_lip_outer");
  double sum = 0;
  int count = 0;
  for (int v = 0; v < target.mesh.vertexCount(); ++v)
  {
    const float ax = std::fabs(x(0, v));
    if (ax > 0.6f * halfWidth && ax < 0.75f * halfWidth && x(1, v) < inner.y() && x(1, v) > outer.y() &&
        x(2, v) > outer.z() - 0.6f)
    {
      sum += w[static_cast<size_t>(v)];
      ++count;
    }
  }
  ASSERT_GT(count, 4);
  EXPECT_GT(sum / count, 0.75) << count << " vertices";
  // And so does the lower lip's roll into the mouth, along its middle: behind the lower lip's inner
  // edge and below the upper one, in front of the socket. Its weights dipped to 0.05 there, and
  // Jaw open stretched it into a pale sheet across the mouth.
  const Eigen::Vector3f upperInner = at("upper_lip_inner");
  int roll = 0;
  for (int v = 0; v < target.mesh.vertexCount(); ++v)
  {
    if (std::fabs(x(0, v)) < 0.05f && x(1, v) < upperInner.y() && x(1, v) > inner.y() - 0.6f &&
        x(2, v) < inner.z() - 0.1f && x(2, v) > inner.z() - 0.6f && w[static_cast<size_t>(v)] > 0.0f)
    {
      EXPECT_GT(w[static_cast<size_t>(v)], 0.9f) << "vertex " << v;
      ++roll;
    }
  }
  EXPECT_GE(roll, 4);
  // Open, the eyes show; at Blink the lids close over them: no eyeball vertex in front of the skin.
  {
    const PrimitiveSet set(rigged.rig);
    PoseEvaluator evaluator(rigged);
    PosedFace open, blink;
    evaluator.evaluate(toValues(*source.library.find("Neutral"), set), open);
    evaluator.evaluate(toValues(*source.library.find("Blink"), set), blink);
    EXPECT_GT(uncoveredEyeVertices(rigged, open, open.leftEyePositions), 100);
    EXPECT_EQ(uncoveredEyeVertices(rigged, blink, blink.leftEyePositions), 0);
    EXPECT_EQ(uncoveredEyeVertices(rigged, blink, blink.rightEyePositions), 0);
  }
  // Jaw open adds no more than a few crossings (under the chin) to those the file has at rest:
  // before the gums went with their row of teeth and each lip read its own lip, it added 1270.
  Document doc;
  doc.face = rigged;
  doc.library = source.library;
  const IntersectionCheck check = checkIntersections(doc);
  EXPECT_GT(check.rest.pairs.size(), 1000u); // the file's own: lashes, teeth in the gums, ...
  for (const PoseIntersections& pose : check.expressions)
  {
    if (pose.pose == "Neutral" || pose.pose == "Look left")
    {
      EXPECT_EQ(pose.pairs.size(), 0u) << pose.pose;
    }
    // No expression crosses what was clear at rest. Before: Sadness and Anger 2 pairs at the left
    // mouth corner, where the lips meet 10 µm apart and the angular depressor's fall-off ended
    // with Waters' kink (now eased, Muscle::endSoftness); Jaw open 8 under the chin, where the
    // default head's menton (then at the turn into the throat) carried the jaw's fade onto ICT's
    // chin; Sadness 22 and Anger 8, the upper molars through the lower and the gums through the
    // socket (the file's own crossing moved, now told apart); Blink and Wink 247 and 109 at the
    // lids' corners before the sweep's margin.
    EXPECT_EQ(pose.fresh(), 0u) << pose.pose;
  }
}

// The crossings a pose makes between two pieces that pass through each other in the file are set
// aside only near where they do: with ICT's teeth held still (as a user might paint them),
// Pucker draws the lips through the front teeth, which cross the mouth socket at the back in the
// file, and the check counts those as the pose's.
TEST(RigTransfer, LipsThroughTeethThatCrossTheSocketElsewhereAreStillCounted)
{
  if (!fs::exists(ictHeadPath()))
  {
    GTEST_SKIP() << "ICT-FaceKit's head is not beside the checkout (" << ictHeadPath() << ")";
  }
  const Face target = meshOnlyFace(readObj(ictHeadPath()));
  const auto known = recogniseTopology(target.mesh);
  ASSERT_TRUE(known.has_value());
  const Document source = defaultDocument();
  Face rigged = transferRig(source.face, target, known->landmarks, transferOptionsFor(*known));
  for (MeshPart& part : rigged.parts)
  {
    if (part.name == "M_Teeth")
    {
      part.muscles = false;
    }
  }
  Document doc;
  doc.face = rigged;
  doc.library = source.library;
  const IntersectionCheck check = checkIntersections(doc);
  const auto pucker = std::find_if(check.expressions.begin(), check.expressions.end(),
                                   [](const PoseIntersections& p) { return p.pose == "Pucker"; });
  ASSERT_NE(pucker, check.expressions.end());
  size_t lipsThroughTeeth = 0;
  for (const PartPairCount& c : pucker->freshByParts)
  {
    lipsThroughTeeth += (c.first == "M_Face" && c.second == "M_Teeth") ? c.pairs : 0;
  }
  EXPECT_GT(lipsThroughTeeth, 100u);
}

// `doc` with a card (one triangle, the part "Card", which the muscles do not move) through the
// nose: a file's own crossing, like a lash card through the skin or ICT's gums through its teeth.
Document withCardThroughTheNose(Document doc, bool hidden)
{
  TriangleMesh& mesh = doc.face.mesh;
  const Eigen::Vector3f tip = landmarkPosition(*doc.face.landmarks.find("nose_tip"), mesh.restPositions());
  Eigen::Matrix3Xf x(3, mesh.vertexCount() + 3);
  x << mesh.restPositions(), (tip + Eigen::Vector3f(1.3f, -3, -20)), (tip + Eigen::Vector3f(1.3f, 3, -20)),
    (tip + Eigen::Vector3f(1.3f, 0, 20));
  Eigen::Matrix3Xi t(3, mesh.triangleCount() + 1);
  t << mesh.triangles(), Eigen::Vector3i(mesh.vertexCount(), mesh.vertexCount() + 1, mesh.vertexCount() + 2);
  mesh = TriangleMesh(std::move(x), std::move(t));
  doc.face.parts.push_back({"Card", {mesh.triangleCount() - 1}, std::nullopt, false, hidden});
  return doc;
}

TEST(IntersectionCheck, APoseIsJudgedByTheCrossingsItAddsToTheFilesOwn)
{
  // The default face: none at rest, none in any library expression.
  const Document doc = defaultDocument();
  const IntersectionCheck clean = checkIntersections(doc);
  EXPECT_TRUE(clean.rest.pairs.empty());
  ASSERT_EQ(clean.expressions.size(), doc.library.expressions().size());
  for (const PoseIntersections& pose : clean.expressions)
  {
    EXPECT_EQ(pose.pairs.size(), 0u) << pose.pose;
  }
  // A card through the skin in the file itself (like a lash card): said at rest by its parts,
  // not counted against the poses; hidden, it is counted apart.
  const Document crossed = withCardThroughTheNose(doc, true);
  const IntersectionCheck check = checkIntersections(crossed);
  ASSERT_FALSE(check.rest.pairs.empty());
  EXPECT_EQ(check.rest.inHiddenParts, check.rest.pairs.size());
  EXPECT_EQ(check.rest.drawn(), 0u);
  ASSERT_FALSE(check.rest.byParts.empty());
  EXPECT_TRUE(check.rest.byParts[0].first == "Card" || check.rest.byParts[0].second == "Card");
  for (const PoseIntersections& pose : check.expressions)
  {
    // The card does not move with the nose, so a pose may cross it elsewhere; never the same pairs.
    for (const auto& pair : pose.pairs)
    {
      EXPECT_EQ(std::count(check.rest.pairs.begin(), check.rest.pairs.end(), pair), 0) << pose.pose;
    }
  }
}

TEST(IntersectionCheck, CrossingsOfTrianglesThatCrossInTheFileItselfAreToldApart)
{
  // A drawn card through the nose (a file's own interpenetration, like ICT's gums through its
  // teeth): when a pose moves the nose along it, the triangles it crosses change, and those new
  // pairs are counted as the file's crossing moved, not as crossings the pose made.
  const Document doc = withCardThroughTheNose(defaultDocument(), false);
  const IntersectionCheck check = checkIntersections(doc);
  ASSERT_FALSE(check.rest.pairs.empty());
  EXPECT_EQ(check.rest.drawn(), check.rest.pairs.size());
  bool moved = false;
  for (const PoseIntersections& pose : check.expressions)
  {
    // The default face is clear in every expression: whatever a pose adds is the card's.
    EXPECT_EQ(pose.fresh(), 0u) << pose.pose;
    EXPECT_EQ(pose.inFileCrossings, pose.drawn()) << pose.pose;
    EXPECT_TRUE(pose.freshByParts.empty()) << pose.pose;
    moved = moved || pose.inFileCrossings > 0;
  }
  EXPECT_TRUE(moved) << "some expression moves the nose along the card";
}

} // namespace
} // namespace mien::model

namespace mien::model
{
namespace
{

// The guess's distance from the true landmarks, per landmark, as a share of the head's size.
float worstGuess(const Landmarks& guessed, const Landmarks& truth, const Eigen::Matrix3Xf& x, std::string& worstName)
{
  const float size = (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
  float worst = 0.0f;
  for (const Landmark& l : truth.list())
  {
    const Landmark* g = guessed.find(l.name);
    if (!g)
    {
      worstName = l.name + " (missing)";
      return 1.0f;
    }
    const float e = (landmarkPosition(*g, x) - landmarkPosition(l, x)).norm() / size;
    if (e > worst)
    {
      worst = e;
      worstName = l.name;
    }
  }
  return worst;
}

TEST(LandmarkGuess, AMovedTurnedAndScaledHeadGetsItsLandmarksGuessedNearWhereTheyAre)
{
  const Face reference = generateHead({.triangles = 8000});
  Face person = generateHead({.faceWidth = 1.1f, .noseLength = 0.9f, .triangles = 12000});
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.12f, Eigen::Vector3f(0.3f, 1.0f, 0.0f).normalized()).toRotationMatrix();
  Eigen::Matrix3Xf x = person.mesh.restPositions();
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    x.col(v) = 0.1f * (r * x.col(v)) + Eigen::Vector3f(3.0f, 150.0f, -8.0f);
  }
  person.mesh = TriangleMesh(std::move(x), person.mesh.triangles());
  const LandmarkGuess guess = guessLandmarks(reference, person);
  EXPECT_EQ(guess.landmarks.size(), reference.landmarks.size());
  EXPECT_NEAR(guess.scale, 0.1f, 0.01f);
  std::string worst;
  // A similarity cannot follow a wider face: the jaw angles and the chin, which differ most
  // between heads, are worst (7% and 9% here); the rest within 5%.
  EXPECT_LT(worstGuess(guess.landmarks, person.landmarks, person.mesh.restPositions(), worst), 0.1f) << worst;
}

TEST(LandmarkGuess, ICTFaceKitsHeadIsGuessedCloseEnoughToStartFrom)
{
  if (!fs::exists(ictHeadPath()))
  {
    GTEST_SKIP() << "ICT-FaceKit's head is not beside the checkout (" << ictHeadPath() << ")";
  }
  const Face target = meshOnlyFace(readObj(ictHeadPath()));
  const auto known = recogniseTopology(target.mesh);
  ASSERT_TRUE(known.has_value());
  const LandmarkGuess guess = guessLandmarks(defaultDocument().face, target);
  std::string worst;
  const float error = worstGuess(guess.landmarks, known->landmarks, target.mesh.restPositions(), worst);
  std::cout << "ICT: worst guessed landmark " << worst << " at " << error << " of the head's size\n";
  EXPECT_LT(error, 0.15f) << worst; // 0.125, at the menton
}

} // namespace
} // namespace mien::model
