// Waters' face data: the real data set when it is there (skipped otherwise), and bad files.

#include "waters/WatersFace.h"
#include "model/base/JsonReader.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;

const fs::path watersData = fs::path(MIEN_SHARED_DATA) / "waters";

Document readRealData(std::vector<std::string>& warnings)
{
  return waters::readWatersFace(watersData, warnings);
}

#define REQUIRE_WATERS_DATA()                                                                                          \
  if (!fs::is_regular_file(watersData / "faceline.dat"))                                                               \
  {                                                                                                                    \
    GTEST_SKIP() << "Waters' data set is not at " << watersData << " (it is not shipped)";                             \
  }

TEST(WatersFace, ReadsTheWholeRigWithCoordinatesAsInTheFiles)
{
  REQUIRE_WATERS_DATA();
  std::vector<std::string> warnings;
  const Document doc = readRealData(warnings);
  // 256 half-face nodes + 222 mirrored (34 lie on the midline); 438 half triangles, mirrored.
  EXPECT_EQ(doc.face.mesh.vertexCount(), 478);
  EXPECT_EQ(doc.face.mesh.triangleCount(), 876);
  EXPECT_EQ(doc.face.mesh.restPositions().col(0), Eigen::Vector3f(0.0f, -2.28f, 8.875f));
  ASSERT_EQ(doc.face.rig.muscles.size(), 18u);
  const LinearMuscle& zygomatic = doc.face.rig.muscles[0];
  EXPECT_EQ(zygomatic.name, "Left_Zygomatic_Major");
  EXPECT_EQ(zygomatic.head, Eigen::Vector3f(-1.57f, -2.221f, 7.82f));
  EXPECT_EQ(zygomatic.tail, Eigen::Vector3f(-3.805f, 0.868f, 6.6f));
  EXPECT_FLOAT_EQ(zygomatic.falloffStart, 0.1f);
  EXPECT_FLOAT_EQ(zygomatic.falloffEnd, 4.8f);
  EXPECT_FLOAT_EQ(zygomatic.zoneDegrees, 45.0f);
  EXPECT_EQ(zygomatic.mirror, "Right_Zygomatic_Major");
  EXPECT_EQ(doc.buildPrimitives().size(), 27);
  ASSERT_EQ(doc.library.size(), 6);
  EXPECT_EQ(doc.library.expressions()[0].name, "Happiness");
  EXPECT_FLOAT_EQ(doc.library.expressions()[0].values.at("Left_Zygomatic_Major"), 1.1f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no jaw or eyelid tags"), std::string::npos);
}

TEST(WatersFace, NormalsPointOutOfTheFaceAndHappinessLiftsTheMouthCorners)
{
  REQUIRE_WATERS_DATA();
  std::vector<std::string> warnings;
  const Document doc = readRealData(warnings);
  // The nose tip (the largest z) faces the viewer.
  Eigen::Index tip = 0;
  doc.face.mesh.restPositions().row(2).maxCoeff(&tip);
  EXPECT_GT(doc.face.mesh.restNormals()(2, tip), 0.8f);

  const PrimitiveSet set = doc.buildPrimitives();
  PosedFace posed;
  PoseEvaluator(doc.face).evaluate(toValues(*doc.library.find("Happiness"), set), posed);
  // The vertex nearest the zygomatic's insertion (the left mouth corner) moves up and out.
  const Eigen::Vector3f corner = doc.face.rig.muscles[0].head;
  Eigen::Index nearest = 0;
  (doc.face.mesh.restPositions().colwise() - corner).colwise().squaredNorm().minCoeff(&nearest);
  const Eigen::Vector3f moved = posed.positions.col(nearest) - doc.face.mesh.restPositions().col(nearest);
  EXPECT_GT(moved.y(), 0.1f);
  EXPECT_LT(moved.x(), -0.05f);
}

class BadWatersData : public ::testing::Test
{
protected:
  void SetUp() override
  {
    std::string pattern = (fs::temp_directory_path() / "mien-waters-XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    write("faceline.dat", "4\n0 0 1\n-1 0 1\n-1 1 1\n0 1 1\n");
    write("index.dat", "1\n1 2 3 4\n");
    write("muscle.dat", "1\nLeft_Test\n-1 0 1\n-1 1 0\n0.1 2 40 1\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const char* name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string error()
  {
    try
    {
      std::vector<std::string> warnings;
      waters::readWatersFace(dir_, warnings);
    }
    catch (const FileFormatError& e)
    {
      return std::string(e.what()).substr(dir_.string().size() + 1);
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(BadWatersData, ASmallValidSetReadsAndMirrors)
{
  std::vector<std::string> warnings;
  const Document doc = waters::readWatersFace(dir_ / "muscle.dat", warnings);
  EXPECT_EQ(doc.face.mesh.vertexCount(), 6); // two midline nodes shared
  EXPECT_EQ(doc.face.mesh.triangleCount(), 4);
  EXPECT_EQ(doc.face.mesh.restPositions().col(4), Eigen::Vector3f(1, 0, 1));
}

TEST_F(BadWatersData, EachMistakeNamesTheFileAndLine)
{
  write("faceline.dat", "4\n0 0 1\n-1 0 1\n-1 1\n");
  EXPECT_EQ(error(), "faceline.dat:4: expected z, got the end of the file");
  write("faceline.dat", "4\n0 0 1\n-1 0 x\n-1 1 1\n0 1 1\n");
  EXPECT_EQ(error(), "faceline.dat:3: expected z (a finite number), got \"x\"");
  write("faceline.dat", "4\n0 0 1\n-1 0 1\n-1 1 1\n0 1 1\n");
  write("index.dat", "1\n1 2 3 9\n");
  EXPECT_EQ(error(), "index.dat:2: expected a node number (an integer in [1, 4]), got \"9\"");
  write("index.dat", "1\n1 2 3 4\n");
  write("muscle.dat", "1\nLeft_Test\n-1 0 1\n-1 1 0\n0.1 2 120 1\n");
  EXPECT_EQ(error(), "muscle.dat:5: muscle Left_Test: expected a zone in (0, 90) and fall-off start <= end");
  fs::remove(dir_ / "muscle.dat");
  EXPECT_EQ(error().rfind("muscle.dat: cannot open", 0), 0u) << error();
}

// What the reader accepts must save as a project that loads back (the fuzz targets found these):
// names in UTF-8 that are no primitive's, muscles with a length, and at least one triangle.
TEST_F(BadWatersData, WhatCouldNotBeSavedAsAProjectIsRefused)
{
  write("muscle.dat", "1\nLeft_Test\xff\n-1 0 1\n-1 1 0\n0.1 2 40 1\n");
  EXPECT_EQ(error(), "muscle.dat:2: expected a muscle name in UTF-8, got bytes that are not");
  write("muscle.dat", "1\njaw\n-1 0 1\n-1 1 0\n0.1 2 40 1\n");
  EXPECT_EQ(error(), "muscle.dat:5: \"jaw\" is the name of a built-in primitive");
  write("muscle.dat", "1\nLeft_Test\n-1 0 1\n-1 0 1\n0.1 2 40 1\n");
  EXPECT_EQ(
    error(),
    "muscle.dat:5: muscle Left_Test: expected a head different from the tail and fall-off distances >= 0 and > 0");
  write("muscle.dat", "1\nLeft_Test\n-1 0 1\n-1 1 0\n0.1 2 40 1\n");
  write("index.dat", "1\n1000 1 4 1\n");
  EXPECT_EQ(error(), "index.dat:2: no triangles: every polygon is degenerate once the midline is welded");
}

} // namespace
} // namespace mien::model
