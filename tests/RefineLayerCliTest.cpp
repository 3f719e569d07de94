// `mien analyze --target-dir DIR --refine-layer arkit -o OUT.json`: a shape set we make here (the
// default face posed by the built-in ARKit layer's own weights for a few shapes, changed a
// little) refines the layer; the refined weights pose the face as the shapes within 1e-3 of the
// head's size, the file reads with the layer reader, the other units are as they were, and a
// shape named by no unit writes nothing.

#include "model/base/FileFormatError.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "model/vocabulary/DefaultVocabularies.h"
#include "support/RunCommand.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

class RefineLayer : public ::testing::Test
{
protected:
  void SetUp() override { fs::create_directories(dir_ / "shapes"); }

  // Writes the default face in `pose` as DIR/shapes/NAME.obj, as `mien export` writes it.
  void writeShape(const std::string& name, const model::PrimitiveValues& pose)
  {
    std::string sets;
    for (int p = 0; p < primitives_.size(); ++p)
    {
      const float v = pose[static_cast<std::size_t>(p)];
      if (v != primitives_[p].defaultValue)
      {
        char value[32];
        std::snprintf(value, sizeof value, "%.9g", static_cast<double>(v));
        sets += " -s " + primitives_[p].name + "=" + value;
      }
    }
    const testing::RunResult r =
      testing::runMien("export --face-only" + sets + " -o " + (dir_ / "shapes" / (name + ".obj")).string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }

  testing::TemporaryFolder folder_{"mien-refine"};
  const fs::path dir_ = folder_.path();
  const model::Document face_ = model::defaultDocument();
  const model::PrimitiveSet primitives_ = face_.buildPrimitives();
  const model::Vocabularies builtIn_ = model::builtInVocabularies(primitives_);
  const model::Vocabulary& arkit_ = *builtIn_.find("arkit");
};

TEST_F(RefineLayer, AShapeSetRefinesTheArkitLayer)
{
  // Each shape: the built-in weights at 0.8 (so every primitive stays inside its range), the
  // smile with the jaw a little open besides.
  std::map<std::string, model::PrimitiveValues> shapes;
  const int jaw = primitives_.find("jaw").value();
  for (const std::string name : {"eyeBlinkLeft", "jawOpen", "mouthSmileLeft", "browInnerUp"})
  {
    model::PrimitiveValues pose = arkit_.evaluate({{name, 0.8f}}, primitives_.defaults());
    if (name == "mouthSmileLeft")
    {
      pose[static_cast<std::size_t>(jaw)] += 3.0f;
    }
    shapes[name] = pose;
    writeShape(name, pose);
  }
  const fs::path out = dir_ / "arkit-refined.json";
  const testing::RunResult r =
    testing::runMien("analyze --target-dir " + (dir_ / "shapes").string() + " --refine-layer arkit -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("the layer \"arkit\" with 4 units refined by the fit"), std::string::npos) << r.output;

  const model::Vocabulary refined = model::loadVocabulary(out, primitives_, builtIn_.find("facs"));
  ASSERT_EQ(refined.size(), arkit_.size());
  const Eigen::Matrix3Xf& rest = face_.face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  for (const auto& [name, pose] : shapes)
  {
    // The unit at 1 is the shape: the same primitives within 0.1% of their ranges, the same skin.
    const model::PrimitiveValues got = refined.evaluate({{name, 1.0f}}, primitives_.defaults());
    for (int p = 0; p < primitives_.size(); ++p)
    {
      const float range = primitives_[p].usualMax - primitives_[p].usualMin;
      EXPECT_NEAR(got[static_cast<std::size_t>(p)], pose[static_cast<std::size_t>(p)], 1e-3f * range)
        << name << " " << primitives_[p].name;
    }
    model::PosedFace want;
    model::PosedFace posed;
    model::PoseEvaluator::evaluateReference(face_.face, pose, want);
    model::PoseEvaluator::evaluateReference(face_.face, got, posed);
    EXPECT_LT((posed.positions - want.positions).colwise().norm().maxCoeff(), 1e-3f * size) << name;
  }
  // The shapes not in the set are as they were.
  for (int u = 0; u < arkit_.size(); ++u)
  {
    if (shapes.count(arkit_[u].name) == 0)
    {
      EXPECT_EQ(refined[u].weights, arkit_[u].weights) << arkit_[u].name;
      EXPECT_EQ(refined[u].unsupported, arkit_[u].unsupported) << arkit_[u].name;
    }
  }
}

TEST_F(RefineLayer, AShapeNamedByNoUnitWritesNothing)
{
  writeShape("jawOpen", arkit_.evaluate({{"jawOpen", 0.5f}}, primitives_.defaults()));
  writeShape("jawOpn", arkit_.evaluate({{"jawOpen", 0.5f}}, primitives_.defaults()));
  const fs::path out = dir_ / "never.json";
  const std::string shapes = (dir_ / "shapes").string();
  testing::RunResult r =
    testing::runMien("analyze --target-dir " + shapes + " --refine-layer arkit -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("jawOpn.obj: jawOpn: not a unit of the layer \"arkit\" (its units: eyeBlinkLeft, "),
            std::string::npos)
    << r.output;
  EXPECT_EQ(r.output.find("fit "), std::string::npos) << "nothing is fitted: " << r.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(dir_ / "shapes" / "jawOpn.obj");
  r = testing::runMien("analyze --target-dir " + shapes + " --refine-layer arkit -o " + (dir_ / "never.mien").string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--refine-layer writes a layer file: give -o OUT.json"), std::string::npos) << r.output;
  r = testing::runMien("analyze --target-dir " + shapes + " --refine-layer klingon -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--refine-layer klingon: expected facs, arkit, visemes or a layer file (.json)"),
            std::string::npos)
    << r.output;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace mien
