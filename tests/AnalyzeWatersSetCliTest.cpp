// A shape set made by someone else, analysed by a rig carried onto its mesh: Waters' six
// expressions (his own muscle settings, expression-macros.dat, posed by his 1987 rig on his face)
// fitted by the default face's rig, carried onto Waters' mesh by `mien rig --guess-landmarks`.
// The figures are in docs/analysis.md; here, what would catch them going wrong: each shape is
// explained in part (the two rigs' muscles are not the same), Happiness's smile is found in the
// zygomatic majors at about Waters' own values, and Waters' rig explains its own shapes fully
// (with its bounds widened where his values go past the usual range, which the fit reports).
// Also `mien rig --guess-landmarks` on a mesh of no known topology (needs no data).

#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/mesh/Landmarks.h"
#include "support/RunCommand.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

// The --report CSV's explained fraction by shape.
std::map<std::string, double> explainedByShape(const fs::path& report)
{
  std::ifstream in(report);
  std::string line;
  std::getline(in, line); // the header
  std::map<std::string, double> explained;
  while (std::getline(in, line))
  {
    std::stringstream row(line);
    std::string name, rms, max, fraction;
    std::getline(row, name, ',');
    std::getline(row, rms, ',');
    std::getline(row, max, ',');
    std::getline(row, fraction, ',');
    explained[name.substr(1, name.size() - 2)] = std::stod(fraction);
  }
  return explained;
}

TEST(RigGuess, AMeshOfNoKnownTopologyIsRiggedByGuessedLandmarksWhichAreSaved)
{
  const testing::TemporaryFolder folder("mien-guess");
  const fs::path& dir = folder.path();
  const fs::path mesh = dir / "face.obj";
  ASSERT_EQ(testing::runMien("export --face-only -o " + mesh.string()).exitCode, 0);
  const fs::path out = dir / "rigged.mien", saved = dir / "guessed.json";
  const testing::RunResult r = testing::runMien("rig " + mesh.string() + " --guess-landmarks --save-landmarks " +
                                                saved.string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("landmarks from a first guess"), std::string::npos) << r.output;
  // On the default face's own skin the guess finds its landmarks again, near enough.
  const model::Document face = model::defaultDocument();
  const model::LandmarkFile file = model::loadLandmarksFile(saved.string(), face.face.mesh.vertexCount());
  const Eigen::Matrix3Xf& x = face.face.mesh.restPositions();
  const float size = (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
  EXPECT_EQ(file.landmarks.size(), face.face.landmarks.size());
  for (const model::Landmark& l : file.landmarks.list())
  {
    const model::Landmark* own = face.face.landmarks.find(l.name);
    ASSERT_NE(own, nullptr) << l.name;
    EXPECT_LT((x.col(l.vertex) - x.col(own->vertex)).norm(), 0.05f * size) << l.name;
  }
  EXPECT_TRUE(fs::exists(out));
  // A guess and a file are one too many.
  const testing::RunResult both = testing::runMien("rig " + mesh.string() + " --guess-landmarks --landmarks " +
                                                   saved.string() + " -o " + (dir / "never.mien").string());
  EXPECT_NE(both.exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "never.mien"));
}

TEST(WatersShapeSet, TheDefaultRigOnWatersMeshFindsHisExpressionsInPart)
{
  const fs::path waters = fs::path(MIEN_SHARED_DATA) / "waters";
  if (!fs::exists(waters / "faceline.dat"))
  {
    GTEST_SKIP() << "Waters' data set is not at " << waters << " (it is not shipped with Mien)";
  }
  const testing::TemporaryFolder folder("mien-waters-set");
  const fs::path& dir = folder.path();
  const fs::path shapes = dir / "shapes";
  fs::create_directory(shapes);
  const std::vector<std::string> names{"Happiness", "Anger", "Surprise", "Sadness", "Fear", "Disgust"};
  for (const std::string& name : names)
  {
    ASSERT_EQ(testing::runMien("export " + waters.string() + " -e " + name + " --face-only -o " +
                               (shapes / (name + ".obj")).string())
                .exitCode,
              0);
  }
  const fs::path rigged = dir / "rigged.mien";
  const testing::RunResult rig =
    testing::runMien("rig " + waters.string() + " --guess-landmarks -o " + rigged.string());
  ASSERT_EQ(rig.exitCode, 0) << rig.output;

  const fs::path report = dir / "default-rig.csv", fitted = dir / "fitted.mien";
  const testing::RunResult fit = testing::runMien("analyze " + rigged.string() + " --target-dir " + shapes.string() +
                                                  " --report " + report.string() + " -o " + fitted.string());
  ASSERT_EQ(fit.exitCode, 0) << fit.output;
  const std::map<std::string, double> explained = explainedByShape(report);
  ASSERT_EQ(explained.size(), names.size());
  for (const auto& [name, fraction] : explained)
  {
    // Measured 56% (Disgust) to 65% (Sadness); 31% to 51% before the default head's menton was
    // placed where the chin's curve turns under (it lay at the turn into the throat).
    EXPECT_GT(fraction, 0.5) << name;
    EXPECT_LE(fraction, 1.0) << name;
  }
  // The smile is in the zygomatic majors, at about Waters' own 1.1 (left) and 1.0 (right): 1.07
  // and 1.45, the right corner's pull shared with the levator anguli oris (0.9) and the risorius;
  // 1.10 and 1.61 (the levator 1.68) since the default head's forehead has rows as dense as its
  // face's (the rig's landing on Waters' mesh moved a little with them): the right corner's share
  // between the three is ill-conditioned, the smile in the zygomatic majors either way.
  const model::Document doc = model::loadProject(fitted).document;
  const model::Expression* happy = doc.library.find("Happiness");
  ASSERT_NE(happy, nullptr);
  EXPECT_NEAR(happy->values.at("Left_Zygomatic_Major"), 1.1, 0.4);
  EXPECT_NEAR(happy->values.at("Right_Zygomatic_Major"), 1.0, 0.7);

  // Waters' own rig explains its own shapes (a round trip: the check that the set is read right),
  // once Sadness's inner frontalis (3.1, 3.9) and Disgust's corrugators (2.3, 2.4) are let past
  // the usual range, 0 to 2; the fit
  // says which values the bounds hold.
  const testing::RunResult held =
    testing::runMien("analyze " + waters.string() + " --target " + (shapes / "Sadness.obj").string());
  EXPECT_NE(held.output.find("held at a bound (the shape asks for more; widen with --bound NAME=LOW:HIGH): "
                             "Left_Frontalis_Inner, Right_Frontalis_Inner"),
            std::string::npos)
    << held.output;
  const fs::path own = dir / "own-rig.csv";
  ASSERT_EQ(testing::runMien("analyze " + waters.string() + " --target-dir " + shapes.string() + " --report " +
                             own.string() +
                             " --bound Left_Frontalis_Inner=0:4 --bound Right_Frontalis_Inner=0:4"
                             " --bound Left_Lateral_Corigator=0:4 --bound Right_Lateral_Corigator=0:4")
              .exitCode,
            0);
  for (const auto& [name, fraction] : explainedByShape(own))
  {
    EXPECT_GT(fraction, 0.999) << name;
  }
}

} // namespace
} // namespace mien
