#pragma once
// Expression primitives: the control parameters, each moving one thing. One per muscle (its
// contraction), then the jaw, the two eyelids, each eye about x and y, and the head about x and
// y. With Waters' 18 muscles that is the book's 27.
//
// The order is defined here once: PrimitiveLayout says where each primitive's value sits in a
// PrimitiveValues, and every reader of values (the pose evaluation, the renderer's glyphs, the
// files) asks it rather than counting.

#include "model/rig/Rig.h"

#include <optional>
#include <string>
#include <vector>

namespace mien::model
{

// The fixed kinds (all but Muscle) follow the muscles in this enum's order.
enum class PrimitiveKind
{
  Muscle,
  Jaw,
  LeftEyelid,
  RightEyelid,
  LeftEyeX,
  LeftEyeY,
  RightEyeX,
  RightEyeY,
  HeadX,
  HeadY,
};

struct PrimitiveInfo
{
  std::string name; // stable: expressions and clips refer to primitives by it
  PrimitiveKind kind = PrimitiveKind::Muscle;
  int muscle = -1;    // index into Rig::muscles for PrimitiveKind::Muscle
  std::string unit;   // "contraction" or "degrees"
  std::string group;  // brow, eyes, cheeks, mouth, jaw, eyelids, gaze, head
  float usualMin = 0; // the usual range, for sliders: values outside it are kept, never clamped
  float usualMax = 1;
  float defaultValue = 0;
  std::string mirror;   // the primitive on the other side (itself for a centred one)
  float mirrorSign = 1; // the value the mirror gets is mirrorSign * value (yaw flips)

  bool operator==(const PrimitiveInfo&) const = default;
};

// Names of the non-muscle primitives.
namespace primnames
{
inline constexpr const char* jaw = "jaw";
inline constexpr const char* leftEyelid = "left_eyelid";
inline constexpr const char* rightEyelid = "right_eyelid";
inline constexpr const char* leftEyeX = "left_eye_x";
inline constexpr const char* leftEyeY = "left_eye_y";
inline constexpr const char* rightEyeX = "right_eye_x";
inline constexpr const char* rightEyeY = "right_eye_y";
inline constexpr const char* headX = "head_x";
inline constexpr const char* headY = "head_y";
} // namespace primnames

// Values of all primitives of a PrimitiveSet, by index.
using PrimitiveValues = std::vector<float>;

// Where each primitive's value sits: the muscles' contractions in the rig's order, then one
// value for each fixed kind. Cheap (two integers): the pose evaluation asks it on every pose.
class PrimitiveLayout
{
public:
  static constexpr int fixedCount = static_cast<int>(PrimitiveKind::HeadY);

  PrimitiveLayout() = default;
  explicit PrimitiveLayout(const Rig& rig)
    : muscles_(static_cast<int>(rig.muscles.size()))
  {
  }

  int size() const { return muscles_ + fixedCount; }
  int muscleCount() const { return muscles_; }
  // The value of muscle `muscle` (an index into Rig::muscles).
  int ofMuscle(int muscle) const { return muscle; }
  // The value of a fixed kind (not PrimitiveKind::Muscle).
  int of(PrimitiveKind kind) const { return muscles_ + static_cast<int>(kind) - 1; }

private:
  int muscles_ = 0;
};

class PrimitiveSet
{
public:
  PrimitiveSet() = default;
  explicit PrimitiveSet(const Rig& rig);

  int size() const { return static_cast<int>(infos_.size()); }
  const PrimitiveInfo& operator[](int i) const { return infos_[static_cast<size_t>(i)]; }
  const std::vector<PrimitiveInfo>& all() const { return infos_; }
  std::optional<int> find(const std::string& name) const;
  PrimitiveValues defaults() const;

  const PrimitiveLayout& layout() const { return layout_; }
  // The primitive of a fixed kind (not PrimitiveKind::Muscle).
  int indexOf(PrimitiveKind kind) const { return layout_.of(kind); }

  static bool isReservedName(const std::string& name);

  // The same primitives in the same order (what a view that lists them depends on).
  bool operator==(const PrimitiveSet& other) const { return infos_ == other.infos_; }

private:
  std::vector<PrimitiveInfo> infos_;
  PrimitiveLayout layout_;
};

} // namespace mien::model
