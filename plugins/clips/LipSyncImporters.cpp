// Lip-sync tracks: Rhubarb Lip Sync's TSV ("seconds<TAB>shape" per line, the last line the end,
// with X) and JSON ({"metadata": {...}, "mouthCues": [{"start", "end", "value"}]}), mouth shapes
// A-F, the optional G and H, and X (rest); and the Moho switch file ("MohoSwitch1", then
// "frame shape" lines, frames from 1) that Papagayo and Rhubarb write, in Preston Blair's names
// (MBP, etc, E, AI, O, U, WQ, FV, L, rest) or Rhubarb's letters. All as visemes eased into one
// another (LipSync.h).

#include "clips/ClipImporters.h"
#include "clips/CsvReader.h"
#include "clips/LipSync.h"
#include "model/base/FileFormatError.h"
#include "model/base/JsonReader.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <cmath>
#include <map>

namespace mien::plugin
{
namespace
{

// Rhubarb has no frame rate of its own: the clip's is chosen, as the ease. (A Moho switch file
// counts frames: its rate is the animation's, 24 by Moho's default.)
std::vector<OptionSpec> lipSyncOptions(const char* fps = "30",
                                       const char* fpsHelp = "The clip's frame rate (a lip-sync track is in seconds)")
{
  return {{"fps", "float", fps, fpsHelp},
          {"ease", "float", "0.06",
           "Seconds a mouth shape takes to ease into the next, either side of the change (less where a shape is "
           "shorter, so each still reaches its full shape); 0: as short as a frame allows"}};
}

TakeResult lipSync(const std::vector<MouthCue>& cues, double end, const Options& options, const std::string& name)
{
  const double fps = options.number("fps");
  if (!(fps > 0 && fps <= 1000))
  {
    throw std::invalid_argument(name + ": fps must be in (0, 1000]");
  }
  const double ease = std::max(options.number("ease"), 0.5 / fps);
  if (cues.empty())
  {
    throw model::FileFormatError(name + ": no mouth cues");
  }
  if ((end - cues.front().start) * fps > static_cast<double>(model::limits::maxTakeFrames))
  {
    throw model::FileFormatError(name + ": longer than " + std::to_string(model::limits::maxTakeFrames) +
                                 " frames at " + std::to_string(fps) + " fps");
  }
  return {lipSyncTake(cues, end, fps, ease), {}};
}

class RhubarbTsvImporter final : public ClipImporter
{
public:
  std::string name() const override { return "rhubarb-tsv"; }
  std::vector<std::string> extensions() const override { return {".tsv", ".txt"}; }
  int score(const std::filesystem::path& path) const override
  {
    if (extensionScore(path, extensions()) == 0)
    {
      return 0;
    }
    const std::string start = fileStart(path.string(), 256);
    const std::string line = start.substr(0, start.find_first_of("\r\n"));
    const std::size_t tab = line.find('\t');
    double t = 0;
    return tab != std::string::npos && model::parseWhole(std::string_view(line).substr(0, tab), t) &&
               !rhubarbViseme(line.substr(tab + 1)).empty()
             ? 80
             : 0;
  }
  std::vector<OptionSpec> options() const override { return lipSyncOptions(); }
  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    model::TextScanner scanner(text, path.string());
    std::vector<MouthCue> cues;
    double end = 0;
    while (scanner.nextLine(false))
    {
      double t = 0;
      const std::string_view time = scanner.token();
      if (!model::parseWhole(time, t) || !std::isfinite(t) || t < 0 || t > 1e7)
      {
        scanner.fail("column 1 (time): expected seconds, got \"" + std::string(time.substr(0, 40)) + "\"");
      }
      const std::string shape(scanner.token());
      const std::string viseme = rhubarbViseme(shape);
      if (viseme.empty())
      {
        scanner.fail("column 2 (mouth shape): expected one of A, B, C, D, E, F, G, H, X, got \"" + shape.substr(0, 40) +
                     "\"");
      }
      if (!scanner.atLineEnd())
      {
        scanner.fail("expected two columns, seconds and a mouth shape");
      }
      if (!cues.empty() && !(t > cues.back().start))
      {
        scanner.fail("column 1 (time): " + std::string(time) + " is not after the previous cue's start");
      }
      if (cues.size() >= model::limits::maxTakeFrames)
      {
        scanner.fail("more than " + std::to_string(model::limits::maxTakeFrames) + " cues");
      }
      cues.push_back({t, viseme});
      end = t;
    }
    // The last line is where the track ends (Rhubarb writes X there): hold it for a frame.
    if (!cues.empty())
    {
      end += 1.0 / options.number("fps");
    }
    return lipSync(cues, end, options, path.string());
  }
};

class RhubarbJsonImporter final : public ClipImporter
{
public:
  std::string name() const override { return "rhubarb-json"; }
  std::vector<std::string> extensions() const override { return {".json"}; }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 &&
               fileStart(path.string(), 65536).find("\"mouthCues\"") != std::string::npos
             ? 90
             : 0;
  }
  std::vector<OptionSpec> options() const override { return lipSyncOptions(); }
  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    using Json = model::JsonReader::Json;
    const std::string source = path.string();
    const Json root = model::parseJsonText(model::readInputFile(path, model::limits::maxTakeBytes), source);
    const model::JsonReader json(source);
    json.object(root, "", {"metadata", "mouthCues"});
    const Json& list = json.array(json.member(root, "", "mouthCues"), "/mouthCues", model::limits::maxTakeFrames);
    std::vector<MouthCue> cues;
    double end = 0;
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const std::string at = model::childPath("/mouthCues", i);
      json.object(list[i], at, {"start", "end", "value"});
      const double start = json.number(json.member(list[i], at, "start"), model::childPath(at, "start"));
      const double stop = json.number(json.member(list[i], at, "end"), model::childPath(at, "end"));
      const std::string shape =
        json.string(json.member(list[i], at, "value"), model::childPath(at, "value"), model::limits::maxNameBytes);
      const std::string viseme = rhubarbViseme(shape);
      if (viseme.empty())
      {
        json.expected(model::childPath(at, "value"), "one of \"A\" ... \"H\", \"X\"", list[i]["value"]);
      }
      if (start < 0 || start > 1e7)
      {
        json.expected(model::childPath(at, "start"), "seconds in [0, 1e7]", list[i]["start"]);
      }
      if (!(stop > start))
      {
        json.expected(model::childPath(at, "end"), "a time after \"start\"", list[i]["end"]);
      }
      if (!cues.empty() && start < end - 1e-9)
      {
        json.fail(model::childPath(at, "start"), "starts before the previous cue ends (" + std::to_string(end) + ")");
      }
      // A gap between two cues is the mouth at rest.
      if (!cues.empty() && start > end + 1e-9)
      {
        cues.push_back({end, "sil"});
      }
      cues.push_back({start, viseme});
      end = stop;
    }
    return lipSync(cues, end, options, source);
  }
};

} // namespace

// Preston Blair's mouth shapes (Papagayo's, and Rhubarb's with --datUsePrestonBlair) as visemes;
// Rhubarb's letters as rhubarbViseme. Empty for anything else.
std::string switchViseme(std::string_view shape)
{
  static const std::map<std::string, std::string> visemes{{"mbp", "PP"}, {"etc", "kk"},  {"e", "E"},   {"ai", "aa"},
                                                          {"o", "oh"},   {"u", "ou"},    {"wq", "ou"}, {"fv", "FF"},
                                                          {"l", "nn"},   {"rest", "sil"}};
  if (std::string letter = rhubarbViseme(shape); !letter.empty())
  {
    return letter;
  }
  const auto it = visemes.find(lowerCase(shape));
  return it == visemes.end() ? std::string() : it->second;
}

class MohoSwitchImporter final : public ClipImporter
{
public:
  std::string name() const override { return "moho-switch"; }
  std::vector<std::string> extensions() const override { return {".dat", ".txt"}; }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 && fileStart(path.string(), 16).rfind("MohoSwitch1", 0) == 0 ? 95 : 0;
  }
  std::vector<OptionSpec> options() const override
  {
    return lipSyncOptions("24", "The animation's frame rate, which the file's frame numbers count (Moho's default 24)");
  }
  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    model::TextScanner scanner(text, path.string());
    if (!scanner.nextLine(false) || scanner.token() != "MohoSwitch1" || !scanner.atLineEnd())
    {
      scanner.fail("expected the first line to be MohoSwitch1");
    }
    const double fps = options.number("fps");
    std::vector<MouthCue> cues;
    long long last = 0;
    while (scanner.nextLine(false))
    {
      const long long frame = scanner.integer("the frame (column 1)", 1, 100'000'000);
      const std::string shape(scanner.token());
      const std::string viseme = switchViseme(shape);
      if (viseme.empty())
      {
        scanner.fail("column 2 (mouth shape): expected one of MBP, etc, E, AI, O, U, WQ, FV, L, rest (or A-H, X), "
                     "got \"" +
                     shape.substr(0, 40) + "\"");
      }
      if (!scanner.atLineEnd())
      {
        scanner.fail("expected two columns, a frame and a mouth shape");
      }
      if (!cues.empty() && frame <= last)
      {
        scanner.fail("column 1 (frame): " + std::to_string(frame) + " is not after the previous switch's frame " +
                     std::to_string(last));
      }
      if (cues.size() >= model::limits::maxTakeFrames)
      {
        scanner.fail("more than " + std::to_string(model::limits::maxTakeFrames) + " switches");
      }
      cues.push_back({static_cast<double>(frame - 1) / fps, viseme});
      last = frame;
    }
    // The last switch holds: for a frame, and for as long as its easing needs.
    const double end = cues.empty() ? 0.0 : cues.back().start + std::max(1.0 / fps, 2 * options.number("ease"));
    return lipSync(cues, end, options, path.string());
  }
};

std::unique_ptr<ClipImporter> makeRhubarbTsvImporter()
{
  return std::make_unique<RhubarbTsvImporter>();
}

std::unique_ptr<ClipImporter> makeRhubarbJsonImporter()
{
  return std::make_unique<RhubarbJsonImporter>();
}

std::unique_ptr<ClipImporter> makeMohoSwitchImporter()
{
  return std::make_unique<MohoSwitchImporter>();
}

} // namespace mien::plugin
