#pragma once
// The edits the curve editor makes, as pure functions from one clip to the next. Keeping them out
// of the widgets means every edit is computed from an unchanged input clip (a drag always starts
// again from the clip it began on, so rounding never accumulates) and can be tested without Qt.

#include "model/animation/Clip.h"

#include <compare>
#include <cstddef>
#include <string>
#include <vector>

namespace mien::gui
{

// One key of a clip: its curve (by primitive name) and its index in that curve.
struct KeyRef
{
  std::string primitive;
  std::size_t index = 0;

  auto operator<=>(const KeyRef&) const = default;
};

// A copied key; its time is relative to the earliest copied key.
struct CopiedKey
{
  std::string primitive;
  model::Key key;
};

enum class TangentSide
{
  In,
  Out
};

// The key `ref` points to, or nullptr when the clip has no such key.
const model::Key* findKey(const model::Clip& clip, const KeyRef& ref);

// Times are rounded to the nearest frame when fps > 0.
double snapToFrame(double time, double fps);

// Moves `keys` by (dt, dv), snapping each moved key's time to frames when snapFps > 0. A moved
// key landing on another key's time replaces it (as Curve::insertKey does). The moved keys' new
// references go to `moved` (sorted; fewer when two moved keys met).
model::Clip moveKeys(const model::Clip& clip, const std::vector<KeyRef>& keys, double dt, double dv, double snapFps,
                     std::vector<KeyRef>* moved = nullptr);

model::Clip removeKeys(const model::Clip& clip, const std::vector<KeyRef>& keys);

model::Clip setInterpolation(const model::Clip& clip, const std::vector<KeyRef>& keys, model::Interpolation mode);

// Keeps the current slopes, so switching an Auto key to Free leaves the curve as it was.
model::Clip setHandleType(const model::Clip& clip, const std::vector<KeyRef>& keys, model::HandleType type);

// Sets one slope of a key. An Aligned key keeps both slopes equal; any other handle type becomes
// Free, because the user has taken the handle out of the automatic rule.
model::Clip setTangent(const model::Clip& clip, const KeyRef& key, TangentSide side, double slope);

// A key on each named curve at `time` with the curve's current value there (so the curve's shape
// is kept); curves that do not exist yet are created. New references go to `inserted`.
model::Clip insertKeys(const model::Clip& clip, const std::vector<std::string>& primitives, double time,
                       std::vector<KeyRef>* inserted = nullptr);

// The keys with times relative to the earliest one.
std::vector<CopiedKey> copyKeys(const model::Clip& clip, const std::vector<KeyRef>& keys);

// Pastes copied keys with the earliest at `time`, onto the curves they came from.
model::Clip pasteKeys(const model::Clip& clip, const std::vector<CopiedKey>& keys, double time,
                      std::vector<KeyRef>* pasted = nullptr);

model::Clip setExtrapolation(const model::Clip& clip, const std::vector<std::string>& primitives,
                             model::Extrapolation pre, model::Extrapolation post);

} // namespace mien::gui
