#include "clips/LipSync.h"

#include "clips/CsvReader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace mien::plugin
{

std::string rhubarbViseme(std::string_view shape)
{
  static const std::map<std::string_view, std::string> visemes{{"A", "PP"}, {"B", "kk"}, {"C", "E"},
                                                               {"D", "aa"}, {"E", "oh"}, {"F", "ou"},
                                                               {"G", "FF"}, {"H", "nn"}, {"X", "sil"}};
  const auto it = visemes.find(shape);
  return it == visemes.end() ? std::string() : it->second;
}

namespace
{
// The raised-cosine step: 0 up to -1, 1 from 1, its slope 0 at both ends.
double smoothStep(double x)
{
  if (x <= -1)
  {
    return 0;
  }
  if (x >= 1)
  {
    return 1;
  }
  return 0.5 * (1 + x + std::sin(std::numbers::pi * x) / std::numbers::pi);
}
} // namespace

model::Take lipSyncTake(const std::vector<MouthCue>& cues, double end, double fps, double ease)
{
  model::Take take;
  take.fps = fps;
  if (cues.empty())
  {
    return take;
  }
  const double start = cues.front().start;
  const auto frames = static_cast<std::size_t>(std::floor((end - start) * fps + 1e-9)) + 1;
  for (std::size_t f = 0; f < frames; ++f)
  {
    take.times.push_back(start + static_cast<double>(f) / fps);
  }
  // Each cue's length, and the half-width of the easing at its start (none at the first).
  const std::size_t n = cues.size();
  std::vector<double> length(n), halfWidth(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    length[i] = (i + 1 < n ? cues[i + 1].start : end) - cues[i].start;
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    halfWidth[i] = std::max(1e-6, std::min({ease, 0.5 * length[i - 1], 0.5 * length[i]}));
  }
  std::map<std::string, std::size_t> channelOf;
  for (const MouthCue& cue : cues)
  {
    if (!channelOf.contains(cue.viseme))
    {
      channelOf[cue.viseme] = take.channels.size();
      take.channels.push_back({"visemes", cue.viseme, std::vector<float>(frames, 0.0f)});
    }
  }
  for (std::size_t f = 0; f < frames; ++f)
  {
    const double t = take.times[f];
    // Only the cues near t weigh anything: from the one before t's to the one after.
    const auto after =
      std::upper_bound(cues.begin(), cues.end(), t, [](double time, const MouthCue& cue) { return time < cue.start; });
    const std::size_t here = after == cues.begin() ? 0 : static_cast<std::size_t>(after - cues.begin()) - 1;
    const std::size_t first = here > 0 ? here - 1 : 0;
    const std::size_t last = std::min(n - 1, here + 1);
    for (std::size_t i = first; i <= last; ++i)
    {
      const double rise = i == 0 ? 1.0 : smoothStep((t - cues[i].start) / halfWidth[i]);
      const double fall = i + 1 < n ? smoothStep((t - cues[i + 1].start) / halfWidth[i + 1]) : 0.0;
      take.channels[channelOf[cues[i].viseme]].values[f] += static_cast<float>(rise - fall);
    }
  }
  return take;
}

std::string switchViseme(std::string_view shape)
{
  static const std::map<std::string, std::string> visemes{{"mbp", "PP"}, {"etc", "kk"},  {"e", "E"},   {"ai", "aa"},
                                                          {"o", "oh"},   {"u", "ou"},    {"wq", "ou"}, {"fv", "FF"},
                                                          {"l", "nn"},   {"rest", "sil"}};
  if (shape == "E")
  {
    return std::string(ambiguousE);
  }
  if (std::string letter = rhubarbViseme(shape); !letter.empty())
  {
    return letter;
  }
  const auto it = visemes.find(lowerCase(shape));
  return it == visemes.end() ? std::string() : it->second;
}

bool isRhubarbLetter(std::string_view shape)
{
  return shape != "E" && !rhubarbViseme(shape).empty();
}

void resolveSwitchShapes(std::vector<MouthCue>& cues, bool rhubarbLetters)
{
  for (MouthCue& cue : cues)
  {
    if (cue.viseme == ambiguousE)
    {
      cue.viseme = rhubarbLetters ? rhubarbViseme("E") : "E";
    }
  }
}

// Rhubarb has no frame rate of its own: the clip's is chosen, as the ease. (A Moho switch file
// counts frames: its rate is the animation's, 24 by Moho's default.)
std::vector<OptionSpec> lipSyncOptions(const char* fps, const char* fpsHelp)
{
  return {{"fps", "float", fps, fpsHelp},
          {"ease", "float", "0.06",
           "Seconds a mouth shape takes to ease into the next, either side of the change (less where a shape is "
           "shorter, so each still reaches its full shape); 0: as short as a frame allows"}};
}

double heldEnd(const std::vector<MouthCue>& cues, double fps, const Options& options)
{
  return cues.empty() ? 0.0 : cues.back().start + std::max(1.0 / fps, 2 * options.number("ease"));
}

TakeResult lipSync(const std::vector<MouthCue>& cues, double end, double fps, const Options& options,
                   const std::string& source)
{
  if (!(fps > 0 && fps <= 1000))
  {
    throw std::invalid_argument(source + ": fps must be in (0, 1000]");
  }
  const double ease = std::max(options.number("ease"), 0.5 / fps);
  if (cues.empty())
  {
    throw model::FileFormatError(source + ": no mouth cues");
  }
  if ((end - cues.front().start) * fps > static_cast<double>(model::limits::maxTakeFrames))
  {
    throw model::FileFormatError(source + ": longer than " + std::to_string(model::limits::maxTakeFrames) +
                                 " frames at " + std::to_string(fps) + " fps");
  }
  return {lipSyncTake(cues, end, fps, ease), {}};
}

} // namespace mien::plugin
