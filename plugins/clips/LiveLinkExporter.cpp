// A clip as a Live Link Face CSV, so that a clip made in Mien drives what reads the app's takes:
// each frame's pose read back as ARKit's shapes (Vocabulary::solve over the ARKit layer), the
// head's turn as HeadYaw and HeadPitch in radians, the eye and roll angles 0.

#include "clips/ArkitNames.h"
#include "clips/ClipImporters.h"
#include "model/base/AtomicFile.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mien::plugin
{
namespace
{

// The shortest text that reads back as the same float.
void appendNumber(std::string& out, float value)
{
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value == 0.0f ? 0.0f : value);
  out.append(buffer, end);
}

class LiveLinkExporter final : public ClipExporter
{
public:
  std::string name() const override { return "live-link-face"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  std::vector<OptionSpec> options() const override
  {
    return {
      {"fps", "float", "0", "The rate the clip is sampled at (0: the clip's own; the timecode counts frames at it)"},
      {"head", "bool", "true", "Write the head's turn (head_y, head_x) as HeadYaw and HeadPitch"}};
  }

  void write(const model::Document& document, const model::Clip& clip, const std::filesystem::path& path,
             const Options& options) const override
  {
    const model::PrimitiveSet primitives = document.buildPrimitives();
    std::vector<std::string> missing;
    const model::Vocabularies layers = model::projectVocabularies(primitives, document.vocabularies, &missing);
    const model::Vocabulary& arkit = *layers.find("arkit");
    const double fps = options.number("fps") > 0 ? options.number("fps") : clip.fps;
    const int rate = static_cast<int>(std::lround(fps));
    if (rate < 1 || rate > 1000)
    {
      throw std::runtime_error(path.string() + ": cannot write a timecode at " + std::to_string(fps) + " fps");
    }
    const model::Take take = model::clipToTake(clip, arkit, primitives, {"head_y", "head_x"}, fps);
    const bool head = options.flag("head");

    std::string text = "Timecode,BlendShapeCount";
    for (const char* shape : arkitNames)
    {
      text += "," + pascalCase(shape);
    }
    text += ",HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll\n";
    std::vector<const std::vector<float>*> columns;
    for (const char* shape : arkitNames)
    {
      columns.push_back(&take.channels[static_cast<size_t>(*arkit.find(shape))].values);
    }
    const std::vector<float>& yaw = take.channels[static_cast<size_t>(arkit.size())].values;
    const std::vector<float>& pitch = take.channels[static_cast<size_t>(arkit.size()) + 1].values;
    constexpr double radians = std::numbers::pi / 180.0;
    for (size_t f = 0; f < take.times.size(); ++f)
    {
      const long long frame = static_cast<long long>(f);
      const long long seconds = frame / rate;
      char timecode[64];
      std::snprintf(timecode, sizeof timecode, "%02lld:%02lld:%02lld:%02lld.000", seconds / 3600, seconds / 60 % 60,
                    seconds % 60, frame % rate);
      text += timecode;
      text += ",61";
      for (const std::vector<float>* column : columns)
      {
        text += ',';
        appendNumber(text, (*column)[f]);
      }
      text += ',';
      appendNumber(text, head ? static_cast<float>(yaw[f] * radians) : 0.0f);
      text += ',';
      appendNumber(text, head ? static_cast<float>(pitch[f] * radians) : 0.0f);
      text += ",0,0,0,0,0,0,0\n";
    }
    model::writeFileAtomically(path, text);
  }
};

} // namespace

std::unique_ptr<ClipExporter> makeLiveLinkExporter()
{
  return std::make_unique<LiveLinkExporter>();
}

} // namespace mien::plugin
