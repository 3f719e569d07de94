#pragma once
// A stand-in face for tests and benchmarks: an ellipsoidal head of any resolution with a
// symmetric layout of linear muscles on its front, weighted jaw and eyelid tags and two
// eyeballs. Deterministic. Not the program's default face (that one is generated in core/).

#include "model/document/Document.h"

namespace mien::testing
{

struct SyntheticFaceOptions
{
  int targetVertices = 2000;
  int musclePairs = 9; // 9 pairs = Waters' 18 muscles
  int eyeSegments = 12;
  // Adds the other kinds among the linear muscles: a sphincter round the mouth (after the first
  // muscle), a sheet on the forehead (after the third) and a mirrored pair of sphincters round
  // the eyes (last), so that a rig interleaves every kind.
  bool mixedKinds = false;
};

model::Face makeSyntheticFace(const SyntheticFaceOptions& options = {});
// The face plus a small library (Smile, Frown, a one-sided sneer) and one clip ("Talk").
model::Document makeSyntheticDocument(const SyntheticFaceOptions& options = {});

// A UV sphere (poles + rings), outward-facing triangles.
model::TriangleMesh makeEllipsoid(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii, int rings, int segments);

} // namespace mien::testing
