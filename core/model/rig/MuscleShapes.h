#pragma once
// What a muscle looks like and how it is grabbed, for every kind: the lines that draw it (the
// renderer's glyphs and the editor's highlight), the handles the user drags in the view, and the
// muscle after a handle has been dragged. Geometry only, so it is tested without a window: the
// renderer draws what these return and the workstation applies withHandleMoved().
//
//   linear     head (on the skin) and tail (on the bone)
//   sphincter  centre, and the ends of its two semi-axes (lx along u, ly along v)
//   sheet      the middle of the attachment edge, the far end of the middle fibre, and the
//              rectangle's four corners (the near ones set the width, the far ones the width
//              and the length)

#include "model/rig/Muscle.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

enum class MuscleHandle
{
  Head, // linear
  Tail,
  Centre, // sphincter
  AxisX,
  AxisY,
  Origin, // sheet
  FibreEnd,
  NearCornerMinus, // either side of the middle fibre: at -a and +a (a = n × f, across the fibres)
  NearCornerPlus,
  FarCornerMinus,
  FarCornerPlus,
};

struct MuscleHandlePoint
{
  MuscleHandle role;
  Eigen::Vector3f position;
};

const char* muscleHandleName(MuscleHandle handle); // "head", "axis x", "far corner", …

// The handles of the muscle's kind, in the order above. A sphincter or sheet whose shape
// shapeFault() refuses has its centre or origin only (there is no frame to place the rest).
std::vector<MuscleHandlePoint> muscleHandles(const Muscle& muscle);

// The muscle with `handle` dragged to `position`. Every result is a shape the kernels accept:
// a drag that would make an axis, width or length vanish (or turn an axis along the normal)
// leaves that extent as it was. The sheet's fall-off starts scale with its width and length, so
// they stay inside. A handle the muscle's kind does not have changes nothing.
Muscle withHandleMoved(const Muscle& muscle, MuscleHandle handle, const Eigen::Vector3f& position);

// The lines that draw a muscle, each a polyline (open; a closed one repeats its first point).
struct MuscleOutline
{
  std::vector<std::vector<Eigen::Vector3f>> rims;     // the edge of the region: ellipse, rectangle
  std::vector<std::vector<Eigen::Vector3f>> fibres;   // the pull: sheet fibres, sphincter spokes
  std::vector<std::vector<Eigen::Vector3f>> falloffs; // where the fall-off starts; the depth slab
};

// A sphincter's rim ellipse (`segments` sides), its spokes (short lines inward from the rim, the
// way the skin is pulled) and the ellipses at ± depth; a sheet's rectangle, `fibres` fibre lines
// and its fall-off starts; a linear muscle's line from tail to head. Empty for a refused shape.
MuscleOutline muscleOutline(const Muscle& muscle, int segments = 64, int fibres = 7);

} // namespace mien::model
