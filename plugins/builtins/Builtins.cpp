#include "builtins/Builtins.h"
#include "model/base/Version.h"

#include "clips/ClipImporters.h"
#include "gltf/GltfExporter.h"
#include "meshes/MeshExporters.h"
#include "meshes/MeshImporters.h"
#include "model/base/AtomicFile.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "waters/WatersFace.h"

#include <sstream>

namespace mien::plugin
{
namespace
{

class ProjectImporter final : public Importer
{
public:
  std::string name() const override { return "mien-project"; }
  std::vector<std::string> extensions() const override { return {".mien"}; }
  unsigned provides() const override
  {
    return providesMesh | providesTags | providesMuscles | providesExpressions | providesClips;
  }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 ? 95 : 0;
  }
  ImportResult read(const std::filesystem::path& path, const Options&) const override
  {
    model::LoadedProject loaded = model::loadProject(path);
    return {std::move(loaded.document), std::move(loaded.warnings), {}};
  }
};

class WatersImporter final : public Importer
{
public:
  std::string name() const override { return "waters-face"; }
  std::vector<std::string> extensions() const override { return {".dat"}; }
  unsigned provides() const override { return providesMesh | providesMuscles | providesExpressions; }
  int score(const std::filesystem::path& path) const override { return waters::looksLikeWatersData(path) ? 90 : 0; }
  ImportResult read(const std::filesystem::path& path, const Options&) const override
  {
    ImportResult result;
    result.document = waters::readWatersFace(path, result.warnings);
    return result;
  }
};

// A mesh alone: the face gets no rig (no muscles, tags or eyes) and the warning says so. Our own
// reader, not OpenMesh's (which abort()s on malformed OBJ) nor Assimp's.
class ObjImporter final : public Importer
{
public:
  std::string name() const override { return "obj-mesh"; }
  std::vector<std::string> extensions() const override { return {".obj"}; }
  unsigned provides() const override { return providesMesh; }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 ? 50 : 0;
  }
  ImportResult read(const std::filesystem::path& path, const Options&) const override
  {
    model::ObjContents obj = model::readObj(path);
    ImportResult result;
    result.warnings = std::move(obj.warnings);
    result.document.face = model::meshOnlyFace(std::move(obj));
    result.warnings.push_back(path.string() + ": a mesh only: no muscles, tags or eyes yet");
    return result;
  }
};

class ObjExporter final : public Exporter
{
public:
  std::string name() const override { return "obj-mesh"; }
  std::vector<std::string> extensions() const override { return {".obj"}; }
  std::vector<OptionSpec> options() const override
  {
    return {{"normals", "bool", "false", "Also write the posed vertex normals (vn)"},
            {"eyes", "bool", "true", "Write the eyeballs after the face, as objects of their own"}};
  }
  void write(const model::Document& doc, const model::PosedFace& posed, const std::filesystem::path& path,
             const Options& options) const override
  {
    const bool normals = options.flag("normals");
    std::vector<model::ObjObject> objects{
      {"face", &posed.positions, normals ? &posed.normals : nullptr, &doc.face.mesh.triangles()}};
    if (options.flag("eyes") && !doc.face.leftEye.empty())
    {
      objects.push_back({"left_eye", &posed.leftEyePositions, normals ? &posed.leftEyeNormals : nullptr,
                         &doc.face.leftEye.triangles()});
    }
    if (options.flag("eyes") && !doc.face.rightEye.empty())
    {
      objects.push_back({"right_eye", &posed.rightEyePositions, normals ? &posed.rightEyeNormals : nullptr,
                         &doc.face.rightEye.triangles()});
    }
    std::ostringstream text;
    model::writeObj(text, objects);
    model::writeFileAtomically(path, text.str());
  }
};

class ProjectExporter final : public Exporter
{
public:
  std::string name() const override { return "mien-project"; }
  std::vector<std::string> extensions() const override { return {".mien"}; }
  unsigned provides() const override
  {
    return providesMesh | providesTags | providesMuscles | providesExpressions | providesClips;
  }
  void write(const model::Document& doc, const model::PosedFace&, const std::filesystem::path& path,
             const Options&) const override
  {
    model::saveProject(doc, path);
  }
};

} // namespace

void registerBuiltins(Registry& registry)
{
  registry.beginPlugin("mien-builtins", version());
  registry.addImporter(std::make_unique<ProjectImporter>());
  registry.addImporter(std::make_unique<WatersImporter>());
  registry.addImporter(std::make_unique<ObjImporter>());
  registry.addImporter(makePlyImporter());
  registry.addImporter(makeOffImporter());
  registry.addImporter(makeStlImporter());
  registry.addImporter(makeAssimpImporter());
  registry.addExporter(std::make_unique<ObjExporter>());
  registry.addExporter(makePlyExporter());
  registry.addExporter(makeGltfExporter());
  registry.addExporter(std::make_unique<ProjectExporter>());
  registry.addClipImporter(makeLiveLinkImporter());
  registry.addClipImporter(makeOpenFaceImporter());
  registry.addClipImporter(makePyFeatImporter());
  registry.addClipImporter(makeRhubarbTsvImporter());
  registry.addClipImporter(makeRhubarbJsonImporter());
  registry.addClipImporter(makeRhubarbXmlImporter());
  registry.addClipImporter(makeMohoSwitchImporter());
  registry.addClipImporter(makePapagayoImporter());
  registry.addClipExporter(makeLiveLinkExporter());
  registry.addClipExporter(makeAuCsvExporter());
}

std::unique_ptr<Registry> makeRegistry(const std::filesystem::path& installFolder)
{
  auto registry = std::make_unique<Registry>();
  registerBuiltins(*registry);
  registry->loadFrom(pluginFolders(installFolder));
  return registry;
}

} // namespace mien::plugin
