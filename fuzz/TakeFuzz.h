#pragma once
// The take reader targets share this (take.cpp): read the input as a file through the clip
// importer's plugin entry point, refuse only with an error naming the file, and check that what
// is read is a whole take (times increasing, a finite value per channel and frame, within the
// limits) that becomes a clip through the built-in layers, as `mien import-clip` makes it.

#include "FuzzSupport.h"
#include "model/base/Limits.h"
#include "model/base/TemporaryFile.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"
#include "model/vocabulary/Take.h"
#include "plugin/Plugin.h"

#include <cmath>
#include <string>

namespace mien::fuzz
{

inline void checkTake(const model::Take& take, const std::string& what)
{
  if (!(std::isfinite(take.fps) && take.fps > 0) || take.times.empty() ||
      take.times.size() > model::limits::maxTakeFrames)
  {
    propertyFailed("an accepted take has no frames, too many or no frame rate", what);
  }
  for (std::size_t f = 0; f < take.times.size(); ++f)
  {
    if (!std::isfinite(take.times[f]) || (f > 0 && !(take.times[f] > take.times[f - 1])))
    {
      propertyFailed("an accepted take's times are not finite and increasing", what + " frame " + std::to_string(f));
    }
  }
  for (const model::TakeChannel& channel : take.channels)
  {
    if (channel.values.size() != take.times.size())
    {
      propertyFailed("a channel has not one value per frame", what + " " + channel.name);
    }
    for (const float v : channel.values)
    {
      if (!std::isfinite(v))
      {
        propertyFailed("a channel has a value that is not finite", what + " " + channel.name);
      }
    }
  }
}

inline void readTakeAndCheck(const plugin::ClipImporter& importer, const std::uint8_t* data, std::size_t size,
                             const std::string& extension)
{
  // The default face's primitives and layers: what a take is mapped through in the program.
  static const model::PrimitiveSet primitives = model::defaultDocument({.triangles = 2000}).buildPrimitives();
  static const model::Vocabularies layers = model::builtInVocabularies(primitives);
  const model::TemporaryFile input(text(data, size), extension, "mien-fuzz");
  plugin::TakeResult result;
  try
  {
    result = plugin::readTakeWith(importer, input.path());
  }
  catch (const std::exception& e)
  {
    refusalNamesTheFile(e, input.path());
    return;
  }
  const std::string what = input.path().string();
  checkTake(result.take, what);
  model::TakeToClipReport report;
  model::Clip clip;
  try
  {
    clip = model::takeToClip(result.take, layers, primitives, "take", {}, report);
  }
  catch (const std::exception& e)
  {
    propertyFailed("an accepted take does not become a clip", e.what());
  }
  for (const double t : {clip.startTime(), 0.5 * (clip.startTime() + clip.endTime()), clip.endTime()})
  {
    for (const float v : clip.evaluate(t, primitives, primitives.defaults()))
    {
      if (!std::isfinite(v))
      {
        propertyFailed("the clip of an accepted take evaluates to a value that is not finite", what);
      }
    }
  }
  outcome("accepted", std::to_string(result.take.times.size()) + " frames at " + std::to_string(result.take.fps) +
                        " fps, " + std::to_string(result.take.channels.size()) + " channels, " +
                        std::to_string(report.keys) + " keys");
}

} // namespace mien::fuzz
