// Everything else Assimp reads: glTF/GLB, FBX, DAE, 3DS, ... into one face mesh, morph targets
// included.
//
// All meshes of the scene are taken, each instance transformed by its node's accumulated
// transform, and concatenated in node order: a face often comes split into several meshes (skin,
// scalp, ears per material), and taking only the largest would silently drop parts the user
// sees in other tools. Morph targets are matched across meshes by name; a mesh without a
// target of that name contributes zero deltas to it.
//
// Each material becomes a part (named after it, coloured by its base or diffuse colour); the
// first base-colour texture becomes the face's texture: a file beside the scene, or an image
// embedded in it (kept as its PNG or JPEG bytes, Face::baseColourImage).
//
// Post-processing: triangulate and join identical vertices (and validate the data structure);
// no normal generation or anything else that could move positions. Lines and points are
// skipped with a warning.

#include "meshes/MeshImporters.h"

#include "meshes/AssimpLog.h"
#include "meshes/AssimpProbe.h"
#include "meshes/AssimpScene.h"
#include "model/base/FileFormatError.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string_view>

namespace mien::plugin
{
namespace
{

// The formats our specific importers read: Assimp does not claim them (it can still be forced
// by name with --importer assimp).
const std::set<std::string> ownFormats = {".obj", ".ply", ".stl", ".off", ".mien", ".dat"};

// What the file's names say, counted for the warnings.
struct NameCounts
{
  size_t renamed = 0; // too long to keep: numbered instead
  size_t latin1 = 0;  // not UTF-8: read as Latin-1
};

// A name from the file as a part's or morph target's: the project keeps names of 1 to
// maxNameBytes bytes of UTF-8 (JSON text), and Assimp passes on whatever bytes the file holds.
// Bytes that are not UTF-8 are read as Latin-1 (model::asUtf8, the rule of every reader); an
// empty name, or one too long, becomes `fallback`.
std::string nameFromFile(const std::string& written, const std::string& fallback, NameCounts& counts)
{
  if (written.empty())
  {
    return fallback;
  }
  bool latin1 = false;
  std::string name = model::asUtf8(written, &latin1);
  if (name.size() > model::limits::maxNameBytes)
  {
    ++counts.renamed;
    return fallback;
  }
  counts.latin1 += latin1 ? 1 : 0;
  return name;
}

struct Builder
{
  std::string name;
  std::vector<float> positions;
  std::vector<int> triangles;
  std::vector<float> colours;
  bool allColoured = true;
  std::vector<float> uvs;
  bool allMapped = true;
  // Material index -> the triangles made from meshes using it.
  std::map<unsigned, std::vector<int>> trianglesByMaterial;
  // Target name -> (vertex offset, deltas) pieces, in order of first appearance.
  std::vector<std::string> targetOrder;
  std::map<std::string, std::vector<std::pair<size_t, std::vector<float>>>> targets;
  size_t skippedPrimitives = 0;
  size_t degenerate = 0;
  size_t clampedColours = 0;
  NameCounts targetNames;
  // Each mesh's morph targets by Assimp's index (the index a morph animation's keys use): the
  // name it was given, or empty for one that was skipped.
  std::map<const aiMesh*, std::vector<std::string>> targetsOfMesh;

  void addMesh(const aiMesh& mesh, const aiMatrix4x4& transform)
  {
    const size_t base = positions.size() / 3;
    if (base + mesh.mNumVertices > model::limits::maxVertices)
    {
      throw model::FileFormatError(name + ": too many vertices (the limit is " +
                                   std::to_string(model::limits::maxVertices) + ")");
    }
    addPositions(mesh, transform);
    addColours(mesh);
    addUvs(mesh);
    addFaces(mesh, base);
    if (triangles.size() / 3 > model::limits::maxTriangles)
    {
      throw model::FileFormatError(name + ": too many triangles (the limit is " +
                                   std::to_string(model::limits::maxTriangles) + ")");
    }
    addTargets(mesh, aiMatrix3x3(transform), base);
  }

  void addPositions(const aiMesh& mesh, const aiMatrix4x4& transform)
  {
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    {
      const aiVector3D p = transform * mesh.mVertices[v];
      for (const float c : {p.x, p.y, p.z})
      {
        if (!std::isfinite(c) || std::fabs(c) > 1e30f)
        {
          throw model::FileFormatError(name + ": mesh \"" + mesh.mName.C_Str() + "\" vertex " + std::to_string(v) +
                                       ": a coordinate is not a finite number");
        }
        positions.push_back(c);
      }
    }
  }

  void addColours(const aiMesh& mesh)
  {
    if (!mesh.HasVertexColors(0))
    {
      allColoured = false;
      return;
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    {
      const aiColor4D& c = mesh.mColors[0][v];
      for (const float value : {c.r, c.g, c.b})
      {
        const float clamped = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
        clampedColours += clamped != value;
        colours.push_back(clamped);
      }
    }
  }

  void addUvs(const aiMesh& mesh)
  {
    if (!mesh.HasTextureCoords(0))
    {
      allMapped = false;
      return;
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    {
      const aiVector3D& uv = mesh.mTextureCoords[0][v];
      // A project keeps numbers of at most 1e30 in magnitude.
      uvs.push_back(std::isfinite(uv.x) && std::fabs(uv.x) <= 1e30f ? uv.x : 0.0f);
      uvs.push_back(std::isfinite(uv.y) && std::fabs(uv.y) <= 1e30f ? uv.y : 0.0f);
    }
  }

  // The mesh's triangles, its vertices numbered from `base`.
  void addFaces(const aiMesh& mesh, size_t base)
  {
    std::vector<int>& materialTriangles = trianglesByMaterial[mesh.mMaterialIndex];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3)
      {
        ++skippedPrimitives;
        continue;
      }
      const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      if (a >= mesh.mNumVertices || b >= mesh.mNumVertices || c >= mesh.mNumVertices)
      {
        throw model::FileFormatError(name + ": mesh \"" + mesh.mName.C_Str() + "\" face " + std::to_string(f) +
                                     ": vertex index out of range (0.." + std::to_string(mesh.mNumVertices - 1) + ")");
      }
      if (a == b || b == c || a == c)
      {
        ++degenerate;
        continue;
      }
      materialTriangles.push_back(static_cast<int>(triangles.size() / 3));
      for (const unsigned i : {a, b, c})
      {
        triangles.push_back(static_cast<int>(base + i));
      }
    }
  }

  // The mesh's morph targets, as pieces of deltas starting at vertex `base`.
  void addTargets(const aiMesh& mesh, const aiMatrix3x3& linear, size_t base)
  {
    for (unsigned k = 0; k < mesh.mNumAnimMeshes; ++k)
    {
      const aiAnimMesh& anim = *mesh.mAnimMeshes[k];
      std::vector<std::string>& byIndex = targetsOfMesh[&mesh];
      byIndex.resize(mesh.mNumAnimMeshes);
      if (anim.mVertices == nullptr || anim.mNumVertices != mesh.mNumVertices)
      {
        continue; // a target that does not move positions (normals or colours only)
      }
      const std::string targetName = nameFromFile(anim.mName.C_Str(), "target " + std::to_string(k), targetNames);
      byIndex[k] = targetName;
      std::vector<float> deltas = targetDeltas(mesh, anim, linear, targetName);
      if (!targets.count(targetName))
      {
        if (targetOrder.size() >= model::limits::maxMorphTargets)
        {
          throw model::FileFormatError(name + ": too many morph targets (the limit is " +
                                       std::to_string(model::limits::maxMorphTargets) + ")");
        }
        targetOrder.push_back(targetName);
      }
      targets[targetName].emplace_back(base, std::move(deltas));
    }
  }

  std::vector<float> targetDeltas(const aiMesh& mesh, const aiAnimMesh& anim, const aiMatrix3x3& linear,
                                  const std::string& targetName) const
  {
    std::vector<float> deltas;
    deltas.reserve(3 * mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    {
      // Assimp gives a target's positions absolute (base + delta); a delta is a direction, so
      // only the transform's linear part applies to it.
      const aiVector3D d = linear * (anim.mVertices[v] - mesh.mVertices[v]);
      for (const float c : {d.x, d.y, d.z})
      {
        if (!std::isfinite(c) || std::fabs(c) > 1e30f)
        {
          throw model::FileFormatError(name + ": morph target \"" + targetName + "\" vertex " + std::to_string(v) +
                                       ": a delta is not a finite number");
        }
        deltas.push_back(c);
      }
    }
    return deltas;
  }

  void addNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, int depth)
  {
    if (depth > 256)
    {
      throw model::FileFormatError(name + ": the scene's node hierarchy is deeper than 256");
    }
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m)
    {
      if (node.mMeshes[m] < scene.mNumMeshes)
      {
        addMesh(*scene.mMeshes[node.mMeshes[m]], transform);
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
    {
      addNode(scene, *node.mChildren[c], transform, depth + 1);
    }
  }
};

// A material's name and colour (its base-colour image: textureOf). A name that cannot be kept
// (nameFromFile) becomes "material INDEX".
model::MeshPart partOf(const aiMaterial& material, unsigned index, NameCounts& names)
{
  model::MeshPart part;
  aiString name;
  part.name = nameFromFile(material.Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? std::string(name.C_Str()) : std::string(),
                           "material " + std::to_string(index), names);
  aiColor4D colour;
  if (material.Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS ||
      material.Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS)
  {
    if (std::isfinite(colour.r) && std::isfinite(colour.g) && std::isfinite(colour.b))
    {
      part.colour = Eigen::Vector3f(std::clamp(colour.r, 0.0f, 1.0f), std::clamp(colour.g, 0.0f, 1.0f),
                                    std::clamp(colour.b, 0.0f, 1.0f));
    }
  }
  return part;
}

std::string textureOf(const aiMaterial& material)
{
  aiString file;
  for (const aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE})
  {
    if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &file) == AI_SUCCESS && file.length > 0)
    {
      return file.C_Str();
    }
  }
  return {};
}

// Refuses what is not a file or is too large, before Assimp reads it.
void checkReadable(const std::filesystem::path& path, const std::string& name)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
  {
    throw model::FileFormatError(name + ": cannot read: not a file");
  }
  if (std::filesystem::file_size(path, error) > model::limits::maxFileBytes)
  {
    throw model::FileFormatError(name + ": larger than " + std::to_string(model::limits::maxFileBytes) + " bytes");
  }
}

// The mesh, and the colours and texture coordinates if every mesh of the scene has them.
void setMesh(const Builder& builder, const std::string& name, ImportResult& result)
{
  const Eigen::Index n = static_cast<Eigen::Index>(builder.positions.size() / 3);
  result.document = meshOnlyDocument(
    model::TriangleMesh(Eigen::Map<const Eigen::Matrix3Xf>(builder.positions.data(), 3, n),
                        Eigen::Map<const Eigen::Matrix3Xi>(builder.triangles.data(), 3,
                                                           static_cast<Eigen::Index>(builder.triangles.size() / 3))));
  if (builder.allColoured && !builder.colours.empty())
  {
    result.document.face.skinColours = Eigen::Map<const Eigen::Matrix3Xf>(builder.colours.data(), 3, n);
  }
  else if (!builder.colours.empty())
  {
    result.warnings.push_back(name + ": only some meshes have vertex colours; colours are left out");
  }
  model::Face& face = result.document.face;
  if (builder.allMapped && !builder.uvs.empty())
  {
    face.uvs = Eigen::Map<const Eigen::Matrix2Xf>(builder.uvs.data(), 2, n);
  }
  else if (!builder.uvs.empty())
  {
    result.warnings.push_back(name + ": only some meshes have texture coordinates; they are left out");
  }
}

// A material's base-colour texture `texture` (textureOf) as the face's: an image the scene
// embeds, or a file beside it.
void setTexture(const aiScene& scene, const std::string& texture, const std::filesystem::path& path,
                const std::string& name, ImportResult& result)
{
  model::Face& face = result.document.face;
  // "*N" (glTF/GLB) or the name of a file the scene embeds (FBX): the bytes in the file win.
  const aiTexture* embedded = scene.GetEmbeddedTexture(texture.c_str());
  if (embedded != nullptr || texture[0] == '*')
  {
    model::EmbeddedImage image;
    if (const auto problem = embeddedImageOf(embedded, image))
    {
      result.warnings.push_back(name + ": the base-colour image " + *problem + "; the face shows its colours instead");
    }
    else if (face.uvs.cols() == 0)
    {
      result.warnings.push_back(name + ": the embedded base-colour image ignored: the mesh has no texture coordinates");
    }
    else
    {
      face.baseColourImage = std::move(image);
    }
  }
  else
  {
    const std::filesystem::path file = path.parent_path() / texture;
    if (const auto problem = model::textureFileProblem(file, face.uvs.cols() > 0))
    {
      result.warnings.push_back(name + ": texture " + file.string() + " " + *problem);
    }
    else
    {
      face.baseColourTexture = file;
    }
  }
}

// One part per material that has triangles, and the first base-colour texture; returns what
// became of the material names.
NameCounts setParts(const aiScene& scene, Builder& builder, const std::filesystem::path& path, const std::string& name,
                    ImportResult& result)
{
  NameCounts partNames;
  if (!(builder.trianglesByMaterial.size() > 1 || (scene.mNumMaterials > 0 && builder.trianglesByMaterial.size() == 1)))
  {
    return partNames;
  }
  if (builder.trianglesByMaterial.size() > model::limits::maxMeshParts)
  {
    throw model::FileFormatError(name + ": too many materials (the limit is " +
                                 std::to_string(model::limits::maxMeshParts) + ")");
  }
  model::Face& face = result.document.face;
  std::set<std::string> taken;
  for (auto& [index, triangles] : builder.trianglesByMaterial)
  {
    if (triangles.empty())
    {
      continue;
    }
    model::MeshPart part = index < scene.mNumMaterials ? partOf(*scene.mMaterials[index], index, partNames)
                                                       : model::MeshPart{"material " + std::to_string(index), {}, {}};
    // Part names are unique (a project refuses two of one name): "skin", "skin (3)", ...
    const std::string base = part.name.size() + 24 <= model::limits::maxNameBytes ? part.name : "material";
    for (unsigned k = index; taken.count(part.name) > 0; ++k)
    {
      part.name = base + " (" + std::to_string(k) + ")";
    }
    taken.insert(part.name);
    part.triangles = std::move(triangles);
    std::sort(part.triangles.begin(), part.triangles.end());
    face.parts.push_back(std::move(part));
    const std::string texture = index < scene.mNumMaterials ? textureOf(*scene.mMaterials[index]) : "";
    if (!texture.empty() && face.baseColourTexture.empty() && face.baseColourImage.empty())
    {
      setTexture(scene, texture, path, name, result);
    }
  }
  if (face.parts.size() == 1 && !face.parts.front().colour && face.baseColourTexture.empty() &&
      face.baseColourImage.empty())
  {
    face.parts.clear(); // one plain part says nothing the whole skin does not
  }
  return partNames;
}

// The morph targets, matched across meshes by name; zero where a mesh has no target of the name.
void setMorphTargets(Builder& builder, ImportResult& result)
{
  const Eigen::Index n = static_cast<Eigen::Index>(builder.positions.size() / 3);
  for (const std::string& targetName : builder.targetOrder)
  {
    model::MorphTarget target{targetName, Eigen::Matrix3Xf::Zero(3, n)};
    for (const auto& [base, deltas] : builder.targets[targetName])
    {
      target.deltas.middleCols(static_cast<Eigen::Index>(base), static_cast<Eigen::Index>(deltas.size() / 3)) =
        Eigen::Map<const Eigen::Matrix3Xf>(deltas.data(), 3, static_cast<Eigen::Index>(deltas.size() / 3));
    }
    result.document.face.morphTargets.push_back(std::move(target));
  }
}

// The scene's animations of morph-target weights, as weights of the face's morph targets (by the
// targets' names): the keys of the first channel whose mesh has targets (a face's skin; other
// meshes' channels, such as its eyes', animate the same targets alike).
void setMorphAnimations(const aiScene& scene, const Builder& builder, ImportResult& result)
{
  const auto& targets = result.document.face.morphTargets;
  if (targets.empty() || builder.targetsOfMesh.empty())
  {
    return;
  }
  // A channel's keys index a mesh's own targets; the first mesh with targets gives their names.
  const std::vector<std::string>* names = nullptr;
  for (unsigned m = 0; m < scene.mNumMeshes && names == nullptr; ++m)
  {
    const auto it = builder.targetsOfMesh.find(scene.mMeshes[m]);
    names = it != builder.targetsOfMesh.end() ? &it->second : nullptr;
  }
  if (names == nullptr)
  {
    return;
  }
  std::map<std::string, Eigen::Index> row;
  for (size_t i = 0; i < targets.size(); ++i)
  {
    row[targets[i].name] = static_cast<Eigen::Index>(i);
  }
  for (unsigned a = 0; a < scene.mNumAnimations; ++a)
  {
    const aiAnimation& animation = *scene.mAnimations[a];
    if (animation.mNumMorphMeshChannels == 0 || animation.mMorphMeshChannels[0]->mNumKeys == 0)
    {
      continue;
    }
    const aiMeshMorphAnim& channel = *animation.mMorphMeshChannels[0];
    const double ticks = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
    model::MorphAnimation out;
    out.name = animation.mName.length > 0 ? animation.mName.C_Str() : "animation " + std::to_string(a);
    out.weights = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(targets.size()), channel.mNumKeys);
    for (unsigned k = 0; k < channel.mNumKeys; ++k)
    {
      const aiMeshMorphKey& key = channel.mKeys[k];
      const double time = key.mTime / ticks;
      if (!out.times.empty() && !(time > out.times.back()))
      {
        throw model::FileFormatError(builder.name + ": animation " + out.name + ": key " + std::to_string(k) + " at " +
                                     std::to_string(time) + " s is not after the one before");
      }
      out.times.push_back(time);
      for (unsigned v = 0; v < key.mNumValuesAndWeights; ++v)
      {
        const unsigned index = key.mValues[v];
        if (index < names->size() && !(*names)[index].empty())
        {
          out.weights(row.at((*names)[index]), k) = static_cast<float>(key.mWeights[v]);
        }
      }
    }
    result.morphAnimations.push_back(std::move(out));
  }
}

// What was renamed, skipped, dropped, clamped or joined on the way.
void addWarnings(const aiScene& scene, const Builder& builder, const NameCounts& partNames, const std::string& name,
                 std::vector<std::string>& warnings)
{
  const size_t renamed = partNames.renamed + builder.targetNames.renamed;
  const size_t latin1 = partNames.latin1 + builder.targetNames.latin1;
  if (renamed > 0)
  {
    warnings.push_back(name + ": " + std::to_string(renamed) +
                       " material or morph target names renamed (a name must be 1 to " +
                       std::to_string(model::limits::maxNameBytes) + " bytes of UTF-8)");
  }
  if (latin1 > 0)
  {
    warnings.push_back(name + ": " + std::to_string(latin1) +
                       " material or morph target names are not UTF-8: read as Latin-1");
  }
  if (builder.skippedPrimitives > 0)
  {
    warnings.push_back(name + ": " + std::to_string(builder.skippedPrimitives) +
                       " lines and points skipped (a face mesh takes triangles only)");
  }
  if (builder.degenerate > 0)
  {
    warnings.push_back(name + ": " + std::to_string(builder.degenerate) + " degenerate triangles dropped");
  }
  if (builder.clampedColours > 0)
  {
    warnings.push_back(name + ": " + std::to_string(builder.clampedColours) + " colour values outside 0..1 clamped");
  }
  reportAnimations(scene, name, warnings);
  if (scene.mNumMeshes > 1)
  {
    warnings.push_back(name + ": " + std::to_string(scene.mNumMeshes) + " meshes joined into one face mesh");
  }
  warnings.push_back(name + ": a mesh only: no muscles, tags or eyes yet");
}

class AssimpImporter final : public Importer
{
public:
  std::string name() const override { return "assimp"; }
  AssimpImporter()
  {
    std::string list;
    Assimp::Importer().GetExtensionList(list); // "*.3ds;*.fbx;..."
    size_t start = 0;
    while (start < list.size())
    {
      size_t end = list.find(';', start);
      if (end == std::string::npos)
      {
        end = list.size();
      }
      std::string extension = list.substr(start, end - start);
      if (extension.rfind("*", 0) == 0)
      {
        extension.erase(0, 1);
      }
      if (!extension.empty() && !ownFormats.count(extension))
      {
        extensions_.push_back(extension);
      }
      start = end + 1;
    }
  }
  std::vector<std::string> extensions() const override { return extensions_; }
  unsigned provides() const override { return providesMesh; }
  // Below the specific importers (PLY/OFF/STL 60, OBJ 50), which it does not claim anyway.
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 ? 40 : 0;
  }

  ImportResult read(const std::filesystem::path& path, const Options&) const override
  {
    const std::string name = path.string();
    checkReadable(path, name);
    constexpr unsigned flags =
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;
    meshes::probeAssimpInChild(name, name, flags); // a file that crashes Assimp is refused (AssimpProbe.h)
    const meshes::AssimpLog log;                   // Assimp's own messages become warnings, never printed
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(name, flags);
    if (scene == nullptr)
    {
      throw model::FileFormatError(name + ": " + importer.GetErrorString());
    }
    if (scene->mRootNode == nullptr)
    {
      throw model::FileFormatError(name + ": the scene has no nodes");
    }
    Builder builder;
    builder.name = name;
    builder.addNode(*scene, *scene->mRootNode, aiMatrix4x4(), 0);
    if (builder.triangles.empty())
    {
      throw model::FileFormatError(name + ": no faces: the scene has no triangles");
    }
    ImportResult result;
    setMesh(builder, name, result);
    const NameCounts partNames = setParts(*scene, builder, path, name, result);
    setMorphTargets(builder, result);
    setMorphAnimations(*scene, builder, result);
    addWarnings(*scene, builder, partNames, name, result.warnings);
    const std::vector<std::string> assimpSaid = log.warnings(name);
    result.warnings.insert(result.warnings.end(), assimpSaid.begin(), assimpSaid.end());
    return result;
  }

private:
  std::vector<std::string> extensions_;
};

} // namespace

std::unique_ptr<Importer> makeAssimpImporter()
{
  return std::make_unique<AssimpImporter>();
}

} // namespace mien::plugin
