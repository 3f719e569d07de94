#pragma once
// A first guess at an unknown mesh's landmarks, for the Landmarks tool to start from (the user
// checks each and moves those that are wrong; it is no substitute for placing them). The
// reference face (the default head, with its landmarks) is put over the mesh by its nose tip and
// the top of its head, both upright and looking along +z as Mien's frame and most head files
// are, then fitted by rounds of closest points (a similarity each round, Umeyama's, from the
// nearer part of the pairs, so a bust or a missing back of the head does not pull it); each
// reference landmark then goes to the mesh's nearest vertex (an optional one only if it is near).

#include "model/mesh/Landmarks.h"
#include "model/rig/Face.h"

#include <string>
#include <vector>

namespace mien::model
{

struct LandmarkGuess
{
  Landmarks landmarks; // every reference landmark, on a vertex of the mesh
  float fitRms = 0.0f; // the fitted reference skin's distance to the mesh (the pairs kept), in mesh units
  float scale = 1.0f;  // the similarity's: mesh size / reference size
  // Optional reference landmarks left out, each with why: no surface near where it falls (a mask
  // has no ears, crown or neck).
  std::vector<std::string> left;
};

// `target` as imported (its outer parts are the surface guessed on). Throws std::invalid_argument
// when the reference has no landmarks or the target no outer surface.
LandmarkGuess guessLandmarks(const Face& reference, const Face& target);

} // namespace mien::model
