// Reading project files and expression libraries: parseProject and parseLibrary (declared in
// ProjectFile.h), through a ProjectReader that validates every field before anything is returned.
#include "model/formats/ProjectFile.h"

#include "model/base/JsonReader.h"
#include "model/base/Limits.h"
#include "model/formats/ObjFile.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace mien::model
{
namespace
{

using Json = nlohmann::ordered_json;

class ProjectReader
{
public:
  ProjectReader(std::string sourceName, std::filesystem::path baseDir)
    : json_(sourceName)
    , source_(std::move(sourceName))
    , baseDir_(std::move(baseDir))
  {
  }

  ExpressionLibrary readLibrary(const Json& root, const PrimitiveSet& primitives, std::vector<std::string>& warnings)
  {
    json_.object(root, "", {"format", "version", "expressions"});
    readHeader(root, "mien-library", "libraries");
    LoadedProject result;
    readExpressions(json_.member(root, "", "expressions"), primitives, result);
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    return std::move(result.document.library);
  }

  LoadedProject read(const Json& root)
  {
    LoadedProject result;
    Document& doc = result.document;
    json_.object(root, "",
                 {"format", "version", "mesh", "eyes", "tags", "rig", "landmarks", "expressions", "clips",
                  "morph_targets", "pose", "vocabularies"});
    readHeader(root, "mien", "project files");
    readSkin(json_.member(root, "", "mesh"), doc);
    if (const Json* targets = json_.optionalMember(root, "morph_targets"))
    {
      readMorphTargets(*targets, doc);
    }
    if (const Json* eyes = json_.optionalMember(root, "eyes"))
    {
      readEyes(*eyes, doc);
    }
    if (const Json* tags = json_.optionalMember(root, "tags"))
    {
      readTags(*tags, doc);
    }
    readRig(json_.member(root, "", "rig"), doc);
    if (const Json* landmarks = json_.optionalMember(root, "landmarks"))
    {
      doc.face.landmarks = readLandmarkObject(json_, *landmarks, "/landmarks", doc.face.mesh.vertexCount());
    }
    const PrimitiveSet primitives(doc.face.rig);
    if (const Json* expressions = json_.optionalMember(root, "expressions"))
    {
      readExpressions(*expressions, primitives, result);
    }
    if (const Json* clips = json_.optionalMember(root, "clips"))
    {
      readClips(*clips, primitives, result);
    }
    if (const Json* pose = json_.optionalMember(root, "pose"))
    {
      doc.pose.values = readValues(*pose, "/pose", primitives, result);
    }
    if (const Json* vocabularies = json_.optionalMember(root, "vocabularies"))
    {
      readVocabularies(*vocabularies, primitives, result);
    }
    return result;
  }

private:
  // "format" and "version": what kind of file this is, and that this program reads its version.
  void readHeader(const Json& root, const std::string& format, const std::string& kinds)
  {
    const Json& value = json_.member(root, "", "format");
    if (!value.is_string() || value.get<std::string>() != format)
    {
      json_.expected("/format", "\"" + format + "\"", value);
    }
    const long long version = json_.integer(json_.member(root, "", "version"), "/version", 0, 1 << 30);
    if (version != projectFormatVersion)
    {
      json_.fail("/version", "this program reads version " + std::to_string(projectFormatVersion) + " " + kinds +
                               ", not version " + std::to_string(version));
    }
  }

  // "morph_targets": [{"name": ..., "deltas": [x0, y0, z0, x1, ...]}], one delta per skin vertex.
  void readMorphTargets(const Json& value, Document& doc)
  {
    const std::string path = "/morph_targets";
    const Json& list = json_.array(value, path, limits::maxMorphTargets);
    const size_t expected = 3 * static_cast<size_t>(doc.face.mesh.vertexCount());
    for (size_t t = 0; t < list.size(); ++t)
    {
      const std::string tPath = childPath(path, t);
      json_.object(list[t], tPath, {"name", "deltas"});
      MorphTarget target;
      target.name = json_.name(json_.member(list[t], tPath, "name"), childPath(tPath, "name"));
      const std::string dPath = childPath(tPath, "deltas");
      const Json& deltas = json_.array(json_.member(list[t], tPath, "deltas"), dPath, 3 * limits::maxVertices);
      if (deltas.size() != expected)
      {
        json_.fail(dPath, "expected 3 numbers per skin vertex (" + std::to_string(expected) + "), got " +
                            std::to_string(deltas.size()));
      }
      target.deltas.resize(3, static_cast<Eigen::Index>(expected / 3));
      for (size_t i = 0; i < deltas.size(); ++i)
      {
        target.deltas.data()[i] = json_.floatNumber(deltas[i], childPath(dPath, i));
      }
      doc.face.morphTargets.push_back(std::move(target));
    }
  }

  TriangleMesh readMesh(const Json& value, const std::string& path, bool colours = false)
  {
    if (colours)
    {
      json_.object(value, path, {"vertices", "triangles", "colours", "uvs", "texture", "parts"});
    }
    else
    {
      json_.object(value, path, {"vertices", "triangles"});
    }
    const std::string vPath = childPath(path, "vertices");
    const Json& vertices = json_.array(json_.member(value, path, "vertices"), vPath, limits::maxVertices);
    Eigen::Matrix3Xf positions(3, static_cast<Eigen::Index>(vertices.size()));
    for (size_t v = 0; v < vertices.size(); ++v)
    {
      positions.col(static_cast<Eigen::Index>(v)) = json_.vector3(vertices[v], childPath(vPath, v));
    }
    const std::string tPath = childPath(path, "triangles");
    const Json& triangles = json_.array(json_.member(value, path, "triangles"), tPath, limits::maxTriangles);
    Eigen::Matrix3Xi indices(3, static_cast<Eigen::Index>(triangles.size()));
    const long long last = static_cast<long long>(vertices.size()) - 1;
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      const std::string p = childPath(tPath, t);
      const Json& tri = triangles[t];
      if (!tri.is_array() || tri.size() != 3)
      {
        json_.expected(p, "an array of 3 vertex indices", tri);
      }
      for (size_t c = 0; c < 3; ++c)
      {
        if (last < 0)
        {
          json_.fail(childPath(p, c), "refers to a vertex, but the mesh has no vertices");
        }
        indices(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(t)) =
          static_cast<int>(json_.integer(tri[c], childPath(p, c), 0, last));
      }
      const auto col = indices.col(static_cast<Eigen::Index>(t));
      if (col[0] == col[1] || col[1] == col[2] || col[0] == col[2])
      {
        json_.fail(p, "a triangle needs 3 different vertices");
      }
    }
    return TriangleMesh(std::move(positions), std::move(indices));
  }

  void readSkin(const Json& value, Document& doc)
  {
    readSkinGeometry(value, doc);
    if (value.is_object())
    {
      readSkinSurface(value, doc);
    }
    if (const Json* colours = value.is_object() ? json_.optionalMember(value, "colours") : nullptr)
    {
      const Json& list = json_.array(*colours, "/mesh/colours", limits::maxVertices);
      if (static_cast<int>(list.size()) != doc.face.mesh.vertexCount())
      {
        json_.fail("/mesh/colours", "expected one colour per vertex (" + std::to_string(doc.face.mesh.vertexCount()) +
                                      "), got " + std::to_string(list.size()));
      }
      doc.face.skinColours.resize(3, static_cast<Eigen::Index>(list.size()));
      for (size_t v = 0; v < list.size(); ++v)
      {
        const std::string path = childPath("/mesh/colours", v);
        if (!list[v].is_array() || list[v].size() != 3)
        {
          json_.expected(path, "an array of 3 numbers [r, g, b] in [0, 1]", list[v]);
        }
        for (size_t c = 0; c < 3; ++c)
        {
          doc.face.skinColours(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(v)) =
            json_.numberInRange(list[v][c], childPath(path, c), 0.0f, 1.0f);
        }
      }
    }
  }

  // "uvs": [[u, v], ...] one per vertex; "texture": the base-colour image; "parts": named groups of
  // triangles [{"name", "triangles": [...], "colour": [r, g, b]}], no triangle in two parts.
  void readSkinSurface(const Json& value, Document& doc)
  {
    if (const Json* uvs = json_.optionalMember(value, "uvs"))
    {
      readUvs(*uvs, doc);
    }
    if (const Json* texture = json_.optionalMember(value, "texture"))
    {
      const std::string name = json_.string(*texture, "/mesh/texture", limits::maxStringBytes);
      if (name.empty())
      {
        json_.fail("/mesh/texture", "expected the path of a PNG or JPEG image, got an empty string");
      }
      const std::filesystem::path file(name);
      doc.face.baseColourTexture = file.is_absolute() ? file : baseDir_ / file;
    }
    if (const Json* parts = json_.optionalMember(value, "parts"))
    {
      readParts(*parts, doc);
    }
  }

  void readUvs(const Json& uvs, Document& doc)
  {
    const int vertexCount = doc.face.mesh.vertexCount();
    const Json& list = json_.array(uvs, "/mesh/uvs", limits::maxVertices);
    if (static_cast<int>(list.size()) != vertexCount)
    {
      json_.fail("/mesh/uvs", "expected one [u, v] per vertex (" + std::to_string(vertexCount) + "), got " +
                                std::to_string(list.size()));
    }
    doc.face.uvs.resize(2, vertexCount);
    for (size_t v = 0; v < list.size(); ++v)
    {
      const std::string path = childPath("/mesh/uvs", v);
      if (!list[v].is_array() || list[v].size() != 2)
      {
        json_.expected(path, "an array of 2 numbers [u, v]", list[v]);
      }
      for (size_t c = 0; c < 2; ++c)
      {
        doc.face.uvs(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(v)) =
          json_.floatNumber(list[v][c], childPath(path, c));
      }
    }
  }

  void readParts(const Json& parts, Document& doc)
  {
    const Json& list = json_.array(parts, "/mesh/parts", limits::maxMeshParts);
    const long long lastTriangle = doc.face.mesh.triangleCount() - 1;
    std::vector<char> used(static_cast<size_t>(doc.face.mesh.triangleCount()), 0);
    for (size_t p = 0; p < list.size(); ++p)
    {
      const std::string pPath = childPath("/mesh/parts", p);
      json_.object(list[p], pPath, {"name", "triangles", "colour", "hidden", "muscles"});
      MeshPart part;
      part.name = json_.name(json_.member(list[p], pPath, "name"), childPath(pPath, "name"));
      for (const MeshPart& earlier : doc.face.parts)
      {
        if (earlier.name == part.name)
        {
          json_.fail(childPath(pPath, "name"), "a part named \"" + part.name + "\" comes earlier");
        }
      }
      const std::string tPath = childPath(pPath, "triangles");
      const Json& triangles = json_.array(json_.member(list[p], pPath, "triangles"), tPath, limits::maxTriangles);
      for (size_t i = 0; i < triangles.size(); ++i)
      {
        const int t = static_cast<int>(json_.integer(triangles[i], childPath(tPath, i), 0, lastTriangle));
        if (used[static_cast<size_t>(t)] != 0)
        {
          json_.fail(childPath(tPath, i), "triangle " + std::to_string(t) + " is already in a part");
        }
        used[static_cast<size_t>(t)] = 1;
        part.triangles.push_back(t);
      }
      std::sort(part.triangles.begin(), part.triangles.end());
      if (const Json* colour = json_.optionalMember(list[p], "colour"))
      {
        const std::string cPath = childPath(pPath, "colour");
        if (!colour->is_array() || colour->size() != 3)
        {
          json_.expected(cPath, "an array of 3 numbers [r, g, b] in [0, 1]", *colour);
        }
        Eigen::Vector3f rgb;
        for (size_t c = 0; c < 3; ++c)
        {
          rgb[static_cast<Eigen::Index>(c)] = json_.numberInRange((*colour)[c], childPath(cPath, c), 0.0f, 1.0f);
        }
        part.colour = rgb;
      }
      if (const Json* hidden = json_.optionalMember(list[p], "hidden"))
      {
        if (!hidden->is_boolean())
        {
          json_.expected(childPath(pPath, "hidden"), "true or false", *hidden);
        }
        part.hidden = hidden->get<bool>();
      }
      if (const Json* muscles = json_.optionalMember(list[p], "muscles"))
      {
        if (!muscles->is_boolean())
        {
          json_.expected(childPath(pPath, "muscles"), "true or false (whether the muscles move the part)", *muscles);
        }
        part.muscles = muscles->get<bool>();
      }
      doc.face.parts.push_back(std::move(part));
    }
  }

  void readSkinGeometry(const Json& value, Document& doc)
  {
    if (value.is_object() && value.contains("path"))
    {
      json_.object(value, "/mesh", {"path", "colours", "uvs", "texture", "parts"});
      doc.meshPath = json_.string(value["path"], "/mesh/path", limits::maxStringBytes);
      const std::filesystem::path meshFile = baseDir_ / doc.meshPath;
      try
      {
        doc.face.mesh = readObjMesh(meshFile);
      }
      catch (const std::exception& e)
      {
        json_.fail("/mesh/path", std::string("cannot read the mesh: ") + e.what());
      }
      return;
    }
    doc.face.mesh = readMesh(value, "/mesh", true);
    if (doc.face.mesh.triangleCount() == 0)
    {
      json_.fail("/mesh/triangles", "expected at least one triangle");
    }
  }

  void readEyes(const Json& value, Document& doc)
  {
    json_.object(value, "/eyes", {"left", "right"});
    const auto readEye = [&](const char* side, TriangleMesh& mesh, Eigen::Vector3f& centre) {
      const std::string path = childPath("/eyes", side);
      const Json& eye = json_.member(value, "/eyes", side);
      json_.object(eye, path, {"centre", "mesh"});
      centre = json_.vector3(json_.member(eye, path, "centre"), childPath(path, "centre"));
      if (const Json* m = json_.optionalMember(eye, "mesh"))
      {
        mesh = readMesh(*m, childPath(path, "mesh"));
      }
    };
    readEye("left", doc.face.leftEye, doc.face.rig.leftEyeCentre);
    readEye("right", doc.face.rightEye, doc.face.rig.rightEyeCentre);
  }

  // A tag's or a wrinkle's vertices (distinct, in the mesh, up to `last`) and, in `field`, one
  // number for each (`what`: "weight", "depth"), each read by `number`.
  template <typename ReadNumber>
  void readVertexValues(const Json& object, const std::string& path, const char* field, const char* what,
                        long long last, std::vector<int>& vertices, std::vector<float>& values, ReadNumber number) const
  {
    const std::string vPath = childPath(path, "vertices");
    const Json& listed = json_.array(json_.member(object, path, "vertices"), vPath, limits::maxVertices);
    const std::string nPath = childPath(path, field);
    const Json& numbers = json_.array(json_.member(object, path, field), nPath, limits::maxVertices);
    if (numbers.size() != listed.size())
    {
      json_.fail(nPath, std::string("expected one ") + what + " per vertex (" + std::to_string(listed.size()) +
                          "), got " + std::to_string(numbers.size()));
    }
    std::set<int> seen;
    for (size_t k = 0; k < listed.size(); ++k)
    {
      const int v = static_cast<int>(json_.integer(listed[k], childPath(vPath, k), 0, last));
      if (!seen.insert(v).second)
      {
        json_.fail(childPath(vPath, k), "vertex " + std::to_string(v) + " is listed twice");
      }
      vertices.push_back(v);
      values.push_back(number(numbers[k], childPath(nPath, k)));
    }
  }

  void readTags(const Json& value, Document& doc)
  {
    const Json& tags = json_.array(value, "/tags", limits::maxTags);
    const long long last = doc.face.mesh.vertexCount() - 1;
    for (size_t i = 0; i < tags.size(); ++i)
    {
      const std::string path = childPath("/tags", i);
      const Json& t = tags[i];
      json_.object(t, path, {"name", "vertices", "weights"});
      Tag tag;
      tag.name = json_.name(json_.member(t, path, "name"), childPath(path, "name"));
      if (doc.face.tags.find(tag.name) != nullptr)
      {
        json_.fail(childPath(path, "name"), "a second tag named \"" + tag.name + "\"");
      }
      readVertexValues(t, path, "weights", "weight", last, tag.vertices, tag.weights,
                       [&](const Json& w, const std::string& at) { return json_.numberInRange(w, at, 0.0f, 1.0f); });
      doc.face.tags.set(std::move(tag));
    }
  }

  // After the muscles: each wrinkle names one of them.
  void readWrinkles(const Json& value, Document& doc)
  {
    Rig& rig = doc.face.rig;
    const Json& list = json_.array(value, "/rig/wrinkles", limits::maxWrinkles);
    const long long last = doc.face.mesh.vertexCount() - 1;
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string path = childPath("/rig/wrinkles", i);
      const Json& w = list[i];
      json_.object(w, path, {"name", "muscle", "vertices", "depths"});
      Wrinkle wrinkle;
      wrinkle.name = json_.name(json_.member(w, path, "name"), childPath(path, "name"));
      for (const Wrinkle& other : rig.wrinkles)
      {
        if (other.name == wrinkle.name)
        {
          json_.fail(childPath(path, "name"), "a second wrinkle named \"" + wrinkle.name + "\"");
        }
      }
      wrinkle.muscle = json_.name(json_.member(w, path, "muscle"), childPath(path, "muscle"));
      if (rig.findMuscle(wrinkle.muscle) < 0)
      {
        json_.fail(childPath(path, "muscle"), "no muscle named \"" + wrinkle.muscle + "\"");
      }
      readVertexValues(w, path, "depths", "depth", last, wrinkle.vertices, wrinkle.depths,
                       [&](const Json& d, const std::string& at) { return json_.floatNumber(d, at); });
      rig.wrinkles.push_back(std::move(wrinkle));
    }
  }

  TagRotation readTagRotation(const Json& value, const std::string& path, const Document& doc)
  {
    json_.object(value, path, {"pivot", "axis", "tag"});
    TagRotation r;
    r.pivot = json_.vector3(json_.member(value, path, "pivot"), childPath(path, "pivot"));
    r.axis = json_.vector3(json_.member(value, path, "axis"), childPath(path, "axis"));
    if (r.axis.squaredNorm() == 0.0f)
    {
      json_.fail(childPath(path, "axis"), "expected a non-zero axis");
    }
    r.tag = json_.string(json_.member(value, path, "tag"), childPath(path, "tag"), limits::maxNameBytes);
    if (!r.tag.empty() && doc.face.tags.find(r.tag) == nullptr)
    {
      json_.fail(childPath(path, "tag"), "no tag named \"" + r.tag + "\" (see /tags)");
    }
    return r;
  }

  // A muscle's "kind": absent in files from before there were kinds, which are all linear.
  MuscleKind readMuscleKind(const Json& m, const std::string& path) const
  {
    const Json* kind = m.is_object() ? json_.optionalMember(m, "kind") : nullptr;
    if (kind == nullptr)
    {
      return MuscleKind::Linear;
    }
    static constexpr std::array<std::pair<const char*, MuscleKind>, 3> kinds{
      {{"linear", MuscleKind::Linear}, {"sphincter", MuscleKind::Sphincter}, {"sheet", MuscleKind::Sheet}}};
    return json_.oneOf(*kind, childPath(path, "kind"), kinds);
  }

  Muscle readMuscle(const Json& m, const std::string& path)
  {
    Muscle muscle;
    muscle.kind = readMuscleKind(m, path);
    switch (muscle.kind)
    {
      case MuscleKind::Linear:
        json_.object(m, path,
                     {"name", "side", "mirror", "head", "tail", "falloff_start", "falloff_end", "zone_degrees",
                      "edge_softness", "end_softness", "tail_softness", "scale", "kind"});
        break;
      case MuscleKind::Sphincter:
        json_.object(m, path,
                     {"name", "kind", "side", "mirror", "centre", "axis", "normal", "semi_axis_x", "semi_axis_y",
                      "depth", "profile", "scale"});
        break;
      case MuscleKind::Sheet:
        json_.object(m, path,
                     {"name", "kind", "side", "mirror", "origin", "fibre", "normal", "width", "length", "depth",
                      "falloff_along", "falloff_across", "scale"});
        break;
    }
    muscle.name = json_.name(json_.member(m, path, "name"), childPath(path, "name"));
    if (PrimitiveSet::isReservedName(muscle.name))
    {
      json_.fail(childPath(path, "name"), "\"" + muscle.name + "\" is the name of a built-in primitive");
    }
    static constexpr std::array<std::pair<const char*, Side>, 3> sides{
      {{"left", Side::Left}, {"right", Side::Right}, {"centre", Side::Centre}}};
    muscle.side = json_.oneOf(json_.member(m, path, "side"), childPath(path, "side"), sides);
    muscle.mirror = json_.string(json_.member(m, path, "mirror"), childPath(path, "mirror"), limits::maxNameBytes);
    switch (muscle.kind)
    {
      case MuscleKind::Linear: readLinearShape(m, path, muscle); break;
      case MuscleKind::Sphincter: readSphincterShape(m, path, muscle.sphincter); break;
      case MuscleKind::Sheet: readSheetShape(m, path, muscle.sheet); break;
    }
    // The shape's rules are the model's (shapeFault, which the kernels also obey): one definition.
    if (const std::optional<MuscleFault> fault = shapeFault(muscle))
    {
      const Json& value = json_.member(m, path, fault->field.c_str());
      const std::string at = childPath(path, fault->field);
      if (value.is_array()) // a direction: "got an array of 3" would say nothing
      {
        json_.fail(at, "expected " + fault->expected);
      }
      json_.expected(at, fault->expected, value);
    }
    muscle.scale = json_.floatNumber(json_.member(m, path, "scale"), childPath(path, "scale"));
    return muscle;
  }

  void readLinearShape(const Json& m, const std::string& path, Muscle& muscle)
  {
    muscle.head = json_.vector3(json_.member(m, path, "head"), childPath(path, "head"));
    muscle.tail = json_.vector3(json_.member(m, path, "tail"), childPath(path, "tail"));
    if (muscle.head == muscle.tail)
    {
      json_.fail(childPath(path, "tail"), "the tail must differ from the head");
    }
    muscle.falloffStart =
      json_.numberInRange(json_.member(m, path, "falloff_start"), childPath(path, "falloff_start"), 0.0f, 1e30f);
    muscle.falloffEnd = json_.floatNumber(json_.member(m, path, "falloff_end"), childPath(path, "falloff_end"));
    if (!(muscle.falloffEnd > 0.0f) || muscle.falloffEnd < muscle.falloffStart)
    {
      json_.expected(childPath(path, "falloff_end"), "a number > 0 and >= falloff_start",
                     json_.member(m, path, "falloff_end"));
    }
    const Json& zone = json_.member(m, path, "zone_degrees");
    muscle.zoneDegrees = json_.floatNumber(zone, childPath(path, "zone_degrees"));
    if (!(muscle.zoneDegrees > 0.0f && muscle.zoneDegrees < 90.0f))
    {
      json_.expected(childPath(path, "zone_degrees"), "an angle in (0, 90) degrees", zone);
    }
    for (const MuscleEase& ease : linearMuscleEases) // absent: Waters' own kink
    {
      if (const Json* softness = json_.optionalMember(m, ease.field))
      {
        muscle.*ease.value = json_.numberInRange(*softness, childPath(path, ease.field), 0.0f, 1.0f);
      }
    }
  }

  float readNumber(const Json& m, const std::string& path, const char* field) const
  {
    return json_.floatNumber(json_.member(m, path, field), childPath(path, field));
  }

  Eigen::Vector3f readVector(const Json& m, const std::string& path, const char* field) const
  {
    return json_.vector3(json_.member(m, path, field), childPath(path, field));
  }

  void readSphincterShape(const Json& m, const std::string& path, SphincterShape& s) const
  {
    s.centre = readVector(m, path, "centre");
    s.axis = readVector(m, path, "axis");
    s.normal = readVector(m, path, "normal");
    s.semiAxisX = readNumber(m, path, "semi_axis_x");
    s.semiAxisY = readNumber(m, path, "semi_axis_y");
    s.depth = readNumber(m, path, "depth");
    static constexpr std::array<std::pair<const char*, SphincterProfile>, 2> profiles{
      {{"linear", SphincterProfile::Linear}, {"cosine", SphincterProfile::Cosine}}};
    s.profile = json_.oneOf(json_.member(m, path, "profile"), childPath(path, "profile"), profiles);
  }

  void readSheetShape(const Json& m, const std::string& path, SheetShape& s) const
  {
    s.origin = readVector(m, path, "origin");
    s.fibre = readVector(m, path, "fibre");
    s.normal = readVector(m, path, "normal");
    s.width = readNumber(m, path, "width");
    s.length = readNumber(m, path, "length");
    s.depth = readNumber(m, path, "depth");
    s.falloffAlong = readNumber(m, path, "falloff_along");
    s.falloffAcross = readNumber(m, path, "falloff_across");
  }

  void readRig(const Json& value, Document& doc)
  {
    json_.object(value, "/rig", {"muscles", "wrinkles", "jaw", "eyelids", "neck_pivot", "neck_fade"});
    Rig& rig = doc.face.rig;
    const Json& muscles = json_.array(json_.member(value, "/rig", "muscles"), "/rig/muscles", limits::maxMuscles);
    for (size_t i = 0; i < muscles.size(); ++i)
    {
      const std::string path = childPath("/rig/muscles", i);
      Muscle muscle = readMuscle(muscles[i], path);
      if (rig.findMuscle(muscle.name) >= 0)
      {
        json_.fail(childPath(path, "name"), "a second muscle named \"" + muscle.name + "\"");
      }
      rig.muscles.push_back(std::move(muscle));
    }
    for (size_t i = 0; i < rig.muscles.size(); ++i)
    {
      const Muscle& m = rig.muscles[i];
      if (!m.mirror.empty() && rig.findMuscle(m.mirror) < 0)
      {
        json_.fail(childPath(childPath("/rig/muscles", i), "mirror"), "no muscle named \"" + m.mirror + "\"");
      }
    }
    if (const Json* wrinkles = json_.optionalMember(value, "wrinkles"))
    {
      readWrinkles(*wrinkles, doc);
    }
    rig.jaw = readTagRotation(json_.member(value, "/rig", "jaw"), "/rig/jaw", doc);
    const Json& eyelids = json_.member(value, "/rig", "eyelids");
    json_.object(eyelids, "/rig/eyelids", {"left", "right", "gaze_follow"});
    if (const Json* follow = json_.optionalMember(eyelids, "gaze_follow"))
    {
      rig.lidsFollowGaze = json_.numberInRange(*follow, "/rig/eyelids/gaze_follow", -1.0f, 1.0f);
    }
    rig.leftEyelid = readTagRotation(json_.member(eyelids, "/rig/eyelids", "left"), "/rig/eyelids/left", doc);
    rig.rightEyelid = readTagRotation(json_.member(eyelids, "/rig/eyelids", "right"), "/rig/eyelids/right", doc);
    rig.neckPivot = json_.vector3(json_.member(value, "/rig", "neck_pivot"), "/rig/neck_pivot");
    if (const Json* fade = json_.optionalMember(value, "neck_fade"))
    {
      json_.object(*fade, "/rig/neck_fade", {"top", "bottom"});
      NeckFade f;
      f.top = json_.floatNumber(json_.member(*fade, "/rig/neck_fade", "top"), "/rig/neck_fade/top");
      f.bottom = json_.floatNumber(json_.member(*fade, "/rig/neck_fade", "bottom"), "/rig/neck_fade/bottom");
      if (!(f.top > f.bottom))
      {
        json_.fail("/rig/neck_fade", "expected top above bottom (the head's turn fades from top down to bottom)");
      }
      rig.neckFade = f;
    }
  }

  void readExpressions(const Json& value, const PrimitiveSet& primitives, LoadedProject& result)
  {
    const Json& list = json_.array(value, "/expressions", limits::maxExpressions);
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string path = childPath("/expressions", i);
      const Json& e = list[i];
      json_.object(e, path, {"name", "description", "tags", "values"});
      Expression expression;
      expression.name = json_.name(json_.member(e, path, "name"), childPath(path, "name"));
      if (result.document.library.find(expression.name) != nullptr)
      {
        json_.fail(childPath(path, "name"), "a second expression named \"" + expression.name + "\"");
      }
      if (const Json* d = json_.optionalMember(e, "description"))
      {
        expression.description = json_.string(*d, childPath(path, "description"), limits::maxStringBytes);
      }
      if (const Json* t = json_.optionalMember(e, "tags"))
      {
        const Json& tags = json_.array(*t, childPath(path, "tags"), 256);
        for (size_t k = 0; k < tags.size(); ++k)
        {
          expression.tags.push_back(json_.name(tags[k], childPath(childPath(path, "tags"), k)));
        }
      }
      expression.values = readValues(json_.member(e, path, "values"), childPath(path, "values"), primitives, result);
      result.document.library.add(std::move(expression));
    }
  }

  // {"primitive name": value, ...}: an expression's values, or the working pose.
  std::map<std::string, float> readValues(const Json& values, const std::string& path, const PrimitiveSet& primitives,
                                          LoadedProject& result)
  {
    if (!values.is_object())
    {
      json_.expected(path, "an object of primitive name -> value", values);
    }
    std::map<std::string, float> read;
    for (const auto& [name, v] : values.items())
    {
      read[name] = json_.floatNumber(v, childPath(path, name));
      if (!primitives.find(name))
      {
        result.warnings.push_back(source_ + ": " + childPath(path, name) +
                                  ": the rig has no primitive of that name; the value is kept");
      }
    }
    return read;
  }

  // "vocabularies": {layer: {unit: {primitive: weight}}}, the project's own weights for units of
  // the built-in layers. Checked against them here (a layer or unit that does not exist, an
  // unsupported unit), so that a bad override never loads; a primitive the rig lacks is kept with
  // a warning, as an expression's value is (a muscle deleted since), and left out of the layer.
  void readVocabularies(const Json& value, const PrimitiveSet& primitives, LoadedProject& result)
  {
    const std::string path = "/vocabularies";
    if (!value.is_object())
    {
      json_.expected(path, "an object of layer name -> units", value);
    }
    VocabularyOverrides& overrides = result.document.vocabularies;
    for (const auto& [layer, units] : value.items())
    {
      const std::string lPath = childPath(path, layer);
      json_.name(Json(layer), lPath);
      if (!units.is_object() || units.empty())
      {
        json_.expected(lPath, "an object of unit name -> {primitive: weight}", units);
      }
      for (const auto& [unit, weights] : units.items())
      {
        const std::string uPath = childPath(lPath, unit);
        json_.name(Json(unit), uPath);
        if (!weights.is_object())
        {
          json_.expected(uPath, "an object of primitive name -> weight", weights);
        }
        NamedWeights& read = overrides.layers[layer][unit];
        for (const auto& [primitive, weight] : weights.items())
        {
          const std::string wPath = childPath(uPath, primitive);
          const float w = json_.numberInRange(weight, wPath, -1000.0f, 1000.0f);
          if (w == 0.0f)
          {
            json_.expected(wPath, "a weight other than 0 (leave the primitive out instead)", weight);
          }
          read[primitive] = w;
          if (!primitives.find(primitive))
          {
            result.warnings.push_back(source_ + ": " + wPath +
                                      ": the rig has no primitive of that name; the weight is kept");
          }
        }
      }
    }
    std::vector<std::string> ignored; // the built-in layers' own misses on a face other than the default
    projectVocabularies(primitives, overrides, &ignored, source_);
  }

  void readClips(const Json& value, const PrimitiveSet& primitives, LoadedProject& result)
  {
    const Json& list = json_.array(value, "/clips", limits::maxClips);
    for (size_t i = 0; i < list.size(); ++i)
    {
      const std::string path = childPath("/clips", i);
      const Json& c = list[i];
      json_.object(c, path, {"name", "fps", "curves"});
      Clip clip;
      clip.name = json_.name(json_.member(c, path, "name"), childPath(path, "name"));
      if (result.document.findClip(clip.name) != nullptr)
      {
        json_.fail(childPath(path, "name"), "a second clip named \"" + clip.name + "\"");
      }
      const Json& fps = json_.member(c, path, "fps");
      clip.fps = json_.number(fps, childPath(path, "fps"));
      if (!(clip.fps > 0.0 && clip.fps <= 1000.0))
      {
        json_.expected(childPath(path, "fps"), "a frame rate in (0, 1000]", fps);
      }
      const std::string cPath = childPath(path, "curves");
      const Json& curves = json_.member(c, path, "curves");
      if (!curves.is_object())
      {
        json_.expected(cPath, "an object of primitive name -> curve", curves);
      }
      for (const auto& [name, curve] : curves.items())
      {
        const std::string curvePath = childPath(cPath, name);
        clip.curves[name] = curveFromJson(json_, curve, curvePath);
        if (!primitives.find(name))
        {
          result.warnings.push_back(source_ + ": " + curvePath +
                                    ": the rig has no primitive of that name; the curve is kept");
        }
      }
      result.document.clips.push_back(std::move(clip));
    }
  }

  JsonReader json_;
  std::string source_;
  std::filesystem::path baseDir_;
};

} // namespace

LoadedProject parseProject(const std::string& text, const std::string& sourceName, const std::filesystem::path& baseDir)
{
  return ProjectReader(sourceName, baseDir).read(parseJsonText(text, sourceName));
}

ExpressionLibrary parseLibrary(const std::string& text, const std::string& sourceName, const PrimitiveSet& primitives,
                               std::vector<std::string>& warnings)
{
  return ProjectReader(sourceName, ".").readLibrary(parseJsonText(text, sourceName), primitives, warnings);
}

} // namespace mien::model
