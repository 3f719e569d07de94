// Picking on a real render of the default face (needs an X server, like every VTK render).

#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"

#include <vtkRenderer.h>

#include <gtest/gtest.h>

namespace mien::render
{
namespace
{

class Picking : public ::testing::Test
{
protected:
  void SetUp() override
  {
    document_ = model::defaultDocument({.triangles = 8000});
    scene_ = std::make_unique<FaceScene>(document_.face);
    model::PosedFace posed;
    const model::PrimitiveValues values = document_.buildPrimitives().defaults();
    model::PoseEvaluator(document_.face).evaluate(values, posed);
    scene_->setPose(posed, values);
    scene_->addTo(renderer_.renderer());
    applyCameraPreset(renderer_.renderer(), CameraPreset::Front);
    renderer_.render();
  }
  Eigen::Vector2d project(const Eigen::Vector3f& p)
  {
    vtkRenderer* r = renderer_.renderer();
    r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    r->WorldToDisplay();
    return {r->GetDisplayPoint()[0], r->GetDisplayPoint()[1]};
  }

  model::Document document_;
  OffscreenRenderer renderer_{400, 400};
  std::unique_ptr<FaceScene> scene_;
};

TEST_F(Picking, FindsTheSkinVertexUnderThePoint)
{
  // The nose tip: the skin vertex furthest forward.
  Eigen::Index tip = 0;
  document_.face.mesh.restPositions().row(2).maxCoeff(&tip);
  const Eigen::Vector2d at = project(document_.face.mesh.restPositions().col(tip));
  const Pick pick = scene_->pick(renderer_.renderer(), at.x(), at.y());
  ASSERT_EQ(pick.kind, Pick::Kind::Vertex);
  EXPECT_LT((document_.face.mesh.restPositions().col(pick.index) - document_.face.mesh.restPositions().col(tip)).norm(),
            4.0f);
  EXPECT_EQ(scene_->pick(renderer_.renderer(), 2, 2).kind, Pick::Kind::None); // the background corner
}

TEST_F(Picking, FindsTagsAndMuscleHandles)
{
  // A vertex of the jaw tag with full weight (the chin) reports the tag.
  const model::Tag* jaw = document_.face.tags.find("jaw");
  ASSERT_NE(jaw, nullptr);
  const auto full = std::find(jaw->weights.begin(), jaw->weights.end(), 1.0f) - jaw->weights.begin();
  const Eigen::Vector2d chin =
    project(document_.face.mesh.restPositions().col(jaw->vertices[static_cast<size_t>(full)]));
  const Pick onChin = scene_->pick(renderer_.renderer(), chin.x(), chin.y());
  ASSERT_EQ(onChin.kind, Pick::Kind::Vertex);
  EXPECT_EQ(document_.face.tags.tags()[static_cast<size_t>(onChin.tag)].name, "jaw");

  DisplaySettings display;
  display.showMuscles = true;
  scene_->setDisplay(display);
  renderer_.render();
  // A head no other muscle's is near (at the mouth's corner several muscles meet, as at the
  // modiolus they do).
  const int frontalis = document_.face.rig.findMuscle("Left_Frontalis_Major");
  ASSERT_GE(frontalis, 0);
  const Eigen::Vector2d head = project(document_.face.rig.muscles[static_cast<size_t>(frontalis)].head);
  const Pick onHead = scene_->pick(renderer_.renderer(), head.x() + 2, head.y() - 1);
  EXPECT_EQ(onHead.kind, Pick::Kind::MuscleHead);
  EXPECT_EQ(onHead.index, frontalis);
}

// A rig with every kind renders, poses, selects and picks without trouble: only the linear
// muscles have arrows and handles for now, so a sphincter's or sheet's (unused) head and tail at
// the origin are never picked, and selecting one shows no linear cone.
TEST(MixedRigScene, RendersPosesSelectsAndPicksEveryKind)
{
  model::Document document = model::defaultDocument({.triangles = 8000});
  model::Muscle mouth;
  mouth.name = "Test_Sphincter";
  mouth.kind = model::MuscleKind::Sphincter;
  const Eigen::Vector3f front = document.face.mesh.restPositions().col(0);
  mouth.sphincter.centre = front;
  mouth.sphincter.semiAxisX = 0.3f;
  mouth.sphincter.semiAxisY = 0.2f;
  mouth.sphincter.depth = 0.2f;
  model::Muscle brow;
  brow.name = "Test_Sheet";
  brow.kind = model::MuscleKind::Sheet;
  brow.sheet.origin = front;
  document.face.rig.muscles.push_back(mouth);
  document.face.rig.muscles.push_back(brow);
  const int first = static_cast<int>(document.face.rig.muscles.size()) - 2;

  FaceScene scene(document.face);
  OffscreenRenderer renderer(300, 300);
  scene.addTo(renderer.renderer());
  applyCameraPreset(renderer.renderer(), CameraPreset::Front);
  DisplaySettings display;
  display.showMuscles = true;
  scene.setDisplay(display);
  model::PrimitiveValues values = document.buildPrimitives().defaults();
  values[static_cast<size_t>(first)] = 0.8f;
  values[static_cast<size_t>(first) + 1] = -0.5f;
  model::PosedFace posed;
  model::PoseEvaluator(document.face).evaluate(values, posed);
  EXPECT_TRUE(posed.positions.allFinite());
  scene.setPose(posed, values);
  scene.rigChanged();
  for (int m = 0; m < static_cast<int>(document.face.rig.muscles.size()); ++m)
  {
    scene.setSelectedMuscle(m);
    renderer.render();
  }
  renderer.renderToCompletion();

  vtkRenderer* r = renderer.renderer();
  r->SetWorldPoint(0, 0, 0, 1.0);
  r->WorldToDisplay();
  const Pick atOrigin = scene.pick(r, r->GetDisplayPoint()[0], r->GetDisplayPoint()[1]);
  EXPECT_TRUE(atOrigin.index < first ||
              (atOrigin.kind != Pick::Kind::MuscleHead && atOrigin.kind != Pick::Kind::MuscleTail))
    << "picked muscle " << atOrigin.index;
}

} // namespace
} // namespace mien::render
