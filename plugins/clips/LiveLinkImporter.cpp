// Live Link Face CSV (Epic's iPhone app): "Timecode, BlendShapeCount", the 52 ARKit shapes in
// PascalCase, then the head's and eyes' angles. Columns are found by name without case (the
// spellings vary: "BlendshapeCount", lower case, other orders).

#include "clips/ArkitNames.h"
#include "clips/ClipImporters.h"
#include "clips/CsvReader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace mien::plugin
{
namespace
{

// Shapes are 0-1 and angles radians: a cell beyond this is not a value of either.
constexpr double maxCell = 1000;

struct Timecode
{
  long long seconds = 0; // HH:MM:SS as seconds
  int frame = 0;         // FF
  double subframe = 0;   // .mmm: thousandths of a frame
};

// "HH:MM:SS:FF" or "HH:MM:SS:FF.mmm" (';' before the frame too: drop-frame timecode).
bool parseTimecode(std::string_view text, Timecode& tc)
{
  int parts[4] = {0, 0, 0, 0};
  std::size_t at = 0;
  for (int i = 0; i < 4; ++i)
  {
    const std::size_t end = i < 3 ? text.find_first_of(i == 2 ? ":;" : ":", at) : text.find('.', at);
    const std::string_view part = text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    if (part.empty() || part.size() > 3 || !model::parseWhole(part, parts[i]) || parts[i] < 0)
    {
      return false;
    }
    if (end == std::string_view::npos)
    {
      if (i < 3)
      {
        return false;
      }
      at = text.size();
      break;
    }
    at = end + 1;
  }
  if (parts[1] > 59 || parts[2] > 59)
  {
    return false;
  }
  tc.seconds = parts[0] * 3600LL + parts[1] * 60LL + parts[2];
  tc.frame = parts[3];
  tc.subframe = 0;
  if (at < text.size())
  {
    const std::string_view fraction = text.substr(at);
    int thousandths = 0;
    if (fraction.empty() || fraction.size() > 6 || !model::parseWhole(fraction, thousandths) || thousandths < 0)
    {
      return false;
    }
    tc.subframe = thousandths / std::pow(10.0, static_cast<double>(fraction.size()));
  }
  return true;
}

// The timecode's frame rate: the smallest usual rate above every frame number seen. A take that
// never passes frame 24 but crosses a second could be 25 fps; one shorter than a second is taken as
// Live Link's default, 30.
double timecodeRate(int largestFrame, bool crossesASecond)
{
  if (largestFrame >= 60)
  {
    return 0; // no usual rate
  }
  if (largestFrame >= 30)
  {
    return 60;
  }
  if (largestFrame >= 25)
  {
    return 30;
  }
  if (!crossesASecond)
  {
    return 30;
  }
  return largestFrame >= 24 ? 25 : 24;
}

class LiveLinkImporter final : public ClipImporter
{
public:
  std::string name() const override { return "live-link-face"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  int score(const std::filesystem::path& path) const override
  {
    if (extensionScore(path, extensions()) == 0)
    {
      return 0;
    }
    const std::string start = lowerCase(fileStart(path.string()));
    const std::string header = start.substr(0, start.find('\n'));
    return header.find("timecode") != std::string::npos && header.find("blendshapecount") != std::string::npos ? 90 : 0;
  }
  std::vector<OptionSpec> options() const override
  {
    return {{"swap_mouth_left_right", "bool", "false",
             "Swap the MouthLeft and MouthRight columns (some versions of the app write them swapped)"},
            {"head", "bool", "true", "HeadYaw and HeadPitch (radians) turn the head (head_y, head_x)"},
            {"timecode_fps", "float", "0",
             "The timecode's frame rate (its FF field); 0: the smallest of 24, 25, 30, 60 above every frame number "
             "(30 for a take shorter than a second that never passes 24)"},
            {"fps", "float", "0", "The take's frame rate; 0: from the timecodes"}};
  }

  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    CsvReader csv(text, path.string());
    const std::string why = "a Live Link Face CSV has Timecode, BlendShapeCount and ARKit's 52 shapes";
    const std::size_t timecodeColumn = csv.require("Timecode", why);
    std::set<std::size_t> known{timecodeColumn};
    for (const char* count : {"BlendShapeCount", "BlendshapeCount"})
    {
      if (const auto c = csv.find(count))
      {
        known.insert(*c);
      }
    }
    std::vector<std::size_t> shapeColumns;
    std::vector<std::string> missing;
    for (const char* shape : arkitNames)
    {
      if (const auto c = csv.find(shape))
      {
        shapeColumns.push_back(*c);
        known.insert(*c);
      }
      else
      {
        missing.push_back(pascalCase(shape));
      }
    }
    if (!missing.empty())
    {
      std::string list;
      for (const std::string& m : missing)
      {
        list += (list.empty() ? "" : ", ") + m;
      }
      csv.require(missing.front(), why + "; missing: " + list);
    }
    const bool head = options.flag("head");
    std::optional<std::size_t> yaw = csv.find("HeadYaw"), pitch = csv.find("HeadPitch"), roll = csv.find("HeadRoll");
    for (const char* angle : {"HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll",
                              "RightEyeYaw", "RightEyePitch", "RightEyeRoll"})
    {
      if (const auto c = csv.find(angle))
      {
        known.insert(*c);
      }
    }

    TakeResult result;
    std::vector<std::string> unknown;
    for (std::size_t c = 0; c < csv.header().size(); ++c)
    {
      if (!known.contains(c))
      {
        unknown.push_back(csv.header()[c]);
      }
    }
    if (!unknown.empty())
    {
      std::string list;
      for (const std::string& u : unknown)
      {
        list += (list.empty() ? "" : ", ") + u;
      }
      result.warnings.push_back(path.string() + ": columns not read: " + list);
    }

    std::vector<Timecode> timecodes;
    std::vector<std::vector<float>> shapes(arkitNames.size());
    std::vector<float> headYaw, headPitch;
    double largestRoll = 0;
    while (csv.next())
    {
      if (csv.rows() > model::limits::maxTakeFrames)
      {
        csv.failLine("more than " + std::to_string(model::limits::maxTakeFrames) + " frames");
      }
      Timecode tc;
      if (!parseTimecode(csv.field(timecodeColumn), tc))
      {
        csv.fail(timecodeColumn, "expected a timecode HH:MM:SS:FF.mmm, got \"" +
                                   std::string(csv.field(timecodeColumn).substr(0, 40)) + "\"");
      }
      if (!timecodes.empty())
      {
        const Timecode& last = timecodes.back();
        if (std::tie(tc.seconds, tc.frame, tc.subframe) <= std::tie(last.seconds, last.frame, last.subframe))
        {
          csv.fail(timecodeColumn, "the timecode goes back or repeats: " + std::string(csv.field(timecodeColumn)) +
                                     " after the previous row's");
        }
      }
      timecodes.push_back(tc);
      for (std::size_t s = 0; s < shapeColumns.size(); ++s)
      {
        shapes[s].push_back(static_cast<float>(csv.number(shapeColumns[s], maxCell)));
      }
      headYaw.push_back(yaw ? static_cast<float>(csv.number(*yaw, maxCell) * 180.0 / std::numbers::pi) : 0.0f);
      headPitch.push_back(pitch ? static_cast<float>(csv.number(*pitch, maxCell) * 180.0 / std::numbers::pi) : 0.0f);
      if (roll)
      {
        largestRoll = std::max(largestRoll, std::fabs(csv.number(*roll, maxCell)));
      }
    }
    if (timecodes.empty())
    {
      throw model::FileFormatError(path.string() + ": no frames after the header");
    }

    int largestFrame = 0;
    for (const Timecode& tc : timecodes)
    {
      largestFrame = std::max(largestFrame, tc.frame);
    }
    double rate = options.number("timecode_fps");
    if (rate <= 0)
    {
      rate = timecodeRate(largestFrame, timecodes.back().seconds > timecodes.front().seconds);
      if (rate == 0)
      {
        throw model::FileFormatError(path.string() + ": the timecodes' frame numbers reach " +
                                     std::to_string(largestFrame) +
                                     ", past any usual rate: give it with --read-option timecode_fps=N");
      }
    }
    else if (largestFrame >= rate)
    {
      throw model::FileFormatError(path.string() + ": a timecode's frame number is " + std::to_string(largestFrame) +
                                   ", not below timecode_fps=" + std::to_string(rate));
    }
    model::Take& take = result.take;
    for (const Timecode& tc : timecodes)
    {
      take.times.push_back(static_cast<double>(tc.seconds) + (tc.frame + tc.subframe) / rate);
    }
    take.fps = options.number("fps") > 0 ? options.number("fps") : model::frameRateOf(take.times);

    const bool swap = options.flag("swap_mouth_left_right");
    for (std::size_t s = 0; s < arkitNames.size(); ++s)
    {
      std::string shape = arkitNames[s];
      if (swap && (shape == "mouthLeft" || shape == "mouthRight"))
      {
        shape = shape == "mouthLeft" ? "mouthRight" : "mouthLeft";
      }
      take.channels.push_back({"arkit", shape, std::move(shapes[s])});
    }
    if (head)
    {
      take.channels.push_back({"", "head_y", std::move(headYaw)});
      take.channels.push_back({"", "head_x", std::move(headPitch)});
      if (largestRoll > 0)
      {
        result.warnings.push_back(path.string() + ": HeadRoll left out: the face has no primitive that rolls the head");
      }
    }
    return result;
  }
};

} // namespace

std::unique_ptr<ClipImporter> makeLiveLinkImporter()
{
  return std::make_unique<LiveLinkImporter>();
}

} // namespace mien::plugin
