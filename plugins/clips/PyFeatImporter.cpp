// py-feat's CSV (a Fex written by detect_video / detect_image): action units "AU01" ... "AU43" as
// values in 0-1 (no suffix), "Pitch, Roll, Yaw", the face box, landmarks and emotions; "frame"
// counts video frames. A row where no face was found has its units empty or "nan" and is held.

#include "clips/ClipImporters.h"
#include "clips/CsvReader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace mien::plugin
{
namespace
{

// "AU01" -> "AU1"; empty for any other column ("AU01_r" is OpenFace's).
std::string actionUnitOf(const std::string& column)
{
  const std::string lower = lowerCase(column);
  if (lower.size() != 4 || lower.compare(0, 2, "au") != 0 || !std::isdigit(static_cast<unsigned char>(lower[2])) ||
      !std::isdigit(static_cast<unsigned char>(lower[3])))
  {
    return {};
  }
  return "AU" + std::to_string((lower[2] - '0') * 10 + (lower[3] - '0'));
}

class PyFeatImporter final : public ClipImporter
{
public:
  std::string name() const override { return "py-feat"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  int score(const std::filesystem::path& path) const override
  {
    if (extensionScore(path, extensions()) == 0)
    {
      return 0;
    }
    const std::string start = lowerCase(fileStart(path.string(), 65536));
    const std::string header = "," + start.substr(0, start.find('\n')) + ",";
    const auto has = [&](const char* column) {
      return header.find(std::string(",") + column + ",") != std::string::npos;
    };
    return has("au01") && has("au12") && (has("pitch") || has("frame")) ? 85 : 0;
  }
  std::vector<OptionSpec> options() const override
  {
    return {{"fps", "float", "30", "The video's frame rate: the times are the \"frame\" column (or the row) over it"},
            {"head", "bool", "false",
             "Pitch and Yaw turn the head, read as degrees, pitch down and yaw to the subject's left positive (py-feat "
             "does not document them: check on a known take)"}};
  }

  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const double fps = options.number("fps");
    if (!(fps > 0 && fps <= 1000))
    {
      throw std::invalid_argument(path.string() + ": fps must be in (0, 1000]");
    }
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    CsvReader csv(text, path.string());
    std::vector<std::pair<std::size_t, std::string>> units;
    for (std::size_t c = 0; c < csv.header().size(); ++c)
    {
      if (std::string unit = actionUnitOf(csv.header()[c]); !unit.empty())
      {
        units.emplace_back(c, std::move(unit));
      }
    }
    if (units.empty())
    {
      csv.require("AU01", "a py-feat CSV has its action units as AU01 ... AU43");
    }
    const auto frameColumn = csv.find("frame");
    const bool head = options.flag("head");
    const auto pitch = csv.find("Pitch"), yaw = csv.find("Yaw");

    std::vector<std::vector<float>> values(units.size() + 2);
    std::vector<double> times;
    std::vector<char> found;
    while (csv.next())
    {
      if (csv.rows() > model::limits::maxTakeFrames)
      {
        csv.failLine("more than " + std::to_string(model::limits::maxTakeFrames) + " frames");
      }
      const double frame = frameColumn ? csv.number(*frameColumn, 1e9) : static_cast<double>(csv.rows() - 1);
      const double t = frame / fps;
      if (!times.empty() && !(t > times.back()))
      {
        csv.fail(*frameColumn, "the frame goes back or repeats: " + std::string(csv.field(*frameColumn)) +
                                 " after the previous row's");
      }
      times.push_back(t);
      bool face = true;
      for (std::size_t u = 0; u < units.size(); ++u)
      {
        const auto value = csv.numberOrMissing(units[u].first);
        face = face && value.has_value();
        values[u].push_back(value ? static_cast<float>(std::clamp(*value, 0.0, 1.0)) : 0.0f);
      }
      const auto p = head && pitch ? csv.numberOrMissing(*pitch) : std::optional<double>(0.0);
      const auto y = head && yaw ? csv.numberOrMissing(*yaw) : std::optional<double>(0.0);
      // Degrees: beyond a full turn either way is no head angle.
      if (p && std::fabs(*p) > 360)
      {
        csv.fail(*pitch, "expected degrees in [-360, 360], got " + std::string(csv.field(*pitch)));
      }
      if (y && std::fabs(*y) > 360)
      {
        csv.fail(*yaw, "expected degrees in [-360, 360], got " + std::string(csv.field(*yaw)));
      }
      values[units.size()].push_back(static_cast<float>(p.value_or(0.0)));
      values[units.size() + 1].push_back(static_cast<float>(y.value_or(0.0)));
      found.push_back(face ? 1 : 0);
    }
    const auto first = std::find(found.begin(), found.end(), 1);
    if (first == found.end())
    {
      throw model::FileFormatError(path.string() +
                                   ": no frame with a face (every row's action units are empty or nan)");
    }
    TakeResult result;
    std::size_t held = 0;
    std::size_t source = static_cast<std::size_t>(first - found.begin());
    for (std::size_t f = 0; f < times.size(); ++f)
    {
      if (found[f] != 0)
      {
        source = f;
        continue;
      }
      ++held;
      for (std::vector<float>& column : values)
      {
        column[f] = column[source];
      }
    }
    if (held > 0)
    {
      result.warnings.push_back(path.string() + ": " + model::countOf(held, "frame") + " without a face held");
    }
    model::Take& take = result.take;
    take.times = std::move(times);
    take.fps = fps;
    for (std::size_t u = 0; u < units.size(); ++u)
    {
      take.channels.push_back({"facs", units[u].second, std::move(values[u])});
    }
    if (head)
    {
      take.channels.push_back({"", "head_x", std::move(values[units.size()])});
      take.channels.push_back({"", "head_y", std::move(values[units.size() + 1])});
    }
    return result;
  }
};

} // namespace

std::unique_ptr<ClipImporter> makePyFeatImporter()
{
  return std::make_unique<PyFeatImporter>();
}

} // namespace mien::plugin
