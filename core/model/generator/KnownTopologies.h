#pragma once
// Meshes Mien recognises by their topology, with landmark files we wrote ourselves (vertex
// indices are facts about a topology, not data copied from it): MediaPipe's canonical face and
// ICT-FaceKit's head (resources/landmarks/, embedded). A mesh is recognised by its vertex and
// triangle counts, then by a check of its landmarks' positions (the pairs mirror each other
// across the face's midline, the nose stands out in front of the eyes), so a different mesh that
// happens to have the same counts is not taken for a known one.

#include "model/mesh/Landmarks.h"

#include <optional>
#include <string>
#include <vector>

namespace mien::model
{

// Every known topology's file, as read from its embedded JSON.
const std::vector<LandmarkFile>& knownTopologies();

// The file of the known topology `mesh` has, if any; `why` (when given) says why a mesh with a
// known topology's counts was not taken for it.
std::optional<LandmarkFile> recogniseTopology(const TriangleMesh& mesh, std::string* why = nullptr);

} // namespace mien::model
