#include "gltf/GltfExporter.h"

#include "gltf/GltfBuilder.h"
#include "gltf/MorphPlan.h"
#include "model/base/AtomicFile.h"
#include "model/base/Limits.h"
#include "model/pose/PoseEvaluator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mien::plugin
{
namespace
{

using gltf::GltfBuilder;
using gltf::MorphPlan;

// The renderer's plain skin colour (core/render/FaceScene.cpp), for a face without colours or
// image: glTF's default material is fully metallic, which shows a face as dark chrome.
const Eigen::Vector3f plainSkin(0.87f, 0.69f, 0.58f);
const Eigen::Vector3f eyeWhite(0.93f, 0.93f, 0.90f);

int addMaterial(tinygltf::Model& model, const std::string& name, const Eigen::Vector3f& colour, int texture)
{
  tinygltf::Material material;
  material.name = name;
  material.pbrMetallicRoughness.baseColorFactor = {colour.x(), colour.y(), colour.z(), 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.7;
  material.pbrMetallicRoughness.baseColorTexture.index = texture;
  model.materials.push_back(std::move(material));
  return static_cast<int>(model.materials.size() - 1);
}

// The base-colour image's bytes as they are. Embedded in both forms: in the .glb's binary chunk,
// and in the .gltf's data URI buffer with everything else, so that a .gltf is one file too and no
// relative path to the image can break when it is moved.
// The face's embedded image (as imported from a GLB or FBX) is embedded again as it is.
int addTexture(GltfBuilder& builder, const model::Face& face, const std::filesystem::path& out)
{
  std::string bytes;
  std::string imageName = "skin";
  if (!face.baseColourImage.empty())
  {
    bytes = face.baseColourImage.bytes;
  }
  else
  {
    try
    {
      bytes = model::readFile(face.baseColourTexture, model::limits::maxFileBytes);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(out.string() + ": cannot embed the base-colour texture (" + e.what() +
                               "); the option texture=false leaves it out");
    }
    imageName = face.baseColourTexture.stem().string();
  }
  const std::string mimeType = model::imageMimeType(model::imageFormatOf(bytes));
  if (mimeType.empty())
  {
    const std::string which = face.baseColourImage.empty() ? face.baseColourTexture.string() : "(embedded)";
    throw std::runtime_error(out.string() + ": the base-colour texture " + which +
                             " is neither PNG nor JPEG, the two formats glTF takes");
  }
  const int source = builder.addImage(bytes, mimeType, imageName);
  tinygltf::Texture texture;
  texture.source = source;
  texture.sampler = -1; // the default sampler: repeat, the viewer's filtering
  builder.model().textures.push_back(std::move(texture));
  return static_cast<int>(builder.model().textures.size() - 1);
}

// A mesh of the file and where its posed positions and normals come from.
struct MeshOut
{
  int mesh = -1;
  const model::TriangleMesh* source = nullptr;
  const Eigen::Matrix3Xf model::PosedFace::*positions = nullptr;
  const Eigen::Matrix3Xf model::PosedFace::*normals = nullptr;
};

// The skin at rest, one primitive per part (all sharing the vertex attributes), and a primitive
// for triangles no part holds, so none is ever lost.
int addSkin(GltfBuilder& builder, const model::Face& face, int texture)
{
  tinygltf::Model& model = builder.model();
  const int n = face.mesh.vertexCount();
  std::map<std::string, int> attributes;
  attributes["POSITION"] = builder.addVec3(face.mesh.restPositions(), true);
  attributes["NORMAL"] = builder.addVec3(face.mesh.restNormals(), false);
  if (face.uvs.cols() == n && n > 0)
  {
    // Mien's UVs start at the image's bottom left (OBJ's convention, which Assimp also returns);
    // glTF's start at its top left.
    Eigen::Matrix2Xf uv = face.uvs;
    uv.row(1) = (1.0f - uv.row(1).array()).matrix();
    attributes["TEXCOORD_0"] = builder.addVec2(uv);
  }
  const bool colours = face.skinColours.cols() == n && n > 0;
  if (colours)
  {
    attributes["COLOR_0"] = builder.addVec3(face.skinColours.cwiseMax(0.0f).cwiseMin(1.0f), false);
  }
  // A colour or image carries the skin's colour itself; the factor then must not tint it.
  const Eigen::Vector3f base = colours || texture >= 0 ? Eigen::Vector3f::Ones() : plainSkin;

  tinygltf::Mesh mesh;
  mesh.name = "face";
  const auto addPrimitive = [&](const std::vector<int>* triangles, int material) {
    tinygltf::Primitive primitive;
    primitive.attributes = attributes;
    primitive.indices = builder.addIndices(face.mesh.triangles(), triangles, n);
    primitive.material = material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(std::move(primitive));
  };
  if (face.parts.empty())
  {
    addPrimitive(nullptr, addMaterial(model, "skin", base, texture));
  }
  else
  {
    std::vector<char> inPart(static_cast<std::size_t>(face.mesh.triangleCount()), 0);
    for (const model::MeshPart& part : face.parts)
    {
      for (const int t : part.triangles)
      {
        inPart[static_cast<std::size_t>(t)] = 1;
      }
      addPrimitive(&part.triangles, addMaterial(model, part.name, part.colour.value_or(base), texture));
    }
    std::vector<int> rest;
    for (int t = 0; t < face.mesh.triangleCount(); ++t)
    {
      if (inPart[static_cast<std::size_t>(t)] == 0)
      {
        rest.push_back(t);
      }
    }
    if (!rest.empty())
    {
      addPrimitive(&rest, addMaterial(model, "skin", base, texture));
    }
  }
  model.meshes.push_back(std::move(mesh));
  return static_cast<int>(model.meshes.size() - 1);
}

// `withColours`: a COLOR_0 of white, when the skin has colours, so that a reader joining the meshes
// (Mien's Assimp importer does) keeps the skin's colours instead of dropping them for all.
int addEye(GltfBuilder& builder, const model::TriangleMesh& eye, const std::string& name, int material,
           bool withColours)
{
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = builder.addVec3(eye.restPositions(), true);
  primitive.attributes["NORMAL"] = builder.addVec3(eye.restNormals(), false);
  if (withColours)
  {
    primitive.attributes["COLOR_0"] = builder.addVec3(Eigen::Matrix3Xf::Ones(3, eye.vertexCount()), false);
  }
  primitive.indices = builder.addIndices(eye.triangles(), nullptr, eye.vertexCount());
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(std::move(primitive));
  builder.model().meshes.push_back(std::move(mesh));
  return static_cast<int>(builder.model().meshes.size() - 1);
}

// Every planned pose, evaluated once, becomes one target of every mesh: the eyes get the same
// targets as the skin, so that gaze and head turns move them too, under the same weights.
void addTargets(GltfBuilder& builder, const model::Face& face, const MorphPlan& plan,
                const std::vector<MeshOut>& meshes)
{
  tinygltf::Model& model = builder.model();
  model::PoseEvaluator evaluator(face);
  model::PosedFace posed;
  tinygltf::Value::Array names;
  for (const gltf::PlannedTarget& target : plan.targets)
  {
    evaluator.evaluate(target.values, posed);
    for (const MeshOut& out : meshes)
    {
      std::map<std::string, int> attributes;
      attributes["POSITION"] = builder.addVec3(posed.*out.positions - out.source->restPositions(), true);
      attributes["NORMAL"] = builder.addVec3(posed.*out.normals - out.source->restNormals(), false);
      for (tinygltf::Primitive& primitive : model.meshes[static_cast<std::size_t>(out.mesh)].primitives)
      {
        primitive.targets.push_back(attributes);
      }
    }
    names.emplace_back(target.name);
  }
  if (plan.targets.empty())
  {
    return;
  }
  for (const MeshOut& out : meshes)
  {
    tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(out.mesh)];
    mesh.weights.assign(plan.targets.size(), 0.0); // at rest until an animation says otherwise
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    mesh.extras = tinygltf::Value(std::move(extras));
  }
}

// A clip's k-th frame shows target firstTarget + k with weight 1, every other target 0; LINEAR
// interpolation then blends two neighbouring frames between their times.
void addAnimations(GltfBuilder& builder, const MorphPlan& plan, const std::vector<int>& nodes)
{
  tinygltf::Model& model = builder.model();
  const std::size_t targets = plan.targets.size();
  for (const gltf::PlannedClip& clip : plan.clips)
  {
    std::vector<float> weights(clip.times.size() * targets, 0.0f);
    for (std::size_t k = 0; k < clip.times.size(); ++k)
    {
      weights[k * targets + static_cast<std::size_t>(clip.firstTarget) + k] = 1.0f;
    }
    const int input = builder.addScalars(clip.times, true);
    const int output = builder.addScalars(weights, false);
    tinygltf::Animation animation;
    animation.name = clip.name;
    for (const int node : nodes)
    {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = output;
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(std::move(sampler));
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size() - 1);
      channel.target_node = node;
      channel.target_path = "weights";
      animation.channels.push_back(std::move(channel));
    }
    model.animations.push_back(std::move(animation));
  }
}

// The option fps: 0 (each clip's own rate) or a rate in (0, 1000].
double sampleRate(const Options& options, const std::string& exporter)
{
  const double fps = options.number("fps");
  if (fps != 0.0 && !(fps > 0.0 && fps <= 1000.0))
  {
    std::ostringstream given;
    given << fps;
    throw std::invalid_argument(
      exporter + ": option 'fps': expected 0 (each clip's own rate) or a rate in (0, 1000], got " + given.str());
  }
  return fps;
}

// Binary for .glb, JSON otherwise (also when --format forces this exporter on another name).
bool isBinary(const std::filesystem::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

MorphPlan planTargets(const model::Document& doc, const Options& options, gltf::ClipTargets clipTargets, double fps,
                      const std::filesystem::path& path)
{
  try
  {
    return gltf::planMorphTargets(doc, options.flag("expressions"), clipTargets, fps, model::limits::maxMorphTargets,
                                  gltf::parseTargetNames(options.text("target_names"), "gltf"));
  }
  catch (const std::length_error& e)
  {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

// The bytes of the meshes' attributes; refuses a file Mien would not read back.
double checkedSize(const model::Face& face, bool eyes, const MorphPlan& plan, bool binary,
                   const std::filesystem::path& path)
{
  const Eigen::Index vertices =
    face.mesh.vertexCount() + (eyes ? face.leftEye.vertexCount() + face.rightEye.vertexCount() : 0);
  // Positions and normals of the rest shape and of every target, 12 bytes each.
  const double bytes = 24.0 * static_cast<double>(vertices) * static_cast<double>(plan.targets.size() + 1);
  const double fileBytes = binary ? bytes : bytes * 4.0 / 3.0; // .gltf: base64 in the JSON
  if (fileBytes > static_cast<double>(model::limits::maxFileBytes))
  {
    throw std::runtime_error(path.string() + ": the file would be about " +
                             std::to_string(std::lround(fileBytes / 1e6)) + " MB with " +
                             std::to_string(plan.targets.size()) + " morph targets, beyond what Mien reads back (" +
                             std::to_string(model::limits::maxFileBytes / 1'000'000) +
                             " MB); lower fps, set clip_targets=none or expressions=false");
  }
  return bytes;
}

// The skin's mesh, then the eyes' if asked for; `nodeNames` gets the name of each one's node.
std::vector<MeshOut> addMeshes(GltfBuilder& builder, const model::Face& face, bool eyes, int texture,
                               std::vector<std::string>& nodeNames)
{
  tinygltf::Model& model = builder.model();
  std::vector<MeshOut> meshes{
    {addSkin(builder, face, texture), &face.mesh, &model::PosedFace::positions, &model::PosedFace::normals}};
  nodeNames = {"face"};
  if (eyes && (!face.leftEye.empty() || !face.rightEye.empty()))
  {
    const int eyeMaterial = addMaterial(model, "eye", eyeWhite, -1);
    const bool colours = face.skinColours.cols() == face.mesh.vertexCount() && face.mesh.vertexCount() > 0;
    if (!face.leftEye.empty())
    {
      meshes.push_back({addEye(builder, face.leftEye, "left_eye", eyeMaterial, colours), &face.leftEye,
                        &model::PosedFace::leftEyePositions, &model::PosedFace::leftEyeNormals});
      nodeNames.emplace_back("left_eye");
    }
    if (!face.rightEye.empty())
    {
      meshes.push_back({addEye(builder, face.rightEye, "right_eye", eyeMaterial, colours), &face.rightEye,
                        &model::PosedFace::rightEyePositions, &model::PosedFace::rightEyeNormals});
      nodeNames.emplace_back("right_eye");
    }
  }
  return meshes;
}

// One node per mesh, all in the default scene; returns the nodes.
std::vector<int> addScene(tinygltf::Model& model, const std::vector<MeshOut>& meshes,
                          const std::vector<std::string>& nodeNames)
{
  tinygltf::Scene scene;
  std::vector<int> nodes;
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    tinygltf::Node node;
    node.name = nodeNames[i];
    node.mesh = meshes[i].mesh;
    model.nodes.push_back(std::move(node));
    nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  scene.nodes = nodes;
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
  return nodes;
}

void save(tinygltf::Model& model, const std::filesystem::path& path, bool binary)
{
  // Written to memory, then saved like every other file (AtomicFile.h): tinygltf's own file
  // writer truncates the target in place, which a failure would leave half-written.
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, binary) || !out)
  {
    throw std::runtime_error(path.string() + ": tinygltf could not serialise the scene");
  }
  model::writeFileAtomically(path, out.str());
}

class GltfExporter final : public Exporter
{
public:
  std::string name() const override { return "gltf"; }
  std::vector<std::string> extensions() const override { return {".gltf", ".glb"}; }
  unsigned provides() const override { return providesMesh | providesExpressions | providesClips; }
  std::vector<OptionSpec> options() const override
  {
    return {{"eyes", "bool", "true", "Write the eyeballs as two more meshes, with the skin's morph targets"},
            {"expressions", "bool", "true", "Bake every library expression as a morph target of the rest mesh"},
            {"target_names", "string", "expressions",
             "The first morph targets: expressions (the library's, as the option expressions says) or arkit (ARKit's "
             "blend shapes the face can make, each at 1 and named as Apple spells it, for engines that drive "
             "ARKit-named targets; docs/vocabularies.md)"},
            {"clip_targets", "string", "frames",
             "How clips become animations: frames (every sampled frame a morph target named <clip>@<frame>, "
             "its weight 1 at that frame: exact at the frames, linear between) or none (no animations)"},
            {"fps", "float", "0", "The rate clips are sampled at (0: each clip's own)"},
            {"texture", "bool", "true", "Embed the face's base-colour image in the file"}};
  }

  void write(const model::Document& doc, const model::PosedFace&, const std::filesystem::path& path,
             const Options& options) const override
  {
    // Options first: a bad value costs no evaluation.
    const gltf::ClipTargets clipTargets = gltf::parseClipTargets(options.text("clip_targets"), name());
    gltf::parseTargetNames(options.text("target_names"), name());
    const double fps = sampleRate(options, name());
    const bool binary = isBinary(path);
    const model::Face& face = doc.face;
    const MorphPlan plan = planTargets(doc, options, clipTargets, fps, path);
    const bool eyes = options.flag("eyes");
    const double bytes = checkedSize(face, eyes, plan, binary, path);

    GltfBuilder builder;
    builder.reserve(static_cast<std::size_t>(bytes) + 1'000'000);
    // An image without UVs maps onto nothing: left out.
    const bool withTexture = options.flag("texture") &&
                             (!face.baseColourTexture.empty() || !face.baseColourImage.empty()) &&
                             face.uvs.cols() == face.mesh.vertexCount();
    const int texture = withTexture ? addTexture(builder, face, path) : -1;

    std::vector<std::string> nodeNames;
    const std::vector<MeshOut> meshes = addMeshes(builder, face, eyes, texture, nodeNames);
    addTargets(builder, face, plan, meshes);
    const std::vector<int> nodes = addScene(builder.model(), meshes, nodeNames);
    addAnimations(builder, plan, nodes);
    save(builder.model(), path, binary);
  }
};

} // namespace

std::unique_ptr<Exporter> makeGltfExporter()
{
  return std::make_unique<GltfExporter>();
}

} // namespace mien::plugin
