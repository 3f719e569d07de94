#include "model/vocabulary/Take.h"

#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace mien::model
{

double frameRateOf(const std::vector<double>& times)
{
  if (times.size() < 2)
  {
    return 30.0;
  }
  std::vector<double> steps;
  steps.reserve(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i)
  {
    steps.push_back(times[i] - times[i - 1]);
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double median = steps[steps.size() / 2];
  if (!(median > 0))
  {
    return 30.0;
  }
  // The mean of the steps near the median: times written to the millisecond (OpenFace's 0.033,
  // 0.067, ...) average out to the true step, and a dropped frame's long step is left out.
  double sum = 0;
  std::size_t count = 0;
  for (const double s : steps)
  {
    if (std::fabs(s - median) <= 0.25 * median)
    {
      sum += s;
      ++count;
    }
  }
  const double step = sum / static_cast<double>(count);
  const double rate = 1.0 / step;
  // The nearest usual rate within 1%: 29.99 is 30, 29.96 is 29.97.
  double nearest = 0;
  for (const double usual : {23.976, 24.0, 25.0, 29.97, 30.0, 48.0, 50.0, 59.94, 60.0, 90.0, 100.0, 120.0})
  {
    if (std::fabs(rate - usual) <= 0.01 * usual &&
        (nearest == 0 || std::fabs(rate - usual) < std::fabs(rate - nearest)))
    {
      nearest = usual;
    }
  }
  if (nearest > 0)
  {
    return nearest;
  }
  return std::clamp(std::round(rate * 1000.0) / 1000.0, 0.001, 1000.0);
}

std::vector<std::size_t> reducedKeys(const std::vector<double>& times, const std::vector<float>& values,
                                     double tolerance)
{
  const std::size_t n = values.size();
  if (n <= 2 || tolerance <= 0)
  {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      all[i] = i;
    }
    return all;
  }
  std::vector<char> keep(n, 0);
  keep.front() = keep.back() = 1;
  // An explicit stack: a take of a million frames would recurse too deep.
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, n - 1}};
  while (!spans.empty())
  {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double worst = tolerance;
    std::size_t worstAt = 0;
    const double span = times[b] - times[a];
    for (std::size_t i = a + 1; i < b; ++i)
    {
      const double f = span > 0 ? (times[i] - times[a]) / span : 0.0;
      const double line = values[a] + f * (static_cast<double>(values[b]) - values[a]);
      const double error = std::fabs(values[i] - line);
      if (error > worst)
      {
        worst = error;
        worstAt = i;
      }
    }
    if (worstAt != 0)
    {
      keep[worstAt] = 1;
      spans.emplace_back(a, worstAt);
      spans.emplace_back(worstAt, b);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (keep[i] != 0)
    {
      kept.push_back(i);
    }
  }
  return kept;
}

Take clipToTake(const Clip& clip, const Vocabulary& layer, const PrimitiveSet& primitives,
                const std::vector<std::string>& direct, double fps)
{
  Take take;
  take.fps = fps > 0 ? fps : clip.fps;
  const double end = clip.endTime();
  const auto frames = static_cast<std::size_t>(std::floor(end * take.fps + 1e-6)) + 1;
  if (frames > limits::maxTakeFrames)
  {
    throw std::invalid_argument("clip \"" + clip.name + "\" is " + std::to_string(frames) + " frames at " +
                                std::to_string(take.fps) + " fps, more than a take holds");
  }
  for (int u = 0; u < layer.size(); ++u)
  {
    take.channels.push_back({layer.name(), layer[u].name, std::vector<float>(frames, 0.0f)});
  }
  std::vector<std::pair<std::size_t, int>> directIndex; // channel, primitive
  for (const std::string& name : direct)
  {
    if (const auto index = primitives.find(name))
    {
      directIndex.emplace_back(take.channels.size(), *index);
      take.channels.push_back({"", name, std::vector<float>(frames, 0.0f)});
    }
  }
  const PrimitiveValues rest = primitives.defaults();
  for (std::size_t f = 0; f < frames; ++f)
  {
    const double t = static_cast<double>(f) / take.fps;
    take.times.push_back(t);
    const PrimitiveValues pose = clip.evaluate(t, primitives, rest);
    const std::vector<float> units = layer.solve(pose);
    for (std::size_t u = 0; u < units.size(); ++u)
    {
      take.channels[u].values[f] = units[u];
    }
    for (const auto& [channel, primitive] : directIndex)
    {
      take.channels[channel].values[f] =
        pose[static_cast<std::size_t>(primitive)] - rest[static_cast<std::size_t>(primitive)];
    }
  }
  return take;
}

Clip takeToClip(const Take& take, const Vocabularies& layers, const PrimitiveSet& primitives, std::string name,
                const TakeToClipOptions& options, TakeToClipReport& report)
{
  const std::size_t frames = take.times.size();
  for (std::size_t f = 1; f < frames; ++f)
  {
    if (!(take.times[f] > take.times[f - 1]))
    {
      throw std::invalid_argument("take times must increase (frame " + std::to_string(f) + ")");
    }
  }
  // Each layer's channels as unit indices, each primitive channel as a primitive index.
  struct LayerChannels
  {
    const Vocabulary* layer;
    std::vector<std::pair<int, const std::vector<float>*>> units;
  };
  std::vector<LayerChannels> byLayer;
  std::vector<std::pair<int, const std::vector<float>*>> direct;
  for (const TakeChannel& channel : take.channels)
  {
    if (channel.values.size() != frames)
    {
      throw std::invalid_argument("take channel \"" + channel.name + "\" has " + std::to_string(channel.values.size()) +
                                  " values for " + std::to_string(frames) + " frames");
    }
    const bool used = std::any_of(channel.values.begin(), channel.values.end(), [](float v) { return v != 0.0f; });
    if (channel.vocabulary.empty())
    {
      if (const auto index = primitives.find(channel.name))
      {
        direct.emplace_back(*index, &channel.values);
      }
      else if (used)
      {
        report.warnings.push_back(channel.name + ": the face has no such primitive; left out");
      }
      continue;
    }
    const Vocabulary* layer = layers.find(channel.vocabulary);
    const auto unit = layer != nullptr ? layer->find(channel.name) : std::nullopt;
    if (!unit)
    {
      if (used)
      {
        report.warnings.push_back(channel.vocabulary + " " + channel.name + ": not in the layer; left out");
      }
      continue;
    }
    if (!(*layer)[*unit].supported())
    {
      if (used)
      {
        const auto nonzero =
          std::count_if(channel.values.begin(), channel.values.end(), [](float v) { return v != 0; });
        report.warnings.push_back(channel.name + " is unsupported (" + (*layer)[*unit].unsupported +
                                  "): " + countOf(static_cast<std::size_t>(nonzero), "frame") +
                                  " where it is nonzero left out");
      }
      continue;
    }
    auto it = std::find_if(byLayer.begin(), byLayer.end(), [&](const LayerChannels& l) { return l.layer == layer; });
    if (it == byLayer.end())
    {
      byLayer.push_back({layer, {}});
      it = byLayer.end() - 1;
    }
    it->units.emplace_back(*unit, &channel.values);
  }

  // Every frame's pose, primitive by primitive.
  const std::size_t n = static_cast<std::size_t>(primitives.size());
  const PrimitiveValues rest = primitives.defaults();
  std::vector<std::vector<float>> tracks(n, std::vector<float>(frames));
  std::vector<float> unitValues;
  for (std::size_t f = 0; f < frames; ++f)
  {
    PrimitiveValues pose = rest;
    for (const LayerChannels& l : byLayer)
    {
      unitValues.assign(static_cast<std::size_t>(l.layer->size()), 0.0f);
      for (const auto& [unit, values] : l.units)
      {
        unitValues[static_cast<std::size_t>(unit)] += (*values)[f];
      }
      // Each layer adds its change to what the others made; its clamp keeps the sum in range.
      pose = l.layer->evaluate(unitValues, std::move(pose));
    }
    for (const auto& [primitive, values] : direct)
    {
      pose[static_cast<std::size_t>(primitive)] += (*values)[f];
    }
    for (std::size_t p = 0; p < n; ++p)
    {
      tracks[p][f] = pose[p];
    }
  }

  Clip clip;
  clip.name = std::move(name);
  clip.fps = take.fps;
  std::vector<double> times(take.times);
  const double start = frames > 0 ? times.front() : 0.0;
  for (double& t : times)
  {
    t -= start;
  }
  for (std::size_t p = 0; p < n; ++p)
  {
    const std::vector<float>& track = tracks[p];
    if (std::all_of(track.begin(), track.end(), [&](float v) { return v == rest[p]; }))
    {
      continue;
    }
    const PrimitiveInfo& info = primitives[static_cast<int>(p)];
    const double tolerance = options.tolerance * std::max(1e-6f, info.usualMax - info.usualMin);
    Curve curve;
    for (const std::size_t i : reducedKeys(times, track, tolerance))
    {
      Key key;
      key.time = times[i];
      key.value = track[i];
      key.interpolation = Interpolation::Linear;
      key.handle = HandleType::Free;
      curve.insertKey(key);
    }
    report.samples += frames;
    report.keys += curve.size();
    clip.curves[info.name] = std::move(curve);
  }
  return clip;
}

} // namespace mien::model
