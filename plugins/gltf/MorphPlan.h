#pragma once
// Which morph targets a glTF file gets and how its animations use them. Mien's clips animate
// primitives (one curve per primitive), glTF animates morph weights, and a muscle pose is not a
// linear function of the primitives, so a clip cannot be replayed by blending expressions. The
// exact mapping bakes every sampled frame of a clip as a target of its own ("<clip>@<frame>")
// and keys that target's weight to 1 at the frame's time and 0 at every other frame: playback is
// the evaluated pose at each frame and a linear blend of two neighbouring frames between them.

#include "model/document/Document.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mien::gltf
{

enum class ClipTargets
{
  frames, // every sampled frame a morph target, animated as above
  none,   // no animations
};

// What the first targets are: the library's expressions, or ARKit's blend shapes (each supported
// shape at 1, named as Apple spells it), so the face drops into engines and tools that drive
// ARKit-named targets.
enum class TargetNames
{
  expressions,
  arkit,
};

// Parses the `target_names` option. Throws std::invalid_argument naming the option and the
// allowed values.
TargetNames parseTargetNames(const std::string& text, const std::string& owner);

// Parses the `clip_targets` option. Throws std::invalid_argument naming the option and the
// allowed values.
ClipTargets parseClipTargets(const std::string& text, const std::string& owner);

struct PlannedTarget
{
  std::string name;
  model::PrimitiveValues values; // the pose the target holds, as PoseEvaluator takes it
};

// One clip's animation: its k-th key (at times[k], seconds) shows target firstTarget + k.
struct PlannedClip
{
  std::string name;
  int firstTarget = 0;
  std::vector<float> times;
};

struct MorphPlan
{
  std::vector<PlannedTarget> targets; // the library's expressions (or ARKit's shapes) in order, then clip frames
  std::vector<PlannedClip> clips;
  int expressionCount = 0;
};

// The frames a clip is sampled at: frame f is at time f / fps, as `mien render --frames` numbers
// them, from the frame at or before the clip's first key to the one at or after its last (so the
// whole clip is covered even when a key falls between frames). glTF times cannot be negative,
// so frames before time 0 are left out.
struct FrameRange
{
  long long first = 0;
  long long last = 0;
  long long count() const { return last - first + 1; }
};
FrameRange clipFrames(const model::Clip& clip, double fps);

// `fps` 0: each clip's own frame rate. Throws std::length_error (saying what to change) when there
// would be more than `maxTargets` targets. With TargetNames::arkit the first targets are ARKit's
// shapes the face can make (the project's ARKit layer: model/vocabulary/DefaultVocabularies.h), in
// Apple's order; those it cannot make are left out.
MorphPlan planMorphTargets(const model::Document& doc, bool expressions, ClipTargets clipTargets, double fps,
                           std::size_t maxTargets, TargetNames names = TargetNames::expressions);

} // namespace mien::gltf
