#pragma once
// The default face: a human head generated from a handful of named parameters (the book's
// chapter 5, parametric human modelling), deterministic, with no data files. A structured grid
// (rows from the crown to the neck, columns around) is shaped by a base profile and smooth
// feature offsets (brow, eye sockets, nose, cheeks, lips, chin); the eye openings are cut and
// their rims wrapped round the eyeballs so the lids can close over them; the mouth is a seam of
// doubled vertices between the lips. Regions the generator knows become the rig: weighted jaw
// and eyelid tags, eye centres, jaw hinge, neck pivot and 38 muscles placed from its landmarks
// (Waters' 18, 16 more linear ones and 4 sphincters; docs/default-face.md). Units are
// millimetres; the face looks along +z, +y up, its left is +x.

#include "model/rig/Face.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mien::model
{

struct HeadParameters
{
  float size = 1.0f;        // overall scale
  float faceWidth = 1.0f;   // cheekbone width
  float jawWidth = 1.0f;    // width at the jaw angles
  float chinLength = 1.0f;  // mouth line to chin
  float noseLength = 1.0f;  // bridge to tip, and how far the tip projects
  float noseWidth = 1.0f;   // nostril wings
  float lipFullness = 1.0f; // lip volume
  float eyeSpacing = 1.0f;  // distance between the eyes
  float eyeSize = 1.0f;     // eyeball and eye opening
  float hairLength = 0.0f;  // 0 the default's short cut, 1 a bob to the jaw (the ears covered)
  // The character, each from -1 to 1 (0: the default head). They move the proportions above
  // together, as faces differ (resolvedHeadParameters), and shape what those cannot: the brow
  // ridge, the cheeks' fat, the jowls, the neck.
  float age = 0.0f;         // -1 about twenty, 0 about forty, 1 about seventy-five
  float build = 0.0f;       // -1 lean, 1 heavy
  float masculinity = 0.0f; // -1 feminine-typical, 1 masculine-typical proportions
  int triangles = 30000;    // about this many skin triangles (2k for quick tests, 200k+ for benchmarks)
};

Face generateHead(const HeadParameters& parameters = {});

// The named parameters a user sets (`mien --head NAME=VALUE`, File > New head...): one row each,
// with the range the generator is tested at (every extreme gives a valid head: no
// self-intersection at rest or in any library expression).
struct HeadParameterInfo
{
  std::string_view name;
  float HeadParameters::*field;
  float low, high;
  std::string_view description;
};
std::span<const HeadParameterInfo> headParameterTable();
inline constexpr int minHeadTriangles = 2000;
inline constexpr int maxHeadTriangles = 2000000;

// "NAME=VALUE" items (each may hold several, separated by commas) applied over `base`; also
// "triangles=N". Throws std::invalid_argument naming the item and what was expected: an unknown
// name (the names are listed), a value that is not a number or is outside its range.
HeadParameters parseHeadParameters(const std::vector<std::string>& assignments, HeadParameters base = {});
// The parameters as the generator uses them: the character folded into the proportions (an
// older face has a longer, wider nose and thinner lips; a heavier one a wider face and jaw; a
// masculine-typical one a longer chin, a wider jaw and nose, thinner lips). The character stays
// for the shaping only it does.
HeadParameters resolvedHeadParameters(const HeadParameters& parameters);
// "age=0.5, build=-1" of the parameters that differ from the default head's (empty if none).
std::string describeHeadParameters(const HeadParameters& parameters);

} // namespace mien::model
