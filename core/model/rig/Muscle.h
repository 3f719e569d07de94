#pragma once
// A muscle of the rig, of one of Waters' three kinds (Waters 1987; Parke & Waters, "Computer
// Facial Animation"): linear (a vector pulling a cone of skin towards a bony attachment),
// sphincter (an ellipse squeezing the skin towards its centre: orbicularis oris and oculi) and
// sheet (parallel fibres over a rectangle pulling towards one edge: frontalis). Whatever its kind
// a muscle is one primitive (its contraction) and acts in the rig's order, on the positions the
// muscle before it left. The formulas and their symbols are in docs/muscles.md; the kernels that
// evaluate them are in LinearMuscle.h, SphincterMuscle.h and SheetMuscle.h.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace mien::model
{

enum class Side
{
  Centre,
  Left,
  Right,
};

enum class MuscleKind
{
  Linear,
  Sphincter,
  Sheet,
};

// How a sphincter's pull fades from its centre (r = 0) to its rim (r = 1, r the elliptical radius).
enum class SphincterProfile
{
  Linear, // 1 - r: Parke & Waters' fall-off as a secondary source restates it
  Cosine, // cos(π/2 · r): flat at the centre, like Waters' radial fall-off
};

// An ellipse in a plane through `centre`: semi-axis lx along `axis`, ly along normal × axis. The
// axis need not be perpendicular to the normal: its part in the plane is used (docs/muscles.md).
struct SphincterShape
{
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();   // direction of lx, in the ellipse's plane
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ(); // the plane's normal (its sign does not matter)
  float semiAxisX = 1.0f;                            // lx > 0
  float semiAxisY = 1.0f;                            // ly > 0
  float depth = 1.0f; // the pull fades to nothing this far from the plane, on either side
  SphincterProfile profile = SphincterProfile::Linear;

  bool operator==(const SphincterShape&) const = default;
};

// A rectangle of parallel fibres: its attachment edge is centred on `origin`, across the fibres;
// the fibres run from it along `fibre` for `length`. Contraction pulls the skin along the fibres
// towards the attachment edge.
struct SheetShape
{
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // the middle of the attachment edge
  Eigen::Vector3f fibre = Eigen::Vector3f::UnitY();  // from the attachment edge into the sheet
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ(); // the sheet's plane (its sign does not matter)
  float width = 1.0f;                                // across the fibres, > 0, centred on the origin
  float length = 1.0f;                               // along the fibres, > 0
  float depth = 1.0f;                                // as the sphincter's
  float falloffAlong = 0.0f;  // full pull up to this far along the fibres, fading to none at length
  float falloffAcross = 0.0f; // full pull this near the middle fibre, fading to none at width / 2

  bool operator==(const SheetShape&) const = default;
};

struct Muscle
{
  std::string name;
  // The linear kind's geometry, Waters' vector muscle (the other kinds leave it at its defaults).
  Eigen::Vector3f head = Eigen::Vector3f::Zero(); // insertion in the skin
  Eigen::Vector3f tail = Eigen::Vector3f::Zero(); // bony attachment
  float falloffStart = 0.0f;                      // distance from the tail
  float falloffEnd = 1.0f;
  float zoneDegrees = 45.0f; // half-angle of the cone of influence, in (0, 90)
  // Every kind's.
  float scale = 1.0f; // multiplies the contraction; Waters' data has none (1)
  Side side = Side::Centre;
  std::string mirror; // name of the partner muscle on the other side, empty for none
  MuscleKind kind = MuscleKind::Linear;
  SphincterShape sphincter; // read only when kind is Sphincter
  SheetShape sheet;         // read only when kind is Sheet
  // The linear kind's (last, so that the positional initialisers written before it still hold):
  // the fraction of the cone's angular fall-off, from its edge inwards, over which the pull eases
  // in smoothly (a cubic meeting Waters' line with its slope) instead of starting with a kink at
  // the edge, which can draw a crease in the skin along it. In [0, 1]; 0 is Waters' own.
  float edgeSoftness = 0.0f;
  // The linear kind's: the radial fall-off ends with zero slope. Waters' cosine reaches 0 at the
  // fall-off end with its steepest slope, a kink in what the muscle moves; on a mesh whose
  // surfaces touch there (a target's lips meeting at the mouth's corner), triangles across the
  // kink move apart from their neighbours by more than the gap, and pass through them. Where
  // the radial term r falls below this value it eases to 0 (the soft edge's cubic, in r). In
  // [0, 1]; 0 is Waters' own.
  float endSoftness = 0.0f;
  // The linear kind's: the fraction of the muscle's length, from its tail, over which the pull
  // eases in from nothing (smoothstep of d / (this × length)). Waters' pull is full up to the tail:
  // the skin over a muscle's bony origin is drawn into it, a wedge squeezed by the muscle's whole
  // contraction beside skin the cone leaves alone, and the zygomatic major drew a crease across the
  // cheek towards the ear. In [0, 1]; 0 is Waters' own.
  float tailSoftness = 0.0f;

  bool operator==(const Muscle&) const = default;
};

// The linear kind's eases of Waters' kinks, by the names the project file gives them: each in
// [0, 1], 0 (and absent from a file) Waters' own. The reader and the writer go through these.
struct MuscleEase
{
  const char* field;
  float Muscle::*value;
};
inline constexpr std::array<MuscleEase, 3> linearMuscleEases{{{"edge_softness", &Muscle::edgeSoftness},
                                                              {"end_softness", &Muscle::endSoftness},
                                                              {"tail_softness", &Muscle::tailSoftness}}};

// What is wrong with a muscle's shape: the field (as the project file names it, so a reader can
// point at it) and what it should have been.
struct MuscleFault
{
  std::string field;
  std::string expected;
};

// A sphincter or sheet whose shape the formulas cannot use (a semi-axis, width, length or depth
// not > 0, a zero direction, an axis along the normal, a fall-off start outside the shape), or
// none. A kernel built from such a muscle moves nothing; readers refuse it with this fault. The
// linear kind's rules stay with its reader (ProjectReader's readMuscle), as they always were.
std::optional<MuscleFault> shapeFault(const Muscle& muscle);

// An orthonormal frame (u in the plane, v = n × u, n the unit normal) from an axis and a normal,
// or none when either is zero or the axis lies along the normal. Worked in double, so vectors of
// any float size give a unit frame; the kernels and shapeFault share it, so they agree.
struct MuscleFrame
{
  Eigen::Vector3f u;
  Eigen::Vector3f v;
  Eigen::Vector3f n;
};
std::optional<MuscleFrame> muscleFrame(const Eigen::Vector3f& axis, const Eigen::Vector3f& normal);

// The muscle reflected across the x = 0 plane: the points and directions of its kind's shape (the
// other kinds' stay at what they were; name, side and mirror are left as they are; RigEdits'
// mirroredMuscle names the partner).
Muscle reflectedAcrossX(const Muscle& muscle);

const char* sideName(Side side);
const char* muscleKindName(MuscleKind kind);                // "linear", "sphincter", "sheet": the project file's
const char* sphincterProfileName(SphincterProfile profile); // "linear", "cosine"

} // namespace mien::model
