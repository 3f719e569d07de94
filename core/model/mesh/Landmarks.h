#pragma once
// Named landmarks of a head: the points by which one face is warped onto another (a rig
// transferred to a user's mesh, the default head conformed to a person) and by which a sparse
// target is given. The set is defined once, here: 37 names (13 on the midline, 12 pairs), each
// with what it marks; left and right are the subject's own (in Mien's frame the face looks along
// +z with its left at +x). docs/landmarks.md has the table and the known topologies' files.
//
// A landmark sits on a vertex of a mesh (it follows the mesh when the mesh is warped) or at a
// point (from a tracker, or placed on the surface between vertices).

#include "model/base/JsonReader.h"
#include "model/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mien::model
{

struct LandmarkDefinition
{
  std::string_view name;        // "left_eye_outer"
  std::string_view description; // what it marks, for the Landmarks tool and the error messages
  std::string_view mirror;      // the landmark on the other side; its own name on the midline
  bool optional;                // a face-only mesh has no crown, neck or ears
};

// All of them, midline first, then the pairs left before right.
std::span<const LandmarkDefinition> landmarkDefinitions();
const LandmarkDefinition* findLandmarkDefinition(std::string_view name);

struct Landmark
{
  std::string name;
  int vertex = -1;                                 // a vertex of the mesh, or -1 for a point
  Eigen::Vector3f point = Eigen::Vector3f::Zero(); // read only when vertex is -1

  bool operator==(const Landmark&) const = default;
};

// The landmarks placed on one mesh, in the definitions' order, each name at most once.
class Landmarks
{
public:
  const std::vector<Landmark>& list() const { return list_; }
  bool empty() const { return list_.empty(); }
  int size() const { return static_cast<int>(list_.size()); }
  const Landmark* find(std::string_view name) const;
  // Adds or replaces the landmark of that name (which must be a defined one: std::invalid_argument).
  void set(Landmark landmark);
  bool remove(std::string_view name);

  bool operator==(const Landmarks&) const = default;

private:
  std::vector<Landmark> list_;
};

// Where a landmark is on `positions` (a mesh's rest or posed positions).
Eigen::Vector3f landmarkPosition(const Landmark& landmark, const Eigen::Matrix3Xf& positions);

// The topology a landmarks file was written for, when it names one: a known mesh is recognised
// by its counts before its landmarks are checked.
struct LandmarkTopology
{
  std::string name;
  int vertices = 0;
  int triangles = 0;
};

// Closed loops of vertices along which a known mesh's mouth and eyes open (or could be cut
// open), and the vertex ranges of its parts (eyeballs, teeth), as the known topologies' files give
// them; empty for a file a user writes.
struct LandmarkFile
{
  Landmarks landmarks;
  std::optional<LandmarkTopology> topology;
  std::vector<std::pair<std::string, std::vector<int>>> openings;        // "mouth", "left_eye", ...
  std::vector<std::pair<std::string, std::pair<int, int>>> vertexRanges; // "left_eyeball": [first, last]
};

// Reads a landmarks file (JSON: {"format": "mien-landmarks", "version": 1, "landmarks": {name:
// vertex index | [x, y, z]}}; optional "topology", "openings", "parts"). Every name must be a
// defined landmark, a vertex index below `vertexCount` when that is given (>= 0), a point
// finite; a FileFormatError names the file, the JSON pointer and what was expected.
LandmarkFile readLandmarksJson(const std::string& text, const std::string& sourceName, int vertexCount = -1);
// The "landmarks" object alone, as the file and the project file hold it ({name: vertex | [x, y, z]}).
Landmarks readLandmarkObject(const JsonReader& reader, const JsonReader::Json& value, const std::string& path,
                             int vertexCount);
JsonReader::Json landmarkObjectJson(const Landmarks& landmarks);
LandmarkFile loadLandmarksFile(const std::string& path, int vertexCount = -1);
// The file `readLandmarksJson` reads, exactly (indices as integers, points in shortest float text).
std::string landmarksToJson(const Landmarks& landmarks);
void saveLandmarksFile(const Landmarks& landmarks, const std::string& path); // atomic

// What makes a set of landmarks unusable for a warp onto `mesh`, naming the landmark: a required
// one missing, two on one vertex or two points at one place (two vertices may share a place, as the
// lips do along a mouth seam), one off the mesh (farther from its surface than a tenth of
// the landmarks' own size), or all of them on one line or in one plane. Empty when usable.
// `who` starts the message ("target.obj's landmarks").
std::optional<std::string> landmarkFault(const Landmarks& landmarks, const TriangleMesh& mesh, const std::string& who);

// The landmarks' positions on `positions` in the definitions' order, for the names both sets have.
struct LandmarkPairs
{
  std::vector<std::string> names;
  Eigen::Matrix3Xf from;
  Eigen::Matrix3Xf to;
};
LandmarkPairs pairLandmarks(const Landmarks& from, const Eigen::Matrix3Xf& fromPositions, const Landmarks& to,
                            const Eigen::Matrix3Xf& toPositions);

} // namespace mien::model
