// Lip-sync tracks: Rhubarb Lip Sync's TSV ("seconds<TAB>shape" per line, the last line the end,
// with X), JSON ({"metadata": {...}, "mouthCues": [{"start", "end", "value"}]}) and XML, mouth shapes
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

#include <algorithm>
#include <cmath>
#include <map>

namespace mien::plugin
{
namespace
{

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
    return lipSync(cues, end, options.number("fps"), options, path.string());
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
    return lipSync(cues, end, options.number("fps"), options, source);
  }
};

} // namespace

// Rhubarb's XML: <rhubarbResult><metadata>...</metadata><mouthCues><mouthCue start="0.00"
// end="0.05">X</mouthCue>...</mouthCues></rhubarbResult>. Read by a scanner of exactly that
// layout (the mouthCue elements, their two attributes and their one-letter text), not a general
// XML parser: what Rhubarb writes has no entities, namespaces or CDATA in its cues.
class RhubarbXmlImporter final : public ClipImporter
{
public:
  std::string name() const override { return "rhubarb-xml"; }
  std::vector<std::string> extensions() const override { return {".xml"}; }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 &&
               fileStart(path.string(), 65536).find("<rhubarbResult") != std::string::npos
             ? 90
             : 0;
  }
  std::vector<OptionSpec> options() const override { return lipSyncOptions(); }
  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    const std::string source = path.string();
    std::size_t line = 1;
    std::size_t counted = 0; // `line` is the line of text[counted]
    const auto lineAt = [&](std::size_t pos) {
      line += static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(counted),
                                                  text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
      counted = pos;
      return line;
    };
    const auto fail = [&](std::size_t pos, const std::string& message) {
      throw model::FileFormatError(source + ":" + std::to_string(lineAt(pos)) + ": " + message);
    };
    if (text.find("<rhubarbResult") == std::string::npos)
    {
      throw model::FileFormatError(source + ": not a Rhubarb result: no <rhubarbResult> element");
    }
    std::vector<MouthCue> cues;
    double end = 0;
    for (std::size_t at = text.find("<mouthCue"); at != std::string::npos; at = text.find("<mouthCue", at + 1))
    {
      if (text.compare(at, 10, "<mouthCues") == 0)
      {
        continue;
      }
      const std::size_t close = text.find('>', at);
      if (close == std::string::npos)
      {
        fail(at, "<mouthCue> is not closed");
      }
      const std::string tag = text.substr(at, close - at);
      const auto attribute = [&](const char* name) {
        const std::string key = std::string(" ") + name + "=\"";
        const std::size_t from = tag.find(key);
        const std::size_t to = from == std::string::npos ? from : tag.find('"', from + key.size());
        if (to == std::string::npos)
        {
          fail(at, std::string("<mouthCue>: expected the attribute ") + name + "=\"seconds\"");
        }
        const std::string value = tag.substr(from + key.size(), to - from - key.size());
        double seconds = 0;
        if (!model::parseWhole(value, seconds) || !std::isfinite(seconds) || seconds < 0 || seconds > 1e7)
        {
          fail(at, std::string("<mouthCue>: ") + name + ": expected seconds, got \"" + value.substr(0, 40) + "\"");
        }
        return seconds;
      };
      const double start = attribute("start");
      const double stop = attribute("end");
      const std::size_t textEnd = text.find("</mouthCue>", close);
      if (textEnd == std::string::npos)
      {
        fail(at, "<mouthCue> has no </mouthCue>");
      }
      const std::string shape = text.substr(close + 1, textEnd - close - 1);
      const std::string viseme = rhubarbViseme(shape);
      if (viseme.empty())
      {
        fail(at, "<mouthCue>: expected one of A, B, C, D, E, F, G, H, X, got \"" + shape.substr(0, 40) + "\"");
      }
      if (!(stop > start))
      {
        fail(at, "<mouthCue>: end " + std::to_string(stop) + " is not after start " + std::to_string(start));
      }
      if (!cues.empty() && start < end - 1e-9)
      {
        fail(at, "<mouthCue>: starts before the previous cue ends");
      }
      if (cues.size() >= model::limits::maxTakeFrames)
      {
        fail(at, "more than " + std::to_string(model::limits::maxTakeFrames) + " cues");
      }
      if (!cues.empty() && start > end + 1e-9)
      {
        cues.push_back({end, "sil"});
      }
      cues.push_back({start, viseme});
      end = stop;
    }
    return lipSync(cues, end, options.number("fps"), options, source);
  }
};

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
    bool letters = false;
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
      letters = letters || isRhubarbLetter(shape);
      last = frame;
    }
    resolveSwitchShapes(cues, letters);
    return lipSync(cues, heldEnd(cues, fps, options), fps, options, path.string());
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

std::unique_ptr<ClipImporter> makeRhubarbXmlImporter()
{
  return std::make_unique<RhubarbXmlImporter>();
}

std::unique_ptr<ClipImporter> makeMohoSwitchImporter()
{
  return std::make_unique<MohoSwitchImporter>();
}

} // namespace mien::plugin
