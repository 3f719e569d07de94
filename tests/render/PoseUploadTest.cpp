// A new pose reaches the card as new vertex buffers only: the index buffers stay (VTK 9.1 rebuilt
// them on every pose, see PoseMapper.h), and what is drawn is still exactly the posed face.

#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"
#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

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
    document_ = model::defaultDocument({.triangles = 8000});
    set_ = document_.buildPrimitives();
    evaluator_ = std::make_unique<model::PoseEvaluator>(document_.face);
  }

  model::PosedFace posed(const char* expression)
  {
    model::PosedFace out;
    evaluator_->evaluate(values(expression), out);
    return out;
  }
  model::PrimitiveValues values(const char* expression) const
  {
    return expression ? model::toValues(*document_.library.find(expression), set_) : set_.defaults();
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

  model::Document document_;
  model::PrimitiveSet set_;
  std::unique_ptr<model::PoseEvaluator> evaluator_;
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

// The bounds (the renderer's clipping range comes from them) are those of the points the cells
// use, as VTK's own, and follow the points as they move and the cells as they change.
TEST(PoseMapperBounds, AreThoseOfThePointsTheCellsUseAndFollowThem)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 2, 0);
  points->InsertNextPoint(50, 50, 50); // used by no cell
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType triangle[3] = {0, 1, 2};
  cells->InsertNextCell(3, triangle);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  auto mapper = vtkSmartPointer<PoseMapper>::New();
  mapper->SetInputData(poly);
  const auto bounds = [&] {
    std::array<double, 6> b{};
    mapper->GetBounds(b.data());
    return b;
  };
  EXPECT_EQ(bounds(), (std::array<double, 6>{0, 1, 0, 2, 0, 0}));
  points->SetPoint(1, 3, -1, 4); // a pose moves a used point
  points->Modified();
  EXPECT_EQ(bounds(), (std::array<double, 6>{0, 3, -1, 2, 0, 4}));
  double cellsBounds[6];
  poly->GetCellsBounds(cellsBounds);
  EXPECT_EQ(bounds(), (std::array<double, 6>{cellsBounds[0], cellsBounds[1], cellsBounds[2], cellsBounds[3],
                                             cellsBounds[4], cellsBounds[5]}));
  auto all = vtkSmartPointer<vtkCellArray>::New(); // new cells (a part shown) use the far point
  const vtkIdType second[3] = {0, 2, 3};
  all->InsertNextCell(3, triangle);
  all->InsertNextCell(3, second);
  poly->SetPolys(all);
  EXPECT_EQ(bounds(), (std::array<double, 6>{0, 50, -1, 50, 0, 50}));
  points->SetPoint(3, 60, 50, 50);
  points->Modified();
  EXPECT_EQ(bounds()[1], 60.0);
}

} // namespace
} // namespace mien::render
