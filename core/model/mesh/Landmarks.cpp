#include "model/mesh/Landmarks.h"

#include "model/base/AtomicFile.h"
#include "model/base/JsonReader.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"
#include "model/mesh/SurfaceLocator.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace mien::model
{

namespace
{

using namespace std::string_view_literals;

constexpr std::array<LandmarkDefinition, 37> definitions{{
  {"crown", "the top of the skull (vertex)", "crown", true},
  {"forehead", "the forehead's midline, halfway between the glabella and the hairline", "forehead", false},
  {"glabella", "the smooth point between the brows, above the nose", "glabella", false},
  {"nasion", "the deepest point of the nose's bridge, between the eyes", "nasion", false},
  {"nose_tip", "the most forward point of the nose (pronasale)", "nose_tip", false},
  {"subnasale", "where the nose's columella meets the upper lip", "subnasale", false},
  {"upper_lip_outer",
   "the upper lip's vermilion border on the midline, the centre of the cupid's bow (labrale superius)",
   "upper_lip_outer", false},
  {"upper_lip_inner", "the upper lip's inner edge on the midline, where the lips meet", "upper_lip_inner", false},
  {"lower_lip_inner", "the lower lip's inner edge on the midline, where the lips meet", "lower_lip_inner", false},
  {"lower_lip_outer", "the lower lip's vermilion border on the midline (labrale inferius)", "lower_lip_outer", false},
  {"chin", "the most forward point of the chin (pogonion)", "chin", false},
  {"menton", "the lowest point of the chin", "menton", false},
  {"neck", "the front of the neck at the throat, below the chin", "neck", true},
  {"left_brow_inner", "the inner end of the left brow", "right_brow_inner", false},
  {"right_brow_inner", "the inner end of the right brow", "left_brow_inner", false},
  {"left_brow_middle", "the top of the left brow's arch, above the pupil", "right_brow_middle", false},
  {"right_brow_middle", "the top of the right brow's arch, above the pupil", "left_brow_middle", false},
  {"left_brow_outer", "the outer end of the left brow", "right_brow_outer", false},
  {"right_brow_outer", "the outer end of the right brow", "left_brow_outer", false},
  {"left_eye_inner", "the inner corner of the left eye, where the lids meet (endocanthion)", "right_eye_inner", false},
  {"right_eye_inner", "the inner corner of the right eye, where the lids meet (endocanthion)", "left_eye_inner", false},
  {"left_eye_outer", "the outer corner of the left eye, where the lids meet (exocanthion)", "right_eye_outer", false},
  {"right_eye_outer", "the outer corner of the right eye, where the lids meet (exocanthion)", "left_eye_outer", false},
  {"left_upper_lid", "the middle of the left upper lid's margin, above the pupil", "right_upper_lid", false},
  {"right_upper_lid", "the middle of the right upper lid's margin, above the pupil", "left_upper_lid", false},
  {"left_lower_lid", "the middle of the left lower lid's margin, below the pupil", "right_lower_lid", false},
  {"right_lower_lid", "the middle of the right lower lid's margin, below the pupil", "left_lower_lid", false},
  {"left_ala", "the outermost point of the left wing of the nose (alare)", "right_ala", false},
  {"right_ala", "the outermost point of the right wing of the nose (alare)", "left_ala", false},
  {"left_mouth_corner", "the left corner of the mouth (cheilion)", "right_mouth_corner", false},
  {"right_mouth_corner", "the right corner of the mouth (cheilion)", "left_mouth_corner", false},
  {"left_cheekbone", "the most prominent point of the left cheekbone, below the outer eye corner", "right_cheekbone",
   false},
  {"right_cheekbone", "the most prominent point of the right cheekbone, below the outer eye corner", "left_cheekbone",
   false},
  {"left_jaw_angle", "the angle of the jaw on the left, below the ear (gonion)", "right_jaw_angle", false},
  {"right_jaw_angle", "the angle of the jaw on the right, below the ear (gonion)", "left_jaw_angle", false},
  {"left_ear", "the notch above the left ear's tragus, in front of the ear canal (tragion)", "right_ear", true},
  {"right_ear", "the notch above the right ear's tragus, in front of the ear canal (tragion)", "left_ear", true},
}};

int definitionIndex(std::string_view name)
{
  for (size_t i = 0; i < definitions.size(); ++i)
  {
    if (definitions[i].name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

constexpr const char* formatName = "mien-landmarks";
constexpr int formatVersion = 1;

} // namespace

std::span<const LandmarkDefinition> landmarkDefinitions()
{
  return definitions;
}

const LandmarkDefinition* findLandmarkDefinition(std::string_view name)
{
  const int i = definitionIndex(name);
  return i < 0 ? nullptr : &definitions[static_cast<size_t>(i)];
}

const Landmark* Landmarks::find(std::string_view name) const
{
  for (const Landmark& l : list_)
  {
    if (l.name == name)
    {
      return &l;
    }
  }
  return nullptr;
}

void Landmarks::set(Landmark landmark)
{
  const int rank = definitionIndex(landmark.name);
  if (rank < 0)
  {
    throw std::invalid_argument("no landmark is called \"" + landmark.name + "\"");
  }
  auto at = std::find_if(list_.begin(), list_.end(), [&](const Landmark& l) { return l.name == landmark.name; });
  if (at != list_.end())
  {
    *at = std::move(landmark);
    return;
  }
  at = std::find_if(list_.begin(), list_.end(), [&](const Landmark& l) { return definitionIndex(l.name) > rank; });
  list_.insert(at, std::move(landmark));
}

bool Landmarks::remove(std::string_view name)
{
  const auto at = std::find_if(list_.begin(), list_.end(), [&](const Landmark& l) { return l.name == name; });
  if (at == list_.end())
  {
    return false;
  }
  list_.erase(at);
  return true;
}

Eigen::Vector3f landmarkPosition(const Landmark& landmark, const Eigen::Matrix3Xf& positions)
{
  return landmark.vertex >= 0 ? Eigen::Vector3f(positions.col(landmark.vertex)) : landmark.point;
}

Landmarks readLandmarkObject(const JsonReader& r, const JsonReader::Json& landmarks, const std::string& at,
                             int vertexCount)
{
  const long long maxIndex = vertexCount >= 0 ? vertexCount - 1 : static_cast<long long>(limits::maxVertices) - 1;
  if (!landmarks.is_object())
  {
    r.expected(at, "an object of landmark names", landmarks);
  }
  Landmarks result;
  for (const auto& [name, value] : landmarks.items())
  {
    const std::string path = childPath(at, name);
    if (!findLandmarkDefinition(name))
    {
      r.fail(path, "not a landmark's name (docs/landmarks.md lists them)");
    }
    Landmark l;
    l.name = name;
    if (value.is_number_integer() || value.is_number_unsigned())
    {
      l.vertex = static_cast<int>(r.integer(value, path, 0, maxIndex));
    }
    else if (value.is_array())
    {
      l.point = r.vector3(value, path);
    }
    else
    {
      r.expected(path,
                 vertexCount >= 0 ? "a vertex index in [0, " + std::to_string(vertexCount) + ") or [x, y, z]"
                                  : "a vertex index or [x, y, z]",
                 value);
    }
    result.set(std::move(l));
  }
  return result;
}

JsonReader::Json landmarkObjectJson(const Landmarks& landmarks)
{
  JsonReader::Json list = JsonReader::Json::object();
  for (const Landmark& l : landmarks.list())
  {
    if (l.vertex >= 0)
    {
      list[l.name] = l.vertex;
    }
    else
    {
      list[l.name] = JsonReader::Json::array({jsonFloat(l.point.x()), jsonFloat(l.point.y()), jsonFloat(l.point.z())});
    }
  }
  return list;
}

LandmarkFile readLandmarksJson(const std::string& text, const std::string& sourceName, int vertexCount)
{
  using Json = JsonReader::Json;
  const Json root = parseJsonText(text, sourceName);
  const JsonReader r(sourceName);
  r.object(root, "", {"format", "version", "topology", "landmarks", "openings", "parts"});
  if (r.string(r.member(root, "", "format"), "/format", 64) != formatName)
  {
    r.expected("/format", "\"mien-landmarks\"", root["format"]);
  }
  r.integer(r.member(root, "", "version"), "/version", formatVersion, formatVersion);
  LandmarkFile file;
  const long long maxIndex = vertexCount >= 0 ? vertexCount - 1 : static_cast<long long>(limits::maxVertices) - 1;
  if (const Json* topology = r.optionalMember(root, "topology"))
  {
    r.object(*topology, "/topology", {"name", "vertices", "triangles"});
    LandmarkTopology t;
    t.name = r.name(r.member(*topology, "/topology", "name"), "/topology/name");
    t.vertices = static_cast<int>(
      r.integer(r.member(*topology, "/topology", "vertices"), "/topology/vertices", 1, limits::maxVertices));
    t.triangles = static_cast<int>(
      r.integer(r.member(*topology, "/topology", "triangles"), "/topology/triangles", 1, limits::maxTriangles));
    file.topology = t;
  }
  file.landmarks = readLandmarkObject(r, r.member(root, "", "landmarks"), "/landmarks", vertexCount);
  if (const Json* openings = r.optionalMember(root, "openings"))
  {
    if (!openings->is_object())
    {
      r.expected("/openings", "an object of named vertex loops", *openings);
    }
    for (const auto& [name, loop] : openings->items())
    {
      const std::string path = childPath("/openings", name);
      const Json& list = r.array(loop, path, limits::maxVertices);
      std::vector<int> indices;
      for (size_t i = 0; i < list.size(); ++i)
      {
        indices.push_back(static_cast<int>(r.integer(list[i], childPath(path, i), 0, maxIndex)));
      }
      if (indices.size() < 3)
      {
        r.fail(path, "expected a loop of at least 3 vertices");
      }
      file.openings.emplace_back(name, std::move(indices));
    }
  }
  if (const Json* parts = r.optionalMember(root, "parts"))
  {
    if (!parts->is_object())
    {
      r.expected("/parts", "an object of named vertex ranges", *parts);
    }
    for (const auto& [name, range] : parts->items())
    {
      const std::string path = childPath("/parts", name);
      const Json& pair = r.array(range, path, 2);
      if (pair.size() != 2)
      {
        r.expected(path, "[first, last] vertex indices", range);
      }
      const int first = static_cast<int>(r.integer(pair[0], path + "/0", 0, maxIndex));
      const int last = static_cast<int>(r.integer(pair[1], path + "/1", first, maxIndex));
      file.vertexRanges.emplace_back(name, std::make_pair(first, last));
    }
  }
  return file;
}

LandmarkFile loadLandmarksFile(const std::string& path, int vertexCount)
{
  return readLandmarksJson(readInputFile(path, limits::maxVocabularyBytes), path, vertexCount);
}

std::string landmarksToJson(const Landmarks& landmarks)
{
  nlohmann::ordered_json root;
  root["format"] = formatName;
  root["version"] = formatVersion;
  root["landmarks"] = landmarkObjectJson(landmarks);
  return toJsonText(root);
}

void saveLandmarksFile(const Landmarks& landmarks, const std::string& path)
{
  writeFileAtomically(path, landmarksToJson(landmarks));
}

std::optional<std::string> landmarkFault(const Landmarks& landmarks, const TriangleMesh& mesh, const std::string& who)
{
  for (const LandmarkDefinition& d : definitions)
  {
    if (!d.optional && !landmarks.find(d.name))
    {
      return who + ": landmark " + std::string(d.name) + " is missing (" + std::string(d.description) + ")";
    }
  }
  const Eigen::Matrix3Xf& positions = mesh.restPositions();
  std::vector<Eigen::Vector3f> points;
  for (const Landmark& l : landmarks.list())
  {
    if (l.vertex >= mesh.vertexCount())
    {
      return who + ": landmark " + l.name + " is vertex " + std::to_string(l.vertex) + ", but the mesh has " +
             std::to_string(mesh.vertexCount()) + " vertices";
    }
    if (!l.point.allFinite())
    {
      return who + ": landmark " + l.name + " is not a finite point";
    }
    points.push_back(landmarkPosition(l, positions));
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(3.4e38f), hi = Eigen::Vector3f::Constant(-3.4e38f);
  for (const Eigen::Vector3f& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const float size = points.empty() ? 0.0f : (hi - lo).norm();
  const auto& list = landmarks.list();
  for (size_t i = 0; i < list.size(); ++i)
  {
    for (size_t j = 0; j < i; ++j)
    {
      // Two vertices may share a place (the two lips along a mouth seam, touching at rest); the
      // same vertex twice, or two points at one place, is a mistake.
      const bool sameVertex = list[i].vertex >= 0 && list[i].vertex == list[j].vertex;
      const bool samePoint = list[i].vertex < 0 && list[j].vertex < 0 && (points[i] - points[j]).norm() <= 1e-4f * size;
      if (sameVertex || samePoint)
      {
        return who + ": landmarks " + list[j].name + " and " + list[i].name + " are at the same " +
               (sameVertex ? "vertex (" + std::to_string(list[i].vertex) + ")" : std::string("place"));
      }
    }
  }
  // Degenerate: a warp needs the points to span space.
  if (points.size() >= 2)
  {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : points)
    {
      mean += p;
    }
    mean /= static_cast<float>(points.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3f& p : points)
    {
      const Eigen::Vector3d d = (p - mean).cast<double>();
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d spread = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt(); // ascending
    if (spread.z() <= 0.0 || spread.y() <= 1e-3 * spread.z())
    {
      return who + ": the landmarks (" + list.front().name + " to " + list.back().name +
             ") lie on one line; a warp needs them spread over the face";
    }
    if (spread.x() <= 1e-3 * spread.z())
    {
      return who + ": the landmarks (" + list.front().name + " to " + list.back().name +
             ") lie in one plane; a warp needs them spread in depth too (nose tip, eye corners, jaw angles)";
    }
  }
  // Points off the surface (the vertices are on it by definition).
  bool anyPoint = false;
  for (const Landmark& l : list)
  {
    anyPoint = anyPoint || l.vertex < 0;
  }
  if (anyPoint)
  {
    const SurfaceLocator surface(positions, mesh.triangles());
    for (size_t i = 0; i < list.size(); ++i)
    {
      if (list[i].vertex >= 0)
      {
        continue;
      }
      const SurfacePoint q = surface.closest(points[i]);
      if (q.triangle < 0 || q.distance > 0.1f * size)
      {
        return who + ": landmark " + list[i].name + " is " + std::to_string(q.distance) +
               " from the mesh's surface (more than a tenth of the landmarks' extent, " + std::to_string(size) + ")";
      }
    }
  }
  return std::nullopt;
}

LandmarkPairs pairLandmarks(const Landmarks& from, const Eigen::Matrix3Xf& fromPositions, const Landmarks& to,
                            const Eigen::Matrix3Xf& toPositions)
{
  LandmarkPairs pairs;
  std::vector<Eigen::Vector3f> a, b;
  for (const Landmark& l : from.list())
  {
    if (const Landmark* other = to.find(l.name))
    {
      pairs.names.push_back(l.name);
      a.push_back(landmarkPosition(l, fromPositions));
      b.push_back(landmarkPosition(*other, toPositions));
    }
  }
  pairs.from.resize(3, static_cast<Eigen::Index>(a.size()));
  pairs.to.resize(3, static_cast<Eigen::Index>(b.size()));
  for (size_t i = 0; i < a.size(); ++i)
  {
    pairs.from.col(static_cast<Eigen::Index>(i)) = a[i];
    pairs.to.col(static_cast<Eigen::Index>(i)) = b[i];
  }
  return pairs;
}

} // namespace mien::model
