// The VTK viewport hosted in a native child window: it really draws VTK's scene (not an empty
// or garbage framebuffer), and it follows resizes.

#include "GuiTestSupport.h"
#include "gui/ViewportWidget.h"

#include <gtest/gtest.h>

#include <QImage>

#include <vtkActor.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

namespace
{

TEST(ViewportWidget, DrawsTheVtkSceneIntoTheWidget)
{
  mien::gui::ViewportWidget viewport;
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  actor->GetProperty()->LightingOff();
  viewport.renderer()->AddActor(actor);
  viewport.renderer()->ResetCamera();
  viewport.resize(320, 240);
  viewport.show();
  ASSERT_TRUE(mien::testing::waitForFrames(viewport, 1));

  const QImage image = viewport.grabFramebuffer();
  ASSERT_EQ(image.width(), 320);
  ASSERT_EQ(image.height(), 240);
  const QColor centre = image.pixelColor(160, 120);
  EXPECT_GT(centre.red(), 200) << "the red sphere fills the centre";
  EXPECT_LT(centre.green(), 40);
  EXPECT_EQ(centre.alpha(), 255);
  // The corner shows the background gradient, not the sphere and not transparency.
  const QColor corner = image.pixelColor(2, 2);
  EXPECT_LT(corner.red(), 150);
  EXPECT_EQ(corner.alpha(), 255);
  EXPECT_GT(viewport.lastFrameMilliseconds(), 0.0);

  viewport.resize(200, 300);
  const int before = viewport.framesDrawn();
  viewport.requestFrame();
  ASSERT_TRUE(mien::testing::waitForFrames(viewport, before + 1));
  const QImage resized = viewport.grabFramebuffer();
  EXPECT_EQ(resized.width(), 200);
  EXPECT_GT(resized.pixelColor(100, 150).red(), 200);
}

} // namespace
