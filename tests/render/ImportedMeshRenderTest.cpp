// Real meshes other people made (../shared/data: ICT-FaceKit's full head, MediaPipe's canonical
// face) through the OBJ importer and the renderer: their material groups become parts that show
// in their own colours and can be hidden. And our own textured tile: the map_Kd image is drawn.
// The shared data is not shipped; those tests skip without it.

#include "Builtins.h"
#include "Camera.h"
#include "FaceScene.h"
#include "OffscreenRenderer.h"
#include "PoseEvaluator.h"

#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace mien::render
{
namespace
{

namespace fs = std::filesystem;

const fs::path sharedData = fs::path(MIEN_SHARED_DATA);
const fs::path ictHead = sharedData / "ict-facekit" / "generic_neutral_mesh.obj";
const fs::path mediaPipeFace = sharedData / "mediapipe" / "canonical_face_model.obj";

plugin::ImportResult import(const fs::path& file)
{
  static const std::unique_ptr<plugin::Registry> registry = plugin::makeRegistry();
  return plugin::readWith(registry->importerFor(file), file);
}

struct Frame
{
  RgbImage image;
  // Pixels that are not the background gradient (which is blue-grey: blue above red).
  size_t covered() const
  {
    size_t n = 0;
    for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
    {
      const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
      n += !(b > r + 12 && b > g);
    }
    return n;
  }
  // Pixels close to the colour, within `tolerance` on each channel.
  size_t near(int r, int g, int b, int tolerance) const
  {
    size_t n = 0;
    for (size_t i = 0; i + 2 < image.pixels.size(); i += 3)
    {
      n += std::abs(image.pixels[i] - r) <= tolerance && std::abs(image.pixels[i + 1] - g) <= tolerance &&
           std::abs(image.pixels[i + 2] - b) <= tolerance;
    }
    return n;
  }
};

// One window for every render (each window is an X connection and a GL context).
OffscreenRenderer& window()
{
  static OffscreenRenderer renderer(300, 300);
  return renderer;
}

Frame renderFace(const Face& face, const DisplaySettings& display, CameraPreset camera = CameraPreset::Front)
{
  OffscreenRenderer& renderer = window();
  renderer.renderer()->RemoveAllViewProps();
  FaceScene scene(face);
  scene.setDisplay(display);
  PosedFace posed;
  const PrimitiveValues values = PrimitiveSet(face.rig).defaults();
  PoseEvaluator(face).evaluate(values, posed);
  scene.setPose(posed, values);
  scene.addTo(renderer.renderer());
  applyCameraPreset(renderer.renderer(), camera);
  EXPECT_TRUE(scene.warnings().empty()) << scene.warnings().front();
  return {renderer.grab()};
}

TEST(ImportedMeshRender, IctHeadShowsItsPartsAndHidesThemOnDemand)
{
  if (!fs::is_regular_file(ictHead))
  {
    GTEST_SKIP() << "ICT-FaceKit's head is not at " << ictHead << " (it is not shipped)";
  }
  const plugin::ImportResult result = import(ictHead);
  const Face& face = result.document.face;
  ASSERT_EQ(face.mesh.vertexCount(), 26719);
  ASSERT_EQ(face.parts.size(), 12u);
  EXPECT_EQ(face.uvs.cols(), 26719);
  const auto part = [&](const std::string& name) {
    return std::find_if(face.parts.begin(), face.parts.end(), [&](const MeshPart& p) { return p.name == name; });
  };
  ASSERT_NE(part("M_Face"), face.parts.end());
  ASSERT_NE(part("M_EyeLashes"), face.parts.end());
  ASSERT_TRUE(part("M_GumsTongue")->colour.has_value());
  EXPECT_FLOAT_EQ((*part("M_GumsTongue")->colour)[0], 0.30f); // Kd from the .mtl

  DisplaySettings display;
  const Frame all = renderFace(face, display, CameraPreset::ThreeQuarter);
  // The whole head fills a good part of the frame, in the material's grey (Kd 0.6 lit).
  EXPECT_GT(all.covered(), 300u * 300u / 5);
  // The lashes (Kd 0) draw black; hiding them (and the eye's occlusion shells) leaves no black.
  const size_t black = all.near(0, 0, 0, 12);
  EXPECT_GT(black, 50u);
  display.hiddenParts = {"M_EyeLashes", "M_EyeOcclusion", "M_LacrimalFluid", "M_EyeBlend"};
  const Frame hidden = renderFace(face, display, CameraPreset::ThreeQuarter);
  EXPECT_LT(hidden.near(0, 0, 0, 12), black / 10);
  // Hiding the face and the back of the head bares the inner parts: the gums' red (Kd 0.3 0.03
  // 0.06), which the closed mouth hid, and the white teeth and eyeballs.
  const auto gums = [](const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i + 2 < f.image.pixels.size(); i += 3)
    {
      const int r = f.image.pixels[i], g = f.image.pixels[i + 1], b = f.image.pixels[i + 2];
      n += r > 60 && r > g + 40 && r > b + 30;
    }
    return n;
  };
  EXPECT_LT(gums(all), 20u);
  display.hiddenParts = {"M_Face", "M_BackHead"};
  const Frame inner = renderFace(face, display);
  EXPECT_GT(gums(inner), 1000u);
  EXPECT_GT(inner.near(200, 200, 200, 45), 500u); // teeth (Kd 0.8) lit
}

TEST(ImportedMeshRender, MediaPipeFaceRendersAsOneSkin)
{
  if (!fs::is_regular_file(mediaPipeFace))
  {
    GTEST_SKIP() << "MediaPipe's canonical face is not at " << mediaPipeFace << " (it is not shipped)";
  }
  const plugin::ImportResult result = import(mediaPipeFace);
  const Face& face = result.document.face;
  ASSERT_EQ(face.mesh.vertexCount(), 468);
  EXPECT_EQ(face.uvs.cols(), 468);
  EXPECT_TRUE(face.parts.empty());
  const Frame frame = renderFace(face, {});
  EXPECT_GT(frame.covered(), 300u * 300u / 6);
}

TEST(ImportedMeshRender, TheMaterialsTextureIsDrawnOnItsUvsAndTintedByPartColours)
{
  const fs::path tile = fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "tile.obj";
  const plugin::ImportResult result = import(tile);
  const Face& face = result.document.face;
  ASSERT_EQ(face.baseColourTexture, tile.parent_path() / "checker.png");
  ASSERT_EQ(face.parts.size(), 2u);
  DisplaySettings display;
  const Frame textured = renderFace(face, display);
  // The checker's red cells on the left half (white material), lit: strongly red pixels.
  const auto red = [](const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i + 2 < f.image.pixels.size(); i += 3)
    {
      n += f.image.pixels[i] > 120 && f.image.pixels[i + 1] < 60 && f.image.pixels[i + 2] < 60;
    }
    return n;
  };
  EXPECT_GT(red(textured), 300u * 300u / 20);
  display.showTexture = false;
  const Frame plain = renderFace(face, display);
  EXPECT_EQ(red(plain), 0u);
  // The "paint" part is blue (Kd 0.2 0.35 0.8) whether textured or not; hiding it removes it.
  const auto blue = [](const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i + 2 < f.image.pixels.size(); i += 3)
    {
      n += f.image.pixels[i + 2] > 120 && f.image.pixels[i] < 90 && f.image.pixels[i + 2] > f.image.pixels[i + 1] + 40;
    }
    return n;
  };
  EXPECT_GT(blue(plain), 300u * 300u / 20);
  display.hiddenParts = {"paint"};
  EXPECT_LT(blue(renderFace(face, display)), blue(plain) / 20);
}

} // namespace
} // namespace mien::render
