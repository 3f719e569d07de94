#pragma once
// Expression primitives: the control parameters, each moving one thing. One per muscle (its
// contraction), then the jaw, the two eyelids, each eye about x and y, and the head about x and
// y. With Waters' 18 muscles that is the book's 27.

#include "Rig.h"

#include <optional>
#include <string>
#include <vector>

namespace mien
{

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
  std::string mirror; // the primitive on the other side (itself for a centred one)
  float mirrorSign = 1; // the value the mirror gets is mirrorSign * value (yaw flips)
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
}

// Values of all primitives of a PrimitiveSet, by index.
using PrimitiveValues = std::vector<float>;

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

  // Index of the first non-muscle primitive (the jaw).
  int firstNonMuscle() const { return muscleCount_; }

  static bool isReservedName(const std::string& name);

private:
  std::vector<PrimitiveInfo> infos_;
  int muscleCount_ = 0;
};

} // namespace mien
