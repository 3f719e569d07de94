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
  int triangles = 30000;    // about this many skin triangles (2k for quick tests, 200k+ for benchmarks)
};

Face generateHead(const HeadParameters& parameters = {});

} // namespace mien::model
