// The default look: the skin material in the skin's shader (and its grain), the three-point lights, the normals
// display's sampling and the see-through wireframe.

#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/Lighting.h"
#include "render/NormalSample.h"
#include "render/OffscreenRenderer.h"
#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace mien::render
{
namespace
{

class SkinLook : public ::testing::Test
{
protected:
  void SetUp() override
  {
    document_ = model::defaultDocument({.triangles = 8000});
    set_ = document_.buildPrimitives();
    model::PoseEvaluator evaluator(document_.face);
    evaluator.evaluate(set_.defaults(), posed_);
  }

  // The default face at rest in `display`, rendered at 200x200 from the front.
  RgbImage render(const DisplaySettings& display, bool* material = nullptr, int* normals = nullptr,
                  bool* grain = nullptr)
  {
    OffscreenRenderer renderer(200, 200);
    FaceScene scene(document_.face);
    scene.setDisplay(display);
    scene.setPose(posed_, set_.defaults());
    scene.addTo(renderer.renderer());
    applyCameraPreset(renderer.renderer(), CameraPreset::Front);
    RgbImage image = renderer.grab();
    if (material)
    {
      *material = scene.skinMaterialInUse();
    }
    if (normals)
    {
      *normals = scene.normalsShown();
    }
    if (grain)
    {
      *grain = scene.skinGrainInUse();
    }
    return image;
  }

  model::Document document_;
  model::PrimitiveSet set_;
  model::PosedFace posed_;
};

double meanBrightness(const RgbImage& image)
{
  return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0) / static_cast<double>(image.pixels.size());
}

TEST_F(SkinLook, TheLitModesShadeTheSkinWithTheSkinMaterialAndTheUnlitOnesDoNot)
{
  {
    bool material = false;
    bool grain = false;
    render({.subdivision = 1, .hiddenParts = {}}, &material, nullptr, &grain);
    EXPECT_TRUE(material && grain) << "subdivided: the rest positions go through the subdivision";
  }
  for (DisplayMode mode : {DisplayMode::Smooth, DisplayMode::Flat, DisplayMode::Wireframe})
  {
    bool material = false;
    bool grain = false;
    render({.mode = mode, .hiddenParts = {}}, &material, nullptr, &grain);
    EXPECT_TRUE(material) << displayModeName(mode)
                          << ": VTK's lighting code was not found, so the skin is lit as plastic";
    EXPECT_TRUE(grain) << displayModeName(mode) << ": the sheen has no grain";
  }
  for (DisplayMode mode : {DisplayMode::Comic, DisplayMode::WireframeXray})
  {
    bool material = true;
    render({.mode = mode, .hiddenParts = {}}, &material);
    EXPECT_FALSE(material) << displayModeName(mode) << " is unlit";
  }
}

// Light that scatters under the skin comes out red, so the skin material's shadows edge warm:
// red leads green by more in the half-lit skin than in the lit skin. (VTK's Phong, the same
// colour under the same lights, keeps the ratio or lowers it in the cool fill's shadow.)
TEST_F(SkinLook, ShadowsOnTheSkinAreWarmerThanItsLight)
{
  model::Face plain = document_.face;
  plain.skinColours.resize(3, 0); // the material's one colour: no hair, lips or flush
  OffscreenRenderer renderer(200, 200);
  FaceScene scene(plain);
  scene.setDisplay({.showLeftEye = false, .showRightEye = false, .hiddenParts = {}});
  scene.setPose(posed_, set_.defaults());
  scene.addTo(renderer.renderer());
  applyCameraPreset(renderer.renderer(), CameraPreset::ThreeQuarter);
  const RgbImage image = renderer.grab();
  ASSERT_TRUE(scene.skinMaterialInUse());
  double litRed = 0, litGreen = 0, shadeRed = 0, shadeGreen = 0;
  for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
  {
    const double r = image.pixels[i];
    const double g = image.pixels[i + 1];
    const double b = image.pixels[i + 2];
    if (r <= b + 15) // the background is bluish grey; the skin is not
    {
      continue;
    }
    if (r > 170)
    {
      litRed += r;
      litGreen += g;
    }
    else if (r > 40 && r < 120)
    {
      shadeRed += r;
      shadeGreen += g;
    }
  }
  ASSERT_GT(litGreen, 0);
  ASSERT_GT(shadeGreen, 0);
  EXPECT_GT(shadeRed / shadeGreen, litRed / litGreen + 0.08)
    << "lit " << litRed / litGreen << ", half-lit " << shadeRed / shadeGreen;
}

TEST(SkinMaterial, WrapsRedFurthestAndDeclaresEveryLight)
{
  const std::string code = PoseMapper::skinLightingCode(3);
  for (const char* light : {"lightDirectionVC0", "lightDirectionVC1", "lightDirectionVC2", "lightColor2"})
  {
    EXPECT_NE(code.find(light), std::string::npos) << light;
  }
  EXPECT_EQ(code.find("lightDirectionVC3"), std::string::npos);
  EXPECT_NE(code.find("gl_FragData[0]"), std::string::npos);
}

// How much the well-lit pixels' green differs from the mean of their neighbours two pixels away:
// small on a smooth shading (its curvature, rounding), more where the sheen is broken up.
double grainOf(const RgbImage& image)
{
  const auto green = [&](int x, int y) {
    return static_cast<double>(image.pixels[3 * (static_cast<size_t>(y) * image.width + x) + 1]);
  };
  double sum = 0;
  int count = 0;
  for (int y = 2; y + 2 < image.height; ++y)
  {
    for (int x = 2; x + 2 < image.width; ++x)
    {
      // Only lit skin inside the outline: not the shade, nor the background (bluish grey; the
      // skin is not), nor the outline's edge.
      const auto lit = [&](int px, int py) {
        const size_t i = 3 * (static_cast<size_t>(py) * image.width + px);
        return image.pixels[i + 1] >= 140 && image.pixels[i] > image.pixels[i + 2] + 15;
      };
      if (!lit(x, y) || !lit(x - 2, y) || !lit(x + 2, y) || !lit(x, y - 2) || !lit(x, y + 2))
      {
        continue;
      }
      sum += std::fabs(green(x, y) - 0.25 * (green(x - 2, y) + green(x + 2, y) + green(x, y - 2) + green(x, y + 2)));
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

// The skin material's grain breaks up its sheen: a lit sphere in the skin's colour with the grain
// varies from pixel to pixel about twice as much as without it (a smooth Blinn lobe), and the
// grain is only in the shader while its array is in the input.
TEST(SkinMaterial, TheGrainBreaksUpTheSheen)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(100);
  source->SetThetaResolution(160);
  source->SetPhiResolution(160);
  source->Update();
  vtkPolyData* sphere = source->GetOutput();
  vtkNew<vtkFloatArray> rest;
  rest->SetName("SkinRest");
  rest->SetNumberOfComponents(3);
  rest->SetNumberOfTuples(sphere->GetNumberOfPoints());
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    rest->SetTuple(i, sphere->GetPoint(i));
  }
  sphere->GetPointData()->AddArray(rest);
  const auto shade = [&](const std::string& array, bool* inUse) {
    OffscreenRenderer renderer(240, 240);
    vtkNew<PoseMapper> mapper;
    mapper->SetInputData(sphere);
    mapper->setSkinShading(true);
    mapper->setSkinGrain(array, 0.35f);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.69, 0.60);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(12);
    renderer.renderer()->AddActor(actor);
    renderer.renderer()->ResetCamera();
    RgbImage image = renderer.grab();
    *inUse = mapper->skinGrainInUse();
    EXPECT_TRUE(mapper->skinShaderInUse());
    return image;
  };
  bool grainy = false;
  bool smooth = true;
  const double with = grainOf(shade("SkinRest", &grainy));
  const double without = grainOf(shade("", &smooth));
  EXPECT_TRUE(grainy);
  EXPECT_FALSE(smooth);
  bool missing = true;
  shade("NoSuchArray", &missing);
  EXPECT_FALSE(missing) << "no grain without its array";
  EXPECT_GT(with, 1.6 * without + 0.1) << "with the grain " << with << ", without " << without;
}

// A skin shader that does not build (here: a grain frequency written as "inf") leaves the mapper
// on VTK's own lighting: the sphere is still drawn, lit.
TEST(SkinMaterial, AShaderThatDoesNotBuildFallsBackToVtksLighting)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(100);
  source->Update();
  vtkPolyData* sphere = source->GetOutput();
  vtkNew<vtkFloatArray> rest;
  rest->DeepCopy(sphere->GetPoints()->GetData());
  rest->SetName("SkinRest");
  sphere->GetPointData()->AddArray(rest);
  OffscreenRenderer renderer(120, 120);
  vtkNew<PoseMapper> mapper;
  mapper->SetInputData(sphere);
  mapper->setSkinShading(true);
  mapper->setSkinGrain("SkinRest", std::numeric_limits<float>::infinity());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.69, 0.60);
  renderer.renderer()->AddActor(actor);
  renderer.renderer()->ResetCamera();
  const RgbImage image = renderer.grab();
  EXPECT_TRUE(mapper->skinShaderFailed());
  EXPECT_FALSE(mapper->skinShaderInUse());
  size_t skin = 0;
  for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
  {
    skin += image.pixels[i] > image.pixels[i + 2] + 30 && image.pixels[i] > 120 ? 1 : 0;
  }
  EXPECT_GT(skin, 2000u) << "the sphere is drawn";
}

TEST(Lights, TheDefaultIsAKeyAFillAndARimWithNoHeadlight)
{
  const std::vector<KitLight> kit = threePointKit(LightPreset::studio);
  ASSERT_EQ(kit.size(), 3u);
  EXPECT_STREQ(kit[0].role, "key");
  EXPECT_STREQ(kit[1].role, "fill");
  EXPECT_STREQ(kit[2].role, "rim");
  EXPECT_GT(kit[0].intensity, 2 * kit[1].intensity) << "a fill as bright as the key flattens the forms";
  EXPECT_GT(kit[0].elevation, 15) << "the key is above the eyes: the nose and brows cast shade";
  EXPECT_LT(kit[0].azimuth * kit[1].azimuth, 0) << "key and fill from opposite sides";
  EXPECT_GT(std::fabs(kit[2].azimuth), 90) << "the rim is behind the head";

  vtkNew<vtkRenderer> renderer;
  applyLightPreset(renderer, LightPreset::studio);
  vtkLightCollection* lights = renderer->GetLights();
  ASSERT_EQ(lights->GetNumberOfItems(), 3);
  lights->InitTraversal();
  int behind = 0;
  while (vtkLight* light = lights->GetNextItem())
  {
    EXPECT_TRUE(light->LightTypeIsCameraLight()) << "the lights follow the camera";
    EXPECT_FALSE(light->GetPositional());
    EXPECT_FALSE(light->LightTypeIsHeadlight());
    behind += light->GetPosition()[2] < 0 ? 1 : 0; // camera coordinates: the viewer is at +z
  }
  EXPECT_EQ(behind, 1);
  for (LightPreset preset : {LightPreset::left, LightPreset::right, LightPreset::top, LightPreset::soft})
  {
    EXPECT_EQ(threePointKit(preset).size(), 3u) << lightPresetName(preset);
  }
}

TEST(NormalSample, OneInNSpreadEvenlyWithoutStripes)
{
  // A grid of 120 columns by 100 rows, numbered row by row (as the head's grid is).
  const int columns = 120;
  const int rows = 100;
  Eigen::Matrix3Xf points(3, columns * rows);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      points.col(r * columns + c) = Eigen::Vector3f(static_cast<float>(c), static_cast<float>(r), 0.0f);
    }
  }
  for (int every : {1, 3, 8, 10, 40})
  {
    const std::vector<unsigned char> shown = normalSample(points, every);
    ASSERT_EQ(shown.size(), static_cast<size_t>(columns * rows));
    const int count = static_cast<int>(std::count(shown.begin(), shown.end(), 1));
    EXPECT_EQ(count, (columns * rows + every - 1) / every) << every;
    // Spread: every 20x20 block holds about 400 / every of them; a stride along the numbering
    // (columns divisible by `every`) would put them all in a few columns.
    std::set<int> columnsUsed;
    for (int v = 0; v < columns * rows; ++v)
    {
      if (shown[static_cast<size_t>(v)])
      {
        columnsUsed.insert(v % columns);
      }
    }
    EXPECT_GT(static_cast<int>(columnsUsed.size()), columns * 3 / 4) << every;
    for (int br = 0; br < rows; br += 20)
    {
      for (int bc = 0; bc < columns; bc += 20)
      {
        int inBlock = 0;
        for (int r = br; r < br + 20; ++r)
        {
          for (int c = bc; c < bc + 20; ++c)
          {
            inBlock += shown[static_cast<size_t>(r * columns + c)];
          }
        }
        const double expected = 400.0 / every;
        EXPECT_GT(inBlock, 0.5 * expected) << every << " at " << br << "," << bc;
        EXPECT_LT(inBlock, 1.5 * expected + 1) << every << " at " << br << "," << bc;
      }
    }
  }
}

TEST(NormalSample, TheAutomaticStrideKeepsAReadableCount)
{
  EXPECT_EQ(normalStride(0, 500), 1);
  EXPECT_EQ(normalStride(0, autoNormalCount), 1);
  EXPECT_EQ(normalStride(0, 15000), 13);
  EXPECT_EQ(normalStride(5, 15000), 5);
  EXPECT_EQ(normalStride(1, 15000), 1);
  for (int n : {2000, 15000, 200000})
  {
    const int shown = (n + normalStride(0, n) - 1) / normalStride(0, n);
    EXPECT_LE(shown, autoNormalCount) << n;
    EXPECT_GT(shown, autoNormalCount / 2) << n;
  }
}

TEST_F(SkinLook, TheNormalsDisplayDrawsOneInNAndAReadableNumberByDefault)
{
  const auto blue = [](const RgbImage& image) {
    size_t count = 0;
    for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
    {
      const int r = image.pixels[i];
      const int b = image.pixels[i + 2];
      count += b > 150 && b > r + 60 ? 1 : 0;
    }
    return count;
  };
  EXPECT_EQ(blue(render({.mode = DisplayMode::Points,
                         .showFace = false,
                         .showLeftEye = false,
                         .showRightEye = false,
                         .hiddenParts = {}})),
            0u)
    << "nothing blue without the normals";
  const int n = document_.face.mesh.vertexCount();
  int all = 0;
  int sparse = 0;
  int automatic = 0;
  const RgbImage allImage = render({.mode = DisplayMode::Points,
                                    .showNormals = true,
                                    .normalsEvery = 1,
                                    .showFace = false,
                                    .showLeftEye = false,
                                    .showRightEye = false,
                                    .hiddenParts = {}},
                                   nullptr, &all);
  const RgbImage sparseImage = render({.mode = DisplayMode::Points,
                                       .showNormals = true,
                                       .normalsEvery = 16,
                                       .showFace = false,
                                       .showLeftEye = false,
                                       .showRightEye = false,
                                       .hiddenParts = {}},
                                      nullptr, &sparse);
  render({.showNormals = true, .showLeftEye = false, .showRightEye = false, .hiddenParts = {}}, nullptr, &automatic);
  EXPECT_EQ(all, n);
  EXPECT_EQ(sparse, (n + 15) / 16);
  EXPECT_EQ(automatic, (n + normalStride(0, n) - 1) / normalStride(0, n));
  EXPECT_LE(automatic, autoNormalCount);
  EXPECT_GT(blue(sparseImage), 500u) << "the sampled normals are drawn";
  EXPECT_NE(blue(sparseImage), blue(allImage));
}

TEST_F(SkinLook, TheSeeThroughWireframeIsFaintAndShowsTheEdgesBehind)
{
  const DisplaySettings noEyes{.showLeftEye = false, .showRightEye = false, .hiddenParts = {}};
  DisplaySettings wire = noEyes;
  wire.mode = DisplayMode::Wireframe;
  DisplaySettings xray = noEyes;
  xray.mode = DisplayMode::WireframeXray;
  const RgbImage background =
    render({.showFace = false, .showLeftEye = false, .showRightEye = false, .hiddenParts = {}});
  const RgbImage opaque = render(wire);
  const RgbImage through = render(xray);
  // Unlit and one colour: its pixels are bluish grey, never the skin's warm colours.
  size_t warm = 0;
  size_t changed = 0;
  for (size_t i = 0; i + 2 < through.pixels.size(); i += 3)
  {
    const bool differs = through.pixels[i] != background.pixels[i] || through.pixels[i + 2] != background.pixels[i + 2];
    changed += differs ? 1 : 0;
    warm += differs && through.pixels[i] > through.pixels[i + 2] + 10 ? 1 : 0;
  }
  EXPECT_GT(changed, 2000u) << "the edges are drawn";
  EXPECT_EQ(warm, 0u) << "no skin colour in the see-through wireframe";
  EXPECT_NE(meanBrightness(opaque), meanBrightness(through));
}

} // namespace
} // namespace mien::render
