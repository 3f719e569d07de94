#pragma once
// A take: what a capture or lip-sync file holds, frame by frame, in the vocabulary it speaks
// (ARKit's shapes, FACS units, visemes) or as the rig's own primitives, before it becomes a clip.
// The clip importers (plugins/clips) read files into takes; takeToClip maps a take through the
// layers onto primitive curves.

#include "model/animation/Clip.h"
#include "model/vocabulary/Vocabulary.h"

#include <string>
#include <vector>

namespace mien::model
{

struct TakeChannel
{
  // The layer `name` is a unit of ("arkit", "facs", "visemes"); empty: `name` is a primitive and
  // the values are changes from its rest value in its own unit (degrees for the head).
  std::string vocabulary;
  std::string name;
  std::vector<float> values; // one per frame
};

struct Take
{
  double fps = 30;           // the take's frame rate: the clip's
  std::vector<double> times; // seconds, increasing; the clip starts at the first
  std::vector<TakeChannel> channels;
};

struct TakeToClipOptions
{
  // Keys are dropped while the curve stays within this fraction of each primitive's usual range
  // of every frame's value (0.005: 0.01 of a linear muscle's 0..2, 0.15 degrees of the jaw's
  // 0..30); 0 keeps a key on every frame.
  double tolerance = 0.005;
};

struct TakeToClipReport
{
  std::size_t samples = 0; // frames × animated primitives
  std::size_t keys = 0;    // after reduction
  std::vector<std::string> warnings;
};

// Frame by frame: the rest pose plus every channel (units through their layer, primitives as
// they are), clamped as the layers clamp; then a linear curve for each primitive that moves, its
// keys reduced to `options.tolerance`. Channels of unsupported units that are ever nonzero, and
// of unknown layers or names, are left out with a warning. Throws std::invalid_argument for a
// take whose channels and times differ in length or whose times do not increase.
Clip takeToClip(const Take& take, const Vocabularies& layers, const PrimitiveSet& primitives, std::string name,
                const TakeToClipOptions& options, TakeToClipReport& report);

// The other way, for exporting a clip as a take: the clip sampled at `fps` (its own when 0) from 0
// to its end, each frame's pose read as the units of `layer` (Vocabulary::solve), and the
// primitives named in `direct` as channels of their own (changes from rest, in their units).
Take clipToTake(const Clip& clip, const Vocabulary& layer, const PrimitiveSet& primitives,
                const std::vector<std::string>& direct, double fps = 0);

// A take's frame rate from its times: the rate of the mean step of those near the median, snapped to the usual rates (23.976,
// 24, 25, 29.97, 30, 48, 50, 59.94, 60, 90, 100, 120): the nearest within 1%; 30 for fewer than two frames.
double frameRateOf(const std::vector<double>& times);

// The fewest keys of a linear curve through (times[i], values[i]) that is within `tolerance` of
// every value (Douglas-Peucker); the first and last are always kept. Indices, increasing.
std::vector<std::size_t> reducedKeys(const std::vector<double>& times, const std::vector<float>& values,
                                     double tolerance);

} // namespace mien::model
