// A clip as an action-unit CSV in OpenFace 2.x's columns ("frame, face_id, timestamp,
// confidence, success", gaze and head angles in radians, "AU01_r" ... as intensities 0-5), so
// that tools reading trackers' output read a clip made in Mien, and our own OpenFace importer
// reads it back. Each frame's pose is read back as FACS units (Vocabulary::solve); trackers give
// bilateral units, so a unit's intensity is its bilateral value plus the mean of its two sides.

#include "clips/ClipImporters.h"
#include "model/base/AtomicFile.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace mien::plugin
{
namespace
{

void appendNumber(std::string& out, double value)
{
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value == 0 ? 0 : value));
  out.append(buffer, end);
}

class AuCsvExporter final : public ClipExporter
{
public:
  std::string name() const override { return "au-csv"; }
  // Longer than ".csv", so OUT.au.csv is this one and OUT.csv Live Link's.
  std::vector<std::string> extensions() const override { return {".au.csv"}; }
  std::vector<OptionSpec> options() const override
  {
    return {{"fps", "float", "0", "The rate the clip is sampled at (0: the clip's own)"}};
  }

  void write(const model::Document& document, const model::Clip& clip, const std::filesystem::path& path,
             const Options& options) const override
  {
    const model::PrimitiveSet primitives = document.buildPrimitives();
    std::vector<std::string> missing;
    const model::Vocabularies layers = model::projectVocabularies(primitives, document.vocabularies, &missing);
    const model::Vocabulary& facs = *layers.find("facs");
    const double fps = options.number("fps") > 0 ? options.number("fps") : clip.fps;
    const std::vector<std::string> angles{"left_eye_x", "left_eye_y", "head_x", "head_y"};
    const model::Take take = model::clipToTake(clip, facs, primitives, angles, fps);

    // The bilateral units, each with its sides' channels.
    struct Column
    {
      int number;
      int both;
      std::vector<int> sides;
    };
    std::vector<Column> columns;
    for (int u = 0; u < facs.size(); ++u)
    {
      const model::VocabularyUnit& unit = facs[u];
      if (unit.side == model::UnitSide::Both && unit.supported() && unit.name.rfind("AU", 0) == 0)
      {
        Column column{std::stoi(unit.name.substr(2)), u, {}};
        for (const char* suffix : {"L", "R"})
        {
          if (const auto side = facs.find(unit.name + suffix))
          {
            column.sides.push_back(*side);
          }
        }
        columns.push_back(std::move(column));
      }
    }
    std::string text = "frame, face_id, timestamp, confidence, success, gaze_angle_x, gaze_angle_y, pose_Rx, pose_Ry";
    for (const Column& column : columns)
    {
      char name[16];
      std::snprintf(name, sizeof name, ", AU%02d_r", column.number);
      text += name;
    }
    text += '\n';
    const auto values = [&](std::size_t channel) -> const std::vector<float>& { return take.channels[channel].values; };
    const std::size_t eyeX = static_cast<std::size_t>(facs.size()), eyeY = eyeX + 1, headX = eyeX + 2, headY = eyeX + 3;
    constexpr double radians = std::numbers::pi / 180.0;
    for (std::size_t f = 0; f < take.times.size(); ++f)
    {
      text += std::to_string(f + 1) + ", 0, ";
      appendNumber(text, take.times[f]);
      // The inverse of the OpenFace importer's axes (docs/vocabularies.md).
      text += ", 1, 1, ";
      appendNumber(text, values(eyeY)[f] * radians);
      text += ", ";
      appendNumber(text, values(eyeX)[f] * radians);
      text += ", ";
      appendNumber(text, values(headX)[f] * radians);
      text += ", ";
      appendNumber(text, -values(headY)[f] * radians);
      for (const Column& column : columns)
      {
        double intensity = values(static_cast<std::size_t>(column.both))[f];
        for (const int side : column.sides)
        {
          intensity += values(static_cast<std::size_t>(side))[f] / static_cast<double>(column.sides.size());
        }
        text += ", ";
        appendNumber(text, 5.0 * std::min(intensity, 1.0));
      }
      text += '\n';
    }
    model::writeFileAtomically(path, text);
  }
};

} // namespace

std::unique_ptr<ClipExporter> makeAuCsvExporter()
{
  return std::make_unique<AuCsvExporter>();
}

} // namespace mien::plugin
