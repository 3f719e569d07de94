// Writing project files and expression libraries: projectToText and libraryToText (declared in
// ProjectFile.h). Keys are written in a fixed order and floats exactly (JsonText.h), so that
// save -> load -> save is byte-identical.
#include "model/formats/ProjectFile.h"

#include "model/base/JsonText.h"

#include <optional>

namespace mien::model
{
namespace
{

using Json = nlohmann::ordered_json;

Json vec3(const Eigen::Vector3f& v)
{
  return Json::array({jsonFloat(v.x()), jsonFloat(v.y()), jsonFloat(v.z())});
}

Json meshJson(const TriangleMesh& mesh)
{
  Json vertices = Json::array();
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    vertices.push_back(vec3(mesh.restPositions().col(v)));
  }
  Json triangles = Json::array();
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const auto tri = mesh.triangles().col(t);
    triangles.push_back(Json::array({tri[0], tri[1], tri[2]}));
  }
  return Json{{"vertices", std::move(vertices)}, {"triangles", std::move(triangles)}};
}

Json tagRotationJson(const TagRotation& r)
{
  return Json{{"pivot", vec3(r.pivot)}, {"axis", vec3(r.axis)}, {"tag", r.tag}};
}

// A linear muscle is written without "kind", exactly as before there were kinds, so that older
// projects save unchanged; the other kinds name theirs after the name.
Json muscleJson(const Muscle& m)
{
  Json j{{"name", m.name}};
  if (m.kind != MuscleKind::Linear)
  {
    j["kind"] = muscleKindName(m.kind);
  }
  j["side"] = sideName(m.side);
  j["mirror"] = m.mirror;
  switch (m.kind)
  {
    case MuscleKind::Linear:
      j["head"] = vec3(m.head);
      j["tail"] = vec3(m.tail);
      j["falloff_start"] = jsonFloat(m.falloffStart);
      j["falloff_end"] = jsonFloat(m.falloffEnd);
      j["zone_degrees"] = jsonFloat(m.zoneDegrees);
      for (const MuscleEase& ease : linearMuscleEases)
      {
        if (m.*ease.value != 0.0f) // left out at Waters' own kink: such projects are written as before
        {
          j[ease.field] = jsonFloat(m.*ease.value);
        }
      }
      break;
    case MuscleKind::Sphincter:
      j["centre"] = vec3(m.sphincter.centre);
      j["axis"] = vec3(m.sphincter.axis);
      j["normal"] = vec3(m.sphincter.normal);
      j["semi_axis_x"] = jsonFloat(m.sphincter.semiAxisX);
      j["semi_axis_y"] = jsonFloat(m.sphincter.semiAxisY);
      j["depth"] = jsonFloat(m.sphincter.depth);
      j["profile"] = sphincterProfileName(m.sphincter.profile);
      break;
    case MuscleKind::Sheet:
      j["origin"] = vec3(m.sheet.origin);
      j["fibre"] = vec3(m.sheet.fibre);
      j["normal"] = vec3(m.sheet.normal);
      j["width"] = jsonFloat(m.sheet.width);
      j["length"] = jsonFloat(m.sheet.length);
      j["depth"] = jsonFloat(m.sheet.depth);
      j["falloff_along"] = jsonFloat(m.sheet.falloffAlong);
      j["falloff_across"] = jsonFloat(m.sheet.falloffAcross);
      break;
  }
  j["scale"] = jsonFloat(m.scale);
  return j;
}

Json expressionJson(const Expression& e)
{
  Json values = Json::object();
  for (const auto& [name, value] : e.values)
  {
    values[name] = jsonFloat(value);
  }
  return Json{{"name", e.name}, {"description", e.description}, {"tags", e.tags}, {"values", std::move(values)}};
}

Json clipJson(const Clip& clip)
{
  Json curves = Json::object();
  for (const auto& [name, curve] : clip.curves)
  {
    curves[name] = Json(toJson(curve));
  }
  return Json{{"name", clip.name}, {"fps", clip.fps}, {"curves", std::move(curves)}};
}

// Optional, written only when the face has morph targets, so other projects stay as they were.
Json morphTargetsJson(const std::vector<MorphTarget>& targets)
{
  Json list = Json::array();
  for (const MorphTarget& target : targets)
  {
    Json deltas = Json::array();
    for (Eigen::Index i = 0; i < target.deltas.size(); ++i)
    {
      deltas.push_back(jsonFloat(target.deltas.data()[i]));
    }
    list.push_back(Json{{"name", target.name}, {"deltas", std::move(deltas)}});
  }
  return list;
}

// "mesh": the skin (embedded, or the path of its file) with its colours, uvs, texture and parts.
Json skinJson(const Document& doc, const std::filesystem::path* folder)
{
  Json mesh = doc.meshPath.empty() ? meshJson(doc.face.mesh) : Json{{"path", doc.meshPath}};
  if (doc.face.skinColours.cols() > 0)
  {
    Json colours = Json::array();
    for (Eigen::Index v = 0; v < doc.face.skinColours.cols(); ++v)
    {
      colours.push_back(vec3(doc.face.skinColours.col(v)));
    }
    mesh["colours"] = std::move(colours);
  }
  if (doc.face.uvs.cols() > 0)
  {
    Json uvs = Json::array();
    for (Eigen::Index v = 0; v < doc.face.uvs.cols(); ++v)
    {
      uvs.push_back(Json::array({jsonFloat(doc.face.uvs(0, v)), jsonFloat(doc.face.uvs(1, v))}));
    }
    mesh["uvs"] = std::move(uvs);
  }
  if (!doc.face.baseColourTexture.empty())
  {
    const std::filesystem::path texture =
      folder != nullptr ? pathFromFolder(doc.face.baseColourTexture, *folder) : doc.face.baseColourTexture;
    mesh["texture"] = texture.generic_string();
  }
  if (!doc.face.parts.empty())
  {
    Json parts = Json::array();
    for (const MeshPart& part : doc.face.parts)
    {
      Json item{{"name", part.name}, {"triangles", part.triangles}};
      if (part.colour)
      {
        item["colour"] = vec3(*part.colour);
      }
      if (part.hidden)
      {
        item["hidden"] = true;
      }
      if (!part.muscles)
      {
        item["muscles"] = false;
      }
      parts.push_back(std::move(item));
    }
    mesh["parts"] = std::move(parts);
  }
  return mesh;
}

Json eyesJson(const Document& doc)
{
  const auto eyeJson = [](const TriangleMesh& mesh, const Eigen::Vector3f& centre) {
    Json eye{{"centre", vec3(centre)}};
    if (!mesh.empty())
    {
      eye["mesh"] = meshJson(mesh);
    }
    return eye;
  };
  return Json{{"left", eyeJson(doc.face.leftEye, doc.face.rig.leftEyeCentre)},
              {"right", eyeJson(doc.face.rightEye, doc.face.rig.rightEyeCentre)}};
}

Json tagsJson(const Document& doc)
{
  Json tags = Json::array();
  for (const Tag& tag : doc.face.tags.tags())
  {
    Json weights = Json::array();
    for (float w : tag.weights)
    {
      weights.push_back(jsonFloat(w));
    }
    tags.push_back(Json{{"name", tag.name}, {"vertices", tag.vertices}, {"weights", std::move(weights)}});
  }
  return tags;
}

Json rigJson(const Rig& rig)
{
  Json muscles = Json::array();
  for (const Muscle& m : rig.muscles)
  {
    muscles.push_back(muscleJson(m));
  }
  Json eyelids{{"left", tagRotationJson(rig.leftEyelid)}, {"right", tagRotationJson(rig.rightEyelid)}};
  if (rig.lidsFollowGaze != 0.0f)
  {
    eyelids["gaze_follow"] = rig.lidsFollowGaze;
  }
  Json out{{"muscles", std::move(muscles)},
           {"jaw", tagRotationJson(rig.jaw)},
           {"eyelids", std::move(eyelids)},
           {"neck_pivot", vec3(rig.neckPivot)}};
  if (!rig.wrinkles.empty())
  {
    Json wrinkles = Json::array();
    for (const Wrinkle& w : rig.wrinkles)
    {
      Json depths = Json::array();
      for (float d : w.depths)
      {
        depths.push_back(jsonFloat(d));
      }
      wrinkles.push_back(
        Json{{"name", w.name}, {"muscle", w.muscle}, {"vertices", w.vertices}, {"depths", std::move(depths)}});
    }
    out["wrinkles"] = std::move(wrinkles);
  }
  if (rig.neckFade)
  {
    out["neck_fade"] = Json{{"top", rig.neckFade->top}, {"bottom", rig.neckFade->bottom}};
  }
  return out;
}

// The working pose, defaults left out; empty when the face is at rest.
Json poseJson(const Document& doc)
{
  Json pose = Json::object();
  const PrimitiveSet primitives(doc.face.rig);
  for (const auto& [name, value] : doc.pose.values)
  {
    const std::optional<int> index = primitives.find(name);
    if (!index || value != primitives[*index].defaultValue)
    {
      pose[name] = jsonFloat(value);
    }
  }
  return pose;
}

// The project's own layer weights, layers, units and primitives in name order.
Json vocabulariesJson(const VocabularyOverrides& overrides)
{
  Json layers = Json::object();
  for (const auto& [layer, units] : overrides.layers)
  {
    Json unitsJson = Json::object();
    for (const auto& [unit, weights] : units)
    {
      Json weightsJson = Json::object();
      for (const auto& [primitive, weight] : weights)
      {
        weightsJson[primitive] = jsonFloat(weight);
      }
      unitsJson[unit] = std::move(weightsJson);
    }
    layers[layer] = std::move(unitsJson);
  }
  return layers;
}

std::string toText(const Document& doc, const std::filesystem::path* folder)
{
  Json root;
  root["format"] = "mien";
  root["version"] = projectFormatVersion;
  root["mesh"] = skinJson(doc, folder);
  root["eyes"] = eyesJson(doc);
  root["tags"] = tagsJson(doc);
  root["rig"] = rigJson(doc.face.rig);
  // Absent when the face has none (files from before landmarks save unchanged).
  if (!doc.face.landmarks.empty())
  {
    root["landmarks"] = landmarkObjectJson(doc.face.landmarks);
  }
  Json expressions = Json::array();
  for (const Expression& e : doc.library.expressions())
  {
    expressions.push_back(expressionJson(e));
  }
  root["expressions"] = std::move(expressions);
  Json clips = Json::array();
  for (const Clip& clip : doc.clips)
  {
    clips.push_back(clipJson(clip));
  }
  root["clips"] = std::move(clips);
  if (!doc.face.morphTargets.empty())
  {
    root["morph_targets"] = morphTargetsJson(doc.face.morphTargets);
  }
  // The working pose: absent when the face is at rest (as in files written before the pose was
  // kept, which therefore save unchanged).
  Json pose = poseJson(doc);
  if (!pose.empty())
  {
    root["pose"] = std::move(pose);
  }
  // Absent while the project uses the built-in layers as they are (older files save unchanged).
  if (!doc.vocabularies.empty())
  {
    root["vocabularies"] = vocabulariesJson(doc.vocabularies);
  }
  return toJsonText(root);
}

} // namespace

std::string projectToText(const Document& doc)
{
  return toText(doc, nullptr);
}

std::string projectToText(const Document& doc, const std::filesystem::path& folder)
{
  return toText(doc, &folder);
}

std::string libraryToText(const ExpressionLibrary& library)
{
  Json root;
  root["format"] = "mien-library";
  root["version"] = projectFormatVersion;
  Json expressions = Json::array();
  for (const Expression& e : library.expressions())
  {
    expressions.push_back(expressionJson(e));
  }
  root["expressions"] = std::move(expressions);
  return toJsonText(root);
}

} // namespace mien::model
