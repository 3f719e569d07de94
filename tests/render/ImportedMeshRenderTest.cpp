// Real meshes other people made (../shared/data: ICT-FaceKit's full head, MediaPipe's canonical
// face) through the OBJ importer and the renderer: their material groups become parts that show
// in their own colours and can be hidden. And our own textured tile: the map_Kd image is drawn.
// The shared data is not shipped; those tests skip without it.

#include "builtins/Builtins.h"
#include "model/base/AtomicFile.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"

#include "render/SkinSurface.h"

#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkPNGReader.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace mien::render
{
namespace
{

namespace fs = std::filesystem;

const fs::path sharedData = fs::path(MIEN_SHARED_DATA);
const fs::path ictHead = sharedData / "ict-facekit" / "generic_neutral_mesh.obj";
const fs::path mediaPipeFace = sharedData / "mediapipe" / "canonical_face_model.obj";

const plugin::Registry& registry()
{
  static const std::unique_ptr<plugin::Registry> registry = plugin::makeRegistry();
  return *registry;
}

plugin::ImportResult import(const fs::path& file)
{
  return plugin::readWith(registry().importerFor(file), file);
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

Frame renderFace(const model::Face& face, const DisplaySettings& display, CameraPreset camera = CameraPreset::Front)
{
  OffscreenRenderer& renderer = window();
  renderer.renderer()->RemoveAllViewProps();
  FaceScene scene(face);
  scene.setDisplay(display);
  model::PosedFace posed;
  const model::PrimitiveValues values = model::PrimitiveSet(face.rig).defaults();
  model::PoseEvaluator(face).evaluate(values, posed);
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
  const model::Face& face = result.document.face;
  ASSERT_EQ(face.mesh.vertexCount(), 26719);
  ASSERT_EQ(face.parts.size(), 12u);
  EXPECT_EQ(face.uvs.cols(), 26719);
  const auto part = [&](const std::string& name) {
    return std::find_if(face.parts.begin(), face.parts.end(), [&](const model::MeshPart& p) { return p.name == name; });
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
  const model::Face& face = result.document.face;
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
  const model::Face& face = result.document.face;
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

// The checker embedded in a GLB (our exporter's, from the tile) comes in through Assimp as PNG
// bytes only, no file, and is decoded from memory for the render.
TEST(ImportedMeshRender, AnImageEmbeddedInAGlbIsDrawn)
{
  const fs::path tile = fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "tile.obj";
  const fs::path glb = fs::temp_directory_path() / ("mien-embedded-" + std::to_string(::getpid()) + ".glb");
  {
    const model::Document doc = import(tile).document;
    model::PosedFace posed;
    model::PoseEvaluator(doc.face).evaluate(model::PrimitiveSet(doc.face.rig).defaults(), posed);
    plugin::writeWith(registry().exporterFor(glb), doc, posed, glb, {});
  }
  const plugin::ImportResult result = import(glb);
  fs::remove(glb);
  const model::Face& face = result.document.face;
  ASSERT_FALSE(face.baseColourImage.empty());
  ASSERT_TRUE(face.baseColourTexture.empty());
  DisplaySettings display;
  const auto red = [](const Frame& f) {
    size_t n = 0;
    for (size_t i = 0; i + 2 < f.image.pixels.size(); i += 3)
    {
      n += f.image.pixels[i] > 120 && f.image.pixels[i + 1] < 60 && f.image.pixels[i + 2] < 60;
    }
    return n;
  };
  EXPECT_GT(red(renderFace(face, display)), 300u * 300u / 20) << "the checker's red cells";
  display.showTexture = false;
  EXPECT_EQ(red(renderFace(face, display)), 0u);
}

vtkImageData* imageOf(vtkTexture* texture)
{
  return vtkImageData::SafeDownCast(texture->GetInputDataObject(0, 0));
}

// PNG bytes decode (through libpng) to what VTK's own reader makes of the file, pixel for pixel:
// the same orientation and components.
TEST(ImportedMeshRender, EmbeddedPngDecodesAsVtksReaderReadsTheFile)
{
  const fs::path png = fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "checker.png";
  std::string error;
  const auto texture =
    loadTexture(model::EmbeddedImage{model::ImageFormat::png, model::readFile(png, 1 << 20)}, "checker", error);
  ASSERT_TRUE(texture) << error;
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* expected = reader->GetOutput();
  vtkImageData* actual = imageOf(texture);
  ASSERT_NE(actual, nullptr);
  int a[3], e[3];
  actual->GetDimensions(a);
  expected->GetDimensions(e);
  ASSERT_EQ(std::vector<int>(a, a + 3), std::vector<int>(e, e + 3));
  ASSERT_EQ(actual->GetNumberOfScalarComponents(), expected->GetNumberOfScalarComponents());
  const size_t bytes = static_cast<size_t>(a[0] * a[1] * actual->GetNumberOfScalarComponents());
  EXPECT_EQ(std::memcmp(actual->GetScalarPointer(), expected->GetScalarPointer(), bytes), 0);
}

// JPEG bytes (written here by VTK's JPEG writer: left half red, right half blue) decode from
// memory the right way up.
TEST(ImportedMeshRender, EmbeddedJpegDecodesFromMemory)
{
  auto source = vtkSmartPointer<vtkImageData>::New();
  source->SetDimensions(16, 8, 1);
  source->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 16; ++x)
    {
      auto* p = static_cast<unsigned char*>(source->GetScalarPointer(x, y, 0));
      p[0] = x < 8 ? 255 : 0;
      p[1] = 0;
      p[2] = x < 8 ? 0 : 255;
    }
  }
  auto writer = vtkSmartPointer<vtkJPEGWriter>::New();
  writer->SetInputData(source);
  writer->WriteToMemoryOn();
  writer->SetQuality(100);
  writer->Write();
  vtkUnsignedCharArray* result = writer->GetResult();
  ASSERT_NE(result, nullptr);
  const std::string bytes(reinterpret_cast<const char*>(result->GetPointer(0)),
                          static_cast<size_t>(result->GetNumberOfTuples()));
  ASSERT_EQ(model::imageFormatOf(bytes), model::ImageFormat::jpeg);
  std::string error;
  const auto texture = loadTexture(model::EmbeddedImage{model::ImageFormat::jpeg, bytes}, "halves", error);
  ASSERT_TRUE(texture) << error;
  vtkImageData* image = imageOf(texture);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 16);
  EXPECT_EQ(dims[1], 8);
  const auto* left = static_cast<unsigned char*>(image->GetScalarPointer(2, 4, 0));
  const auto* right = static_cast<unsigned char*>(image->GetScalarPointer(13, 4, 0));
  EXPECT_GT(left[0], 200);
  EXPECT_LT(left[2], 60);
  EXPECT_GT(right[2], 200);
  EXPECT_LT(right[0], 60);
}

// Bytes that are no image are a warning of the scene, not a crash.
TEST(ImportedMeshRender, AnEmbeddedImageThatDoesNotDecodeIsAWarning)
{
  model::Face face = import(fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "tile.obj").document.face;
  face.baseColourTexture.clear();
  // Found by this test: VTK 9.1's PNG reader crashed here (libpng now decodes PNG).
  face.baseColourImage = {model::ImageFormat::png, std::string("\x89PNG\r\n\x1a\n but the rest is not", 28)};
  {
    FaceScene scene(face);
    ASSERT_EQ(scene.warnings().size(), 1u);
    EXPECT_EQ(scene.warnings().front().rfind("the embedded base-colour image: not a readable PNG image (", 0), 0u)
      << scene.warnings().front();
  }
  // A PNG cut short after its header.
  const std::string checker =
    model::readFile(fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "checker.png", 1 << 20);
  face.baseColourImage = {model::ImageFormat::png, checker.substr(0, 60)};
  {
    FaceScene scene(face);
    ASSERT_EQ(scene.warnings().size(), 1u);
    EXPECT_EQ(scene.warnings().front().rfind("the embedded base-colour image: not a readable PNG image (", 0), 0u);
  }
  // The same bytes as a texture file (an OBJ's map_Kd, a PLY's TextureFile).
  const fs::path file = fs::temp_directory_path() / ("mien-cut-" + std::to_string(::getpid()) + ".png");
  std::ofstream(file, std::ios::binary) << checker.substr(0, 60);
  face.baseColourImage = {};
  face.baseColourTexture = file;
  {
    FaceScene scene(face);
    ASSERT_EQ(scene.warnings().size(), 1u);
    EXPECT_EQ(scene.warnings().front().rfind(file.string() + ": not a readable PNG image (", 0), 0u);
  }
  fs::remove(file);
  face.baseColourTexture.clear();
  face.baseColourImage = {model::ImageFormat::jpeg, std::string("\xff\xd8\xff\xe0 and nothing of a JPEG", 27)};
  {
    FaceScene scene(face);
    ASSERT_EQ(scene.warnings().size(), 1u);
    EXPECT_EQ(scene.warnings().front().rfind("the embedded base-colour image: not a readable JPEG image (", 0), 0u)
      << scene.warnings().front();
  }
}

} // namespace
} // namespace mien::render
