// Conform (model/transfer/Conform.h): the default head made a person's, from heads we make
// ourselves (other HeadParameters, moved by a known similarity, with noise) as the scans, and
// ICT-FaceKit's head as a scan (skipped where ../shared/data is absent).

#include "model/transfer/Conform.h"
#include "model/document/IntersectionCheck.h"
#include "model/formats/ObjFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/HeadGenerator.h"
#include "model/generator/KnownTopologies.h"
#include "model/mesh/MeshChecks.h"
#include "model/mesh/MeshGraph.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/transfer/RigTransfer.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

namespace mien::model
{
namespace
{

const Face& defaultHead()
{
  static const Face face = generateHead({.triangles = 8000});
  return face;
}

float sizeOf(const Eigen::Matrix3Xf& x)
{
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

// Another person's head, turned, scaled to centimetres, moved and given scanner noise.
Face personScan(float noise)
{
  Face person = generateHead({.faceWidth = 1.15f, .chinLength = 1.1f, .noseLength = 0.85f, .triangles = 12000});
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.35f, Eigen::Vector3f(0.2f, 1.0f, 0.1f).normalized()).toRotationMatrix();
  const Eigen::Vector3f t(4.0f, -12.0f, 30.0f);
  const float s = 7.5f;
  Eigen::Matrix3Xf x = person.mesh.restPositions();
  const float size = s * sizeOf(x);
  std::mt19937 random(7);
  std::normal_distribution<float> gauss(0.0f, noise * size);
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    x.col(v) = s * (r * x.col(v)) + t + Eigen::Vector3f(gauss(random), gauss(random), gauss(random));
  }
  person.mesh = TriangleMesh(std::move(x), person.mesh.triangles());
  return person;
}

TEST(Conform, TheHeadConformedToItsOwnLandmarksIsItself)
{
  const Face& head = defaultHead();
  Landmarks points;
  const float size = sizeOf(head.mesh.restPositions());
  for (const Landmark& l : head.landmarks.list())
  {
    // The lips' inner landmarks share a place on the closed mouth: as points, they must not.
    const Eigen::Vector3f nudge(0.0f, l.name == "lower_lip_inner" ? -3e-4f * size : 0.0f, 0.0f);
    points.set({l.name, -1, landmarkPosition(l, head.mesh.restPositions()) + nudge});
  }
  ConformReport report;
  const Face out = conformHead(head, points, nullptr, {}, &report);
  EXPECT_LT((out.mesh.restPositions() - head.mesh.restPositions()).cwiseAbs().maxCoeff(), 3e-4f * size);
  EXPECT_EQ(out.mesh.triangles(), head.mesh.triangles());
  EXPECT_EQ(out.tags, head.tags);
  EXPECT_EQ(out.landmarks, head.landmarks);
  ASSERT_EQ(out.rig.muscles.size(), head.rig.muscles.size());
  for (size_t i = 0; i < head.rig.muscles.size(); ++i)
  {
    EXPECT_LT((out.rig.muscles[i].tail - head.rig.muscles[i].tail).norm(), 3e-4f * size) << head.rig.muscles[i].name;
    EXPECT_LT((out.rig.muscles[i].head - head.rig.muscles[i].head).norm(), 3e-4f * size) << head.rig.muscles[i].name;
  }
  EXPECT_LT((out.rig.jaw.pivot - head.rig.jaw.pivot).norm(), 3e-4f * size);
  EXPECT_LT((out.leftEye.restPositions() - head.leftEye.restPositions()).cwiseAbs().maxCoeff(), 3e-4f * size);
  EXPECT_LT(report.landmarkMax, 3e-4f * size);
}

TEST(Conform, AnotherPersonsScanIsRecoveredWithTheLandmarksHeld)
{
  const Face& head = defaultHead();
  const Face scan = personScan(2e-4f);
  const float size = sizeOf(scan.mesh.restPositions());
  ConformReport report;
  const Face out = conformHead(head, scan.landmarks, &scan, {}, &report);
  // The same topology, rig and landmarks (vertex indices, so they follow the skin).
  EXPECT_EQ(out.mesh.triangles(), head.mesh.triangles());
  EXPECT_EQ(out.landmarks, head.landmarks);
  EXPECT_EQ(out.tags, head.tags);
  EXPECT_EQ(out.rig.muscles.size(), head.rig.muscles.size());
  EXPECT_NEAR(report.scale, 7.5f * sizeOf(scan.mesh.restPositions()) / 7.5f / sizeOf(head.mesh.restPositions()), 0.5f);
  // Face region within 1% of the head's size of the scan; landmarks within 0.3%.
  EXPECT_GT(report.faceVertices, 500);
  EXPECT_LT(report.surfaceRms, 0.01f * size) << report.surfaceRms / size;
  EXPECT_LT(report.surfaceP95, 0.02f * size) << report.surfaceP95 / size;
  for (const LandmarkResidual& l : report.landmarks)
  {
    // The lips' inner landmarks share a place on the default head's closed mouth: one control
    // point sent to the middle of theirs.
    const bool seam = l.name == "upper_lip_inner" || l.name == "lower_lip_inner";
    EXPECT_LT(l.distance, (seam ? 0.01f : 0.003f) * size) << l.name;
  }
  // The rig went with the warp: the eyes are in the person's sockets, between their eye corners.
  const auto at = [&](const char* name) {
    return landmarkPosition(*scan.landmarks.find(name), scan.mesh.restPositions());
  };
  const Eigen::Vector3f between = 0.5f * (at("left_eye_inner") + at("left_eye_outer"));
  EXPECT_LT((out.rig.leftEyeCentre - between).norm(), 0.05f * size);
  const float eyeRadius = 0.5f * sizeOf(out.leftEye.restPositions());
  EXPECT_NEAR(eyeRadius, 0.5f * report.scale * sizeOf(head.leftEye.restPositions()), 0.1f * eyeRadius);
  // A carried muscle's fall-off reaches no farther past it, for its length, than on the source.
  int linear = 0;
  for (size_t i = 0; i < head.rig.muscles.size(); ++i)
  {
    const Muscle& m = head.rig.muscles[i];
    const Muscle& n = out.rig.muscles[i];
    if (m.kind == MuscleKind::Linear)
    {
      EXPECT_LE(n.falloffEnd / (n.head - n.tail).norm(), 1.0001f * m.falloffEnd / (m.head - m.tail).norm()) << m.name;
      ++linear;
    }
  }
  EXPECT_GT(linear, 10);
  // Without the last step the spline alone still comes within 1.5%.
  ConformReport loose;
  conformHead(head, scan.landmarks, &scan, {.snap = false}, &loose);
  EXPECT_LT(loose.surfaceRms, 0.015f * size) << loose.surfaceRms / size;
  EXPECT_LE(report.surfaceRms, loose.surfaceRms);
}

TEST(Conform, ICTFaceKitsHeadAsTheScanIsFittedWithoutTheSkinCrossingItself)
{
  const std::filesystem::path file =
    std::filesystem::path(MIEN_SHARED_DATA) / "ict-facekit" / "generic_neutral_mesh.obj";
  if (!std::filesystem::exists(file))
  {
    GTEST_SKIP() << "ICT-FaceKit's head is not beside the checkout (" << file << ")";
  }
  const Face scan = meshOnlyFace(readObj(file));
  const auto known = recogniseTopology(scan.mesh);
  ASSERT_TRUE(known.has_value());
  const Face head = generateHead({});
  ConformReport report;
  const Face out = conformHead(head, known->landmarks, &scan, {}, &report);
  ConformReport looseReport;
  const Face loose = conformHead(head, known->landmarks, &scan, {.snap = false}, &looseReport);
  // Pressed onto ICT's narrower lids and its nose's wings, the last step made the skin pass
  // through itself (273 pairs at rest, lashes through the lids among them); near the eyes it now
  // keeps to the warp, and elsewhere it is loosened where it folds: no more pairs than the warp alone.
  const auto crossings = [](const Face& f) {
    return selfIntersections(f.mesh.restPositions(), f.mesh.triangles(), 100000).size();
  };
  EXPECT_LE(crossings(out), crossings(loose));
  // The lips meet as on the head: its coincident vertices (the lips' edges) end together. Snapped
  // alone, the lower lip's edge found ICT's lower lip a millimetre below, and the teeth showed.
  int pairs = 0;
  for (const std::vector<int>& vertices : coincidentVertices(head.mesh.restPositions()))
  {
    for (size_t i = 1; i < vertices.size(); ++i, ++pairs)
    {
      EXPECT_EQ(out.mesh.restPositions().col(vertices[i]), out.mesh.restPositions().col(vertices[0]));
    }
  }
  EXPECT_GT(pairs, 10) << "the default head's lips meet along coincident vertices";
  // No edge is stretched or shrunk by the last step to more than one and a half times the warp's
  // (it was 9 times, 319 edges past 1.5, where the nose's wings were sent into ICT's nostrils).
  float worst = 1.0f;
  const Eigen::Matrix3Xi& t = head.mesh.triangles();
  for (Eigen::Index f = 0; f < t.cols(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const float was =
        (loose.mesh.restPositions().col(t(k, f)) - loose.mesh.restPositions().col(t((k + 1) % 3, f))).norm();
      const float now =
        (out.mesh.restPositions().col(t(k, f)) - out.mesh.restPositions().col(t((k + 1) % 3, f))).norm();
      worst = std::max({worst, now / was, was / now});
    }
  }
  EXPECT_LE(worst, 1.5f);
  // ICT is in centimetres: the face region within half a millimetre (RMS), closer than the warp alone.
  EXPECT_LT(report.surfaceRms, 0.05f);
  EXPECT_LT(report.surfaceRms, looseReport.surfaceRms);
  // None at rest or in any expression. At rest and at the chin (Happiness 32, Jaw open 4) while
  // the default head's menton lay at the turn into the throat; in Surprise 155, the upper lids
  // drawn up into peaks through the skin, while the frontalis' fall-off was carried by the local
  // size alone, reaching farther past the shortened muscle than on the source.
  EXPECT_EQ(crossings(out), 0u);
  Document doc;
  doc.face = out;
  doc.library = defaultDocument().library;
  const IntersectionCheck check = checkIntersections(doc);
  EXPECT_EQ(check.expressions.size(), doc.library.expressions().size());
  for (const PoseIntersections& pose : check.expressions)
  {
    EXPECT_EQ(pose.pairs.size(), 0u) << pose.pose;
  }
}

TEST(Conform, BadLandmarksAreRefusedByName)
{
  const Face& head = defaultHead();
  const Face scan = personScan(0.0f);
  const auto refused = [&](const Landmarks& l, const Face* on, const std::string& expected) {
    try
    {
      conformHead(head, l, on);
      ADD_FAILURE() << "accepted; expected " << expected;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  Landmarks missing = scan.landmarks;
  missing.remove("nose_tip");
  refused(missing, &scan, "landmark nose_tip is missing");
  Landmarks far = scan.landmarks;
  far.set({"chin", -1, Eigen::Vector3f(1e5f, 0.0f, 0.0f)});
  refused(far, &scan, "landmark chin is");
  refused(scan.landmarks, nullptr, "landmark crown is vertex");
}

} // namespace
} // namespace mien::model
