// A new pose reaches the card as new vertex buffers only: the index buffers stay (VTK 9.1 rebuilt
// them on every pose, see PoseMapper.h), and what is drawn is still exactly the posed face.

#include "Camera.h"
#include "DefaultFace.h"
#include "FaceScene.h"
#include "OffscreenRenderer.h"
#include "PoseEvaluator.h"
#include "PoseMapper.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace mien::render
{
namespace
{

// The index-buffer builds of every PoseMapper in the renderer, in actor order.
std::vector<int> indexBufferBuilds(vtkRenderer* renderer)
{
  std::vector<int> builds;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    if (auto* mapper = PoseMapper::SafeDownCast(actor->GetMapper()))
    {
      builds.push_back(mapper->indexBufferBuilds());
    }
  }
  return builds;
}

size_t differingBytes(const RgbImage& a, const RgbImage& b)
{
  if (a.pixels.size() != b.pixels.size())
  {
    return std::max(a.pixels.size(), b.pixels.size());
  }
  size_t count = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
  {
    count += a.pixels[i] != b.pixels[i] ? 1 : 0;
  }
  return count;
}

class PoseUpload : public ::testing::Test
{
protected:
  void SetUp() override
  {
    document_ = defaultDocument({.triangles = 8000});
    set_ = document_.primitives();
    evaluator_ = std::make_unique<PoseEvaluator>(document_.face);
  }

  PosedFace posed(const char* expression)
  {
    PosedFace out;
    evaluator_->evaluate(values(expression), out);
    return out;
  }
  PrimitiveValues values(const char* expression) const
  {
    return expression ? toValues(*document_.library.find(expression), set_) : set_.defaults();
  }

  // A scene shown in `renderer` at the neutral pose, rendered once.
  std::unique_ptr<FaceScene> showNeutral(OffscreenRenderer& renderer)
  {
    auto scene = std::make_unique<FaceScene>(document_.face);
    scene->setPose(posed(nullptr), values(nullptr));
    scene->addTo(renderer.renderer());
    applyCameraPreset(renderer.renderer(), CameraPreset::ThreeQuarter);
    renderer.render();
    return scene;
  }

  Document document_;
  PrimitiveSet set_;
  std::unique_ptr<PoseEvaluator> evaluator_;
};

TEST_F(PoseUpload, NewPosesKeepTheIndexBuffersAndDrawThePose)
{
  OffscreenRenderer renderer(300, 300);
  std::unique_ptr<FaceScene> scene = showNeutral(renderer);
  const std::vector<int> before = indexBufferBuilds(renderer.renderer());
  ASSERT_GE(before.size(), 3u) << "the skin and both eyes draw through a PoseMapper";
  EXPECT_TRUE(std::all_of(before.begin(), before.end(), [](int n) { return n <= 1; }));

  // Sadness keeps the mouth shut, so the same actors draw in every frame.
  for (const char* expression : {"Sadness", "Anger", "Sadness", "Disgust"})
  {
    scene->setPose(posed(expression), values(expression));
    renderer.render();
  }
  EXPECT_EQ(indexBufferBuilds(renderer.renderer()), before);

  // What is drawn is the last pose: the same pixels as a scene that showed it from the start.
  OffscreenRenderer fresh(300, 300);
  FaceScene direct(document_.face);
  direct.setPose(posed("Disgust"), values("Disgust"));
  direct.addTo(fresh.renderer());
  fresh.renderer()->GetActiveCamera()->DeepCopy(renderer.renderer()->GetActiveCamera());
  fresh.renderer()->ResetCameraClippingRange();
  renderer.renderer()->ResetCameraClippingRange();
  renderer.render();
  fresh.render();
  const RgbImage expected = fresh.grab();
  EXPECT_EQ(differingBytes(renderer.grab(), expected), 0);
  // ... and not the neutral face's.
  scene->setPose(posed(nullptr), values(nullptr));
  renderer.render();
  EXPECT_GT(differingBytes(renderer.grab(), expected), 1000);
}

TEST_F(PoseUpload, WhatTheIndexBuffersAreMadeOfStillRebuildsThem)
{
  OffscreenRenderer renderer(200, 200);
  std::unique_ptr<FaceScene> scene = showNeutral(renderer);
  const std::vector<int> before = indexBufferBuilds(renderer.renderer());
  DisplaySettings display = scene->display();
  display.mode = DisplayMode::Wireframe; // triangles become lines: new indices
  scene->setDisplay(display);
  renderer.render();
  const std::vector<int> after = indexBufferBuilds(renderer.renderer());
  ASSERT_EQ(after.size(), before.size());
  EXPECT_GT(after.front(), before.front()) << "the skin's index buffer must follow the representation";
}

} // namespace
} // namespace mien::render
