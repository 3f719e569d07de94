// `mien analyze --animation NAME`: a file's morph-weight animation fitted frame by frame into a
// clip. The default face exported as glTF (its clips become animations of per-frame morph
// targets) and its Talk animation analysed back poses the face as Talk does; an animation the
// file lacks is refused, naming those it has, and nothing is written.

#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "support/RunCommand.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

TEST(AnalyzeAnimation, AGltfsMorphWeightAnimationBecomesAClipThatPosesTheFaceAlike)
{
  const testing::TemporaryFolder folder("mien-animation");
  const fs::path& dir = folder.path();
  const fs::path glb = dir / "face.glb";
  ASSERT_EQ(testing::runMien("export -o " + glb.string()).exitCode, 0);
  const fs::path out = dir / "fitted.mien";
  const testing::RunResult r = testing::runMien("analyze --shapes " + glb.string() +
                                                " --animation Talk --fps 30 --name Fitted -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("animation Talk"), std::string::npos) << r.output;

  const model::Document fitted = model::loadProject(out).document;
  const auto clip =
    std::find_if(fitted.clips.begin(), fitted.clips.end(), [](const model::Clip& c) { return c.name == "Fitted"; });
  ASSERT_NE(clip, fitted.clips.end());
  const model::Document original = model::defaultDocument();
  const auto talk =
    std::find_if(original.clips.begin(), original.clips.end(), [](const model::Clip& c) { return c.name == "Talk"; });
  ASSERT_NE(talk, original.clips.end());
  const model::PrimitiveSet set = fitted.buildPrimitives();
  const Eigen::Matrix3Xf& rest = fitted.face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  float worst = 0.0f;
  for (int frame = 0; frame <= 30; frame += 3) // Talk is 1 s long
  {
    const double t = frame / 30.0;
    model::PosedFace want, got;
    model::PoseEvaluator::evaluateReference(fitted.face, talk->evaluate(t, set, set.defaults()), want);
    model::PoseEvaluator::evaluateReference(fitted.face, clip->evaluate(t, set, set.defaults()), got);
    worst = std::max(worst, (got.positions - want.positions).colwise().norm().maxCoeff() / size);
  }
  // The glTF's frames are exact at the frames and linear between, and the fitted clip's keys
  // are reduced (0.1% of each range): a few thousandths of the head's size at worst.
  EXPECT_LT(worst, 5e-3f);

  const fs::path never = dir / "never.mien";
  const testing::RunResult missing =
    testing::runMien("analyze --shapes " + glb.string() + " --animation Dance -o " + never.string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("no morph-weight animation named \"Dance\""), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("Talk"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(never));
}

} // namespace
} // namespace mien
