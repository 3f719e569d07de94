// Textures coming in and going out: PLY texture coordinates (ASCII and binary, under each name
// writers use) and MeshLab's `comment TextureFile`; images embedded in a GLB, kept as their bytes
// through Assimp, saved beside a project, embedded again by the glTF exporter and written beside
// a PLY; and the animations an imported file holds, which are reported.

#include "ImporterFixture.h"
#include "builtins/Builtins.h"
#include "meshes/AssimpScene.h"
#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/formats/ProjectFile.h"
#include "model/pose/PoseEvaluator.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

const fs::path tileObj = fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "textured" / "tile.obj";
const fs::path checkerPng = tileObj.parent_path() / "checker.png";

class TextureImport : public ImporterTest
{
protected:
  void exportTo(const model::Document& doc, const fs::path& path, const OptionText& options = {})
  {
    model::PosedFace posed;
    model::PoseEvaluator(doc.face).evaluate(model::PrimitiveSet(doc.face.rig).defaults(), posed);
    writeWith(registry_.exporterFor(path), doc, posed, path, options);
  }
  // The textured tile (UVs, two parts, checker.png through map_Kd) as a GLB of our own exporter,
  // whose image is then embedded in the file, read back through Assimp.
  ImportResult tileThroughGlb(const std::string& name = "tile.glb")
  {
    exportTo(import(tileObj).document, dir_ / name);
    return import(dir_ / name);
  }
  static bool anyWarning(const ImportResult& r, const std::string& part)
  {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(part) != std::string::npos; });
  }
};

// Three vertices with texture coordinates named `u`, `v` (`uvType` each); one triangle.
std::string asciiPlyWithUvs(const std::string& u, const std::string& v, const std::string& uvType,
                            const std::string& comments = "", const std::string& rows = "")
{
  return "ply\nformat ascii 1.0\n" + comments + "element vertex 3\nproperty float x\nproperty " + uvType + " " + u +
         "\nproperty float y\nproperty float z\nproperty " + uvType + " " + v +
         "\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
         (rows.empty() ? "0 0.1 0 0 0.9\n1 0.3333333 0 0 0.5\n0 1e-7 1 0 1\n" : rows) + "3 0 1 2\n";
}

template <typename T>
void put(std::string& out, T value, bool bigEndian)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian != (std::endian::native == std::endian::big))
  {
    std::reverse(raw, raw + sizeof(T));
  }
  out.append(raw, sizeof(T));
}

void expectUvs(const ImportResult& r, float u1, float v2)
{
  const Eigen::Matrix2Xf& uvs = r.document.face.uvs;
  ASSERT_EQ(uvs.cols(), 3);
  EXPECT_EQ(uvs(0, 0), 0.1f);
  EXPECT_EQ(uvs(1, 0), 0.9f);
  EXPECT_EQ(uvs(0, 1), u1);
  EXPECT_EQ(uvs(1, 1), 0.5f);
  EXPECT_EQ(uvs(0, 2), 1e-7f);
  EXPECT_EQ(uvs(1, 2), v2);
  EXPECT_EQ(r.document.face.mesh.restPositions()(0, 1), 1.0f) << "coordinates still read as they are";
}

TEST_F(TextureImport, AsciiPlyTextureCoordinatesUnderEachNameWritersUse)
{
  for (const auto& [u, v] : {std::pair{"s", "t"}, std::pair{"u", "v"}, std::pair{"texture_u", "texture_v"},
                             std::pair{"texture_s", "texture_t"}})
  {
    SCOPED_TRACE(u);
    expectUvs(import(write("uv.ply", asciiPlyWithUvs(u, v, "float"))), 0.3333333f, 1.0f);
  }
  // A double is rounded to float once, as the coordinates are.
  expectUvs(import(write("uv.ply", asciiPlyWithUvs("u", "v", "double"))), static_cast<float>(0.3333333), 1.0f);
  // Half a pair is no pair: no UVs.
  const std::string onlyU = asciiPlyWithUvs("u", "w", "float");
  EXPECT_EQ(import(write("uv.ply", onlyU)).document.face.uvs.cols(), 0);
}

TEST_F(TextureImport, BinaryPlyTextureCoordinatesInBothByteOrders)
{
  for (const bool big : {false, true})
  {
    std::string out = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "property double texture_u\nproperty float texture_v\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const double us[3] = {0.1f, 0.25, 1e-7f};
    const float vs[3] = {0.9f, 0.5f, 0.75f};
    for (int k = 0; k < 3; ++k)
    {
      for (float c : xyz[k])
      {
        put(out, c, big);
      }
      put(out, us[k], big);
      put(out, vs[k], big);
    }
    out.push_back(3);
    for (int32_t i : {0, 1, 2})
    {
      put(out, i, big);
    }
    SCOPED_TRACE(big ? "big-endian" : "little-endian");
    expectUvs(import(write("uv.ply", out)), 0.25f, 0.75f);
  }
}

TEST_F(TextureImport, PlyTextureCoordinatesMustBeFinite)
{
  const fs::path ply = write("uv.ply", asciiPlyWithUvs("u", "v", "float", "", "0 0 0 0 0\n1 nan 0 0 0\n0 0 1 0 0\n"));
  EXPECT_EQ(errorOf(ply), ply.string() + ":13: element vertex 1: texture coordinate u is not a finite number");
}

// MeshLab's per-corner texture coordinates (a face list `texcoord`, u v per corner) become one UV
// per vertex, the first each vertex is given, with warnings for seams and vertices given none.
TEST_F(TextureImport, PlyPerCornerTexcoordsKeepEachVertexsFirst)
{
  const std::string header = "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 2\nproperty list uchar int vertex_indices\n"
                             "property list uchar float texcoord\nend_header\n";
  // Vertex 2 is given (0.5, 0.5) and then (0.75, 0.5): a seam. Vertex 4 is in no face.
  const ImportResult ascii = import(write("wedge.ply", "ply\nformat ascii 1.0\ncomment TextureFile x.png\n" + header +
                                                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 5 5\n"
                                                         "3 0 1 2 6 0.1 0.2 0.3 0.4 0.5 0.5\n"
                                                         "3 0 2 3 6 0.1 0.2 0.75 0.5 0.9 1\n"));
  Eigen::Matrix2Xf expected(2, 5);
  expected << 0.1f, 0.3f, 0.5f, 0.9f, 0.0f, //
    0.2f, 0.4f, 0.5f, 1.0f, 0.0f;
  EXPECT_EQ(ascii.document.face.uvs, expected);
  EXPECT_TRUE(anyWarning(ascii, "wedge.ply: 1 vertices have more than one texture coordinate (UV seams)"));
  EXPECT_TRUE(anyWarning(ascii, "wedge.ply: 1 vertices have no texture coordinate; they get (0, 0)"));

  std::string binary = "ply\nformat binary_big_endian 1.0\n" + header;
  for (const float c : {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 5, 5, 5})
  {
    put(binary, c, true);
  }
  for (const auto& [corners, uvs] :
       {std::pair{std::vector<int32_t>{0, 1, 2}, std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.5f}},
        std::pair{std::vector<int32_t>{0, 2, 3}, std::vector<float>{0.1f, 0.2f, 0.75f, 0.5f, 0.9f, 1}}})
  {
    binary.push_back(3);
    for (const int32_t i : corners)
    {
      put(binary, i, true);
    }
    binary.push_back(6);
    for (const float uv : uvs)
    {
      put(binary, uv, true);
    }
  }
  const ImportResult big = import(write("wedge.ply", binary));
  EXPECT_EQ(big.document.face.uvs, expected);
  EXPECT_EQ(big.document.face.mesh.restPositions()(2, 4), 5.0f);
  EXPECT_EQ(big.document.face.mesh.triangleCount(), 2);

  const fs::path short_ =
    write("wedge.ply", "ply\nformat ascii 1.0\n" + header +
                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 5 5\n3 0 1 2 4 0.1 0.2 0.3 0.4\n3 0 2 3 0\n");
  EXPECT_EQ(errorOf(short_), short_.string() + ":16: element face 0: texcoord has 4 values, expected 2 per vertex (6)");
}

// MeshLab's convention: the image named in a comment, relative to the PLY's folder. A missing
// image, or one with no UVs to map it, is a warning.
TEST_F(TextureImport, PlyCommentTextureFileIsTheBaseColourTexture)
{
  fs::create_directories(dir_ / "maps");
  fs::copy_file(checkerPng, dir_ / "maps" / "skin image.png");
  const ImportResult r = import(write(
    "uv.ply", asciiPlyWithUvs("s", "t", "float", "comment made by hand\ncomment TextureFile maps/skin image.png \n")));
  EXPECT_EQ(r.document.face.baseColourTexture, dir_ / "maps" / "skin image.png");

  const ImportResult missing =
    import(write("uv.ply", asciiPlyWithUvs("s", "t", "float", "comment TextureFile gone.png\n")));
  EXPECT_TRUE(missing.document.face.baseColourTexture.empty());
  EXPECT_TRUE(anyWarning(missing, "uv.ply: texture " + (dir_ / "gone.png").string() +
                                    " (comment TextureFile) not found; the face shows its colours instead"));

  const ImportResult noUvs =
    import(write("uv.ply", asciiPlyWithUvs("a", "b", "float", "comment TextureFile maps/skin image.png\n")));
  EXPECT_TRUE(noUvs.document.face.baseColourTexture.empty());
  EXPECT_TRUE(anyWarning(noUvs, "(comment TextureFile) ignored: the mesh has no texture coordinates"));
}

// The PLY exporter writes the UVs (s t) and names the image; the importer reads both back, the
// UVs bit for bit, in ASCII and in binary.
TEST_F(TextureImport, PlyUvsAndTextureRoundTripBitForBit)
{
  model::Document doc = import(tileObj).document;
  doc.face.uvs(0, 3) = 0.1f + 1e-7f; // an awkward value or two
  doc.face.uvs(1, 5) = 1.0f / 3.0f;
  for (const char* ascii : {"false", "true"})
  {
    SCOPED_TRACE(ascii);
    const fs::path ply = dir_ / "tile.ply";
    exportTo(doc, ply, {{"ascii", ascii}});
    const ImportResult back = import(ply);
    ASSERT_EQ(back.document.face.uvs.cols(), doc.face.uvs.cols());
    EXPECT_EQ(std::memcmp(back.document.face.uvs.data(), doc.face.uvs.data(), sizeof(float) * doc.face.uvs.size()), 0);
    EXPECT_EQ(back.document.face.baseColourTexture, checkerPng);
    EXPECT_NE(model::readFile(ply, 1 << 20).find("comment TextureFile " + checkerPng.string() + "\n"),
              std::string::npos)
      << "outside the PLY's folder: absolute";
  }
}

// A GLB's image stays its PNG bytes through Assimp, and draws nothing from a file.
TEST_F(TextureImport, AnImageEmbeddedInAGlbArrivesAsItsBytes)
{
  const ImportResult r = tileThroughGlb();
  const model::Face& face = r.document.face;
  EXPECT_EQ(face.baseColourImage.format, model::ImageFormat::png);
  EXPECT_EQ(face.baseColourImage.bytes, model::readFile(checkerPng, 1 << 20));
  EXPECT_TRUE(face.baseColourTexture.empty());
  EXPECT_FALSE(anyWarning(r, "embedded"));
  // One primitive a part, so the 9 vertices the two parts share come back twice (Assimp joins the
  // primitives' vertex lists); each keeps its UV.
  EXPECT_EQ(face.mesh.vertexCount(), 81 + 9);
  EXPECT_EQ(face.uvs.cols(), face.mesh.vertexCount());
  EXPECT_EQ(face.parts.size(), 2u);
}

// Saved as a project, the image goes beside it (written atomically like the project) and the
// project names it relative to its folder; the loaded project shows it from there, and saves
// again byte for byte.
TEST_F(TextureImport, AProjectSavesTheEmbeddedImageBesideItself)
{
  const ImportResult r = tileThroughGlb();
  const fs::path project = dir_ / "tile.mien";
  model::saveProject(r.document, project);
  const fs::path image = dir_ / "tile.texture.png";
  EXPECT_EQ(model::readFile(image, 1 << 20), r.document.face.baseColourImage.bytes);
  const std::string text = model::readFile(project, 1 << 30);
  EXPECT_EQ(nlohmann::json::parse(text)["mesh"]["texture"], "tile.texture.png");
  EXPECT_TRUE(model::strayTemporaryFiles(image).empty());

  const model::LoadedProject loaded = model::loadProject(project);
  EXPECT_EQ(loaded.document.face.baseColourTexture, image);
  EXPECT_TRUE(loaded.document.face.baseColourImage.empty());
  model::saveProject(loaded.document, project);
  EXPECT_EQ(model::readFile(project, 1 << 30), text);
  // A texture file elsewhere stays absolute.
  model::Document elsewhere = loaded.document;
  elsewhere.face.baseColourTexture = checkerPng;
  model::saveProject(elsewhere, project);
  EXPECT_EQ(nlohmann::json::parse(model::readFile(project, 1 << 30))["mesh"]["texture"], checkerPng.generic_string());
}

// The glTF exporter embeds the imported bytes again; the PLY exporter writes them beside the PLY.
TEST_F(TextureImport, ExportersTakeTheEmbeddedImageAlong)
{
  const ImportResult r = tileThroughGlb();
  exportTo(r.document, dir_ / "again.glb");
  const ImportResult again = import(dir_ / "again.glb");
  EXPECT_EQ(again.document.face.baseColourImage, r.document.face.baseColourImage);

  exportTo(r.document, dir_ / "tile.ply");
  const ImportResult ply = import(dir_ / "tile.ply");
  EXPECT_EQ(ply.document.face.baseColourTexture, dir_ / "tile.texture.png");
  EXPECT_EQ(model::readFile(dir_ / "tile.texture.png", 1 << 20), r.document.face.baseColourImage.bytes);
  EXPECT_NE(model::readFile(dir_ / "tile.ply", 1 << 20).find("comment TextureFile tile.texture.png\n"),
            std::string::npos);
}

// An image in a format glTF allows no other reader of ours to show (here BMP, in a data URI) is
// a warning, and the face keeps its colours.
TEST_F(TextureImport, AnEmbeddedImageThatIsNeitherPngNorJpegIsAWarning)
{
  exportTo(import(tileObj).document, dir_ / "tile.gltf");
  nlohmann::json gltf = nlohmann::json::parse(model::readFile(dir_ / "tile.gltf", 1 << 30));
  ASSERT_EQ(gltf["images"].size(), 1u);
  gltf["images"][0] = {{"uri", "data:image/bmp;base64,Qk0eAAAAAAAAABoAAAAMAAAAAQABAAEAGAAAAP8A"}};
  const fs::path edited = write("bmp.gltf", gltf.dump());
  const ImportResult r = import(edited);
  EXPECT_TRUE(r.document.face.baseColourImage.empty());
  EXPECT_TRUE(anyWarning(r, "bmp.gltf: the base-colour image is embedded in a format other than PNG or JPEG"))
    << (r.warnings.empty() ? "" : r.warnings.front());
}

// Animations of morph weights have no place in a Mien clip (which animates primitives): each is
// named in the warnings with what it holds.
TEST_F(TextureImport, AnimationsInTheFileAreReported)
{
  model::Document doc = import(tileObj).document;
  doc.clips.push_back(model::Clip{"Wave", 30, {}});
  exportTo(doc, dir_ / "waves.glb");
  const ImportResult r = import(dir_ / "waves.glb");
  EXPECT_TRUE(anyWarning(r, "waves.glb: animation \"Wave\" (0 s, ")) << ::testing::PrintToString(r.warnings);
  EXPECT_TRUE(anyWarning(r, " morph-weight channels (")) << ::testing::PrintToString(r.warnings);
  EXPECT_TRUE(anyWarning(r, ") not kept: Mien's clips animate muscle primitives, not morph-target weights"));
  EXPECT_EQ(r.document.face.morphTargets.size(), 1u) << "the clip's one frame, as a target";
}

// An aiTexture holding `bytes` as Assimp keeps a compressed image (mHeight 0, mWidth bytes).
void holdBytes(aiTexture& texture, const std::string& bytes, const char* hint)
{
  texture.mWidth = static_cast<unsigned>(bytes.size());
  texture.mHeight = 0;
  texture.pcData = new aiTexel[(bytes.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)]; // freed by ~aiTexture
  std::memcpy(texture.pcData, bytes.data(), bytes.size());
  std::strncpy(texture.achFormatHint, hint, HINTMAXTEXTURELEN - 1);
}

// Each kind of embedded texture Assimp can hand over: only PNG and JPEG bytes as stored are taken.
TEST(AssimpScene, EmbeddedTexturesAreTakenAsStoredOrRefusedByName)
{
  model::EmbeddedImage image;
  EXPECT_EQ(embeddedImageOf(nullptr, image).value_or(""), "names an embedded image that the file does not hold");
  aiTexture texels; // what Assimp decoded itself: width x height aiTexels
  texels.mWidth = 2;
  texels.mHeight = 3;
  texels.pcData = new aiTexel[6];
  EXPECT_EQ(embeddedImageOf(&texels, image).value_or(""),
            "is embedded as 2 x 3 uncompressed texels, which Mien does not take (only PNG or JPEG files as stored)");
  aiTexture bmp;
  holdBytes(bmp, "BM\x1e\x00\x00\x00", "bmp\x01");
  EXPECT_EQ(embeddedImageOf(&bmp, image).value_or(""), "is embedded in a format other than PNG or JPEG (\"bmp?\")");
  aiTexture empty;
  EXPECT_EQ(embeddedImageOf(&empty, image).value_or(""), "is embedded but empty");
  EXPECT_TRUE(image.empty());

  const std::string png = model::readFile(checkerPng, 1 << 20);
  aiTexture stored;
  holdBytes(stored, png, "png");
  EXPECT_FALSE(embeddedImageOf(&stored, image).has_value());
  EXPECT_EQ(image, (model::EmbeddedImage{model::ImageFormat::png, png}));
  aiTexture jpeg;
  holdBytes(jpeg, "\xff\xd8\xff\xe0 rest", "");
  EXPECT_FALSE(embeddedImageOf(&jpeg, image).has_value()) << "decoding is the renderer's: a warning there if bad";
  EXPECT_EQ(image.format, model::ImageFormat::jpeg);
}

} // namespace
} // namespace mien::plugin
