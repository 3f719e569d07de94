#pragma once
// The rig: what moves the face. Its muscles of every kind (in order: they act one after another),
// the jaw hinge and the eyelid pivots (rotating their weighted tags), the eyeballs (rotating
// about their centres) and the head (rotating everything about the neck pivot, last).

#include "model/rig/LinearMuscle.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mien::model
{

// A rotation of a tagged region about an axis through a point; positive angles follow the
// right-hand rule about `axis`.
struct TagRotation
{
  Eigen::Vector3f pivot = Eigen::Vector3f::Zero();
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
  std::string tag;

  bool operator==(const TagRotation&) const = default;
};

// The rig's points and axes that are not muscles, in one order for every view that lists or
// edits them (the muscle editor's fields, the scene's handles, the undo step's name).
enum class Pivot
{
  JawHinge,
  JawAxis, // a direction, not a point
  LeftEyelid,
  RightEyelid,
  LeftEyeCentre,
  RightEyeCentre,
  Neck,
};

inline constexpr std::array<Pivot, 7> allPivots{Pivot::JawHinge,    Pivot::JawAxis,       Pivot::LeftEyelid,
                                                Pivot::RightEyelid, Pivot::LeftEyeCentre, Pivot::RightEyeCentre,
                                                Pivot::Neck};

// Lower case, for an undo step's name: "jaw hinge", "left eyelid pivot", ...
const char* pivotName(Pivot pivot);
// The pivot on the other side of the face (itself for the jaw and the neck).
Pivot mirroredPivot(Pivot pivot);
// Whether a pivot is a position (all but the jaw's axis), so that it can be dragged as a point.
constexpr bool isPoint(Pivot pivot)
{
  return pivot != Pivot::JawAxis;
}

// How the head's turn fades down the neck: a vertex at rest at or above `top` (its height, y)
// turns with the head in full, one at or below `bottom` not at all, and between them by a
// smoothstep of its height, so the neck twists and bends and the shoulders stay where they are.
struct NeckFade
{
  float top = 0.0f;
  float bottom = 0.0f;
  bool operator==(const NeckFade&) const = default;
};

// The share of the head's turn a vertex resting at `rest` takes (1 without a fade).
float headTurnWeight(const std::optional<NeckFade>& fade, const Eigen::Vector3f& rest);

// A wrinkle the skin forms as a muscle contracts: the forehead's lines over the frontalis, the
// nasolabial fold beside the zygomaticus, the lines between the brows over the corrugator. Waters'
// muscles slide the skin over the face and never buckle it, so the folds a real face makes are
// drawn in where they form: each listed vertex moves along its rest normal by the muscle's
// contraction (none when it is not contracted) times its depth (mm a unit of contraction;
// negative into the face, a groove, positive out of it, the bulge beside one). They act after
// every muscle, on the skin where the muscles left it (the wrinkle rides with the skin that
// slides), and before the jaw and lids turn.
struct Wrinkle
{
  std::string name;
  std::string muscle;        // the muscle whose contraction drives it, by name
  std::vector<int> vertices; // distinct vertex indices
  std::vector<float> depths; // one per vertex, finite

  bool operator==(const Wrinkle&) const = default;
};

struct Rig
{
  std::vector<Muscle> muscles;
  std::vector<Wrinkle> wrinkles; // in order: their offsets add up on a vertex in this order
  TagRotation jaw{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "jaw"};
  TagRotation leftEyelid{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "left_eyelid"};
  TagRotation rightEyelid{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "right_eyelid"};
  Eigen::Vector3f leftEyeCentre = Eigen::Vector3f::Zero();
  Eigen::Vector3f rightEyeCentre = Eigen::Vector3f::Zero();
  Eigen::Vector3f neckPivot = Eigen::Vector3f::Zero();
  // How far the upper lids follow the gaze's pitch: each lid turns by this fraction of its eye's
  // turn about x on top of its own value (real lids rise as the eyes look up and fall as they look
  // down). 0 (the default, and for a face that does not say): the lids keep still.
  float lidsFollowGaze = 0.0f;
  // None (a face that does not say, Waters' mask, an imported head): the whole mesh turns with
  // the head, rigidly.
  std::optional<NeckFade> neckFade;

  int findMuscle(const std::string& name) const; // -1 when absent
  const Eigen::Vector3f& pivot(Pivot which) const;
  Eigen::Vector3f& pivot(Pivot which);
  bool operator==(const Rig&) const = default;
};

// What is wrong with the rig's wrinkles on a mesh of `vertexCount` vertices, naming the wrinkle: a
// muscle the rig lacks, a depth count other than the vertex count, a vertex the mesh lacks or
// listed twice; none when nothing is. The pose evaluation and the rig transfer refuse such a rig
// (a reader refuses such a file before it is one).
std::optional<std::string> wrinkleFault(const Rig& rig, int vertexCount);

} // namespace mien::model
