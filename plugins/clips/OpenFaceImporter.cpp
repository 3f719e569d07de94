// OpenFace 2.x FeatureExtraction CSV: "frame, face_id, timestamp, confidence, success", gaze and
// head pose in radians, landmarks, then the action units' intensities "AU01_r" ... "AU45_r" (0-5)
// and presences "AU01_c" .... Some builds write every name after a space: names are trimmed.

#include "clips/ClipImporters.h"
#include "clips/CsvReader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace mien::plugin
{
namespace
{

constexpr double degrees = 180.0 / std::numbers::pi;
// Radians: a cell beyond this is no angle.
constexpr double maxAngle = 1000;

std::string shortNumber(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

// "AU01_r" -> "AU1"; empty for any other column.
std::string actionUnitOf(const std::string& column)
{
  const std::string lower = lowerCase(column);
  if (lower.size() < 6 || lower.compare(0, 2, "au") != 0 || lower.compare(lower.size() - 2, 2, "_r") != 0)
  {
    return {};
  }
  const std::string digits = lower.substr(2, lower.size() - 4);
  if (digits.empty() || digits.size() > 2 || !std::all_of(digits.begin(), digits.end(), ::isdigit))
  {
    return {};
  }
  return "AU" + std::to_string(std::stoi(digits));
}

class OpenFaceImporter final : public ClipImporter
{
public:
  std::string name() const override { return "openface"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  int score(const std::filesystem::path& path) const override
  {
    if (extensionScore(path, extensions()) == 0)
    {
      return 0;
    }
    const std::string start = lowerCase(fileStart(path.string(), 65536));
    const std::string header = start.substr(0, start.find('\n'));
    const bool tracking = header.find("confidence") != std::string::npos && header.find("success") != std::string::npos;
    return tracking && header.find("au") != std::string::npos && header.find("_r") != std::string::npos ? 90 : 0;
  }
  std::vector<OptionSpec> options() const override
  {
    return {{"min_confidence", "float", "0.75", "Frames tracked with less confidence (or success = 0) are held"},
            {"neutral", "bool", "false",
             "Subtract each action unit's smallest intensity over the tracked frames (the take's neutral face)"},
            {"gaze", "bool", "true", "gaze_angle_x/y (radians) turn both eyes"},
            {"head", "bool", "true", "pose_Rx/Ry (radians) turn the head"},
            {"face", "int", "0", "The face_id to read when the file tracks several faces"}};
  }

  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    CsvReader csv(text, path.string());
    const std::string why = "an OpenFace FeatureExtraction CSV has timestamp, confidence, success and AUxx_r";
    const std::size_t timestamp = csv.require("timestamp", why);
    const std::size_t confidence = csv.require("confidence", why);
    const std::size_t success = csv.require("success", why);
    const auto faceId = csv.find("face_id");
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
      csv.require("AU01_r", why);
    }
    const bool gaze = options.flag("gaze");
    const bool head = options.flag("head");
    const auto gazeX = csv.find("gaze_angle_x"), gazeY = csv.find("gaze_angle_y");
    const auto poseX = csv.find("pose_Rx"), poseY = csv.find("pose_Ry");
    const double minConfidence = options.number("min_confidence");
    const long long wantedFace = options.integer("face");

    // Columns: the units, then the eyes (x, y) and the head (x, y), in degrees.
    const std::size_t angles = units.size();
    std::vector<std::vector<float>> values(units.size() + 4);
    std::vector<double> times;
    std::vector<char> tracked;
    while (csv.next())
    {
      if (csv.rows() > model::limits::maxTakeFrames)
      {
        csv.failLine("more than " + std::to_string(model::limits::maxTakeFrames) + " frames");
      }
      if (faceId && csv.number(*faceId) != static_cast<double>(wantedFace))
      {
        continue;
      }
      const double t = csv.number(timestamp, 1e7); // seconds: 115 days
      if (!times.empty() && !(t > times.back()))
      {
        csv.fail(timestamp, "the timestamp goes back or repeats: " + std::string(csv.field(timestamp)) +
                              " after the previous row's");
      }
      times.push_back(t);
      const double s = csv.number(success);
      if (s != 0 && s != 1)
      {
        csv.fail(success, "expected 0 or 1, got " + std::string(csv.field(success)));
      }
      const double c = csv.number(confidence);
      tracked.push_back(s == 1 && c >= minConfidence ? 1 : 0);
      for (std::size_t u = 0; u < units.size(); ++u)
      {
        const double intensity = csv.number(units[u].first);
        values[u].push_back(static_cast<float>(std::clamp(intensity / 5.0, 0.0, 1.0)));
      }
      // OpenFace's camera axes are x right (the subject's left), y down, z away from the camera.
      // The gaze angle x is towards the image's right, the subject's left: the rig's eye y (+ to
      // the face's left); the angle y is down: the rig's eye x (+ down). The head's pitch is the
      // rig's head x; its yaw about the camera's downward y is the rig's head y with the sign
      // turned (docs/vocabularies.md).
      values[angles + 0].push_back(gaze && gazeY ? static_cast<float>(csv.number(*gazeY, maxAngle) * degrees) : 0.0f);
      values[angles + 1].push_back(gaze && gazeX ? static_cast<float>(csv.number(*gazeX, maxAngle) * degrees) : 0.0f);
      values[angles + 2].push_back(head && poseX ? static_cast<float>(csv.number(*poseX, maxAngle) * degrees) : 0.0f);
      values[angles + 3].push_back(head && poseY ? static_cast<float>(-csv.number(*poseY, maxAngle) * degrees) : 0.0f);
    }
    if (times.empty())
    {
      throw model::FileFormatError(path.string() + ": no frames" +
                                   (faceId ? " of face_id " + std::to_string(wantedFace) : std::string()) +
                                   " after the header");
    }
    const auto firstTracked = std::find(tracked.begin(), tracked.end(), 1);
    if (firstTracked == tracked.end())
    {
      throw model::FileFormatError(path.string() + ": no frame is tracked (success = 1 and confidence at least " +
                                   shortNumber(minConfidence) + ")");
    }

    TakeResult result;
    // An untracked frame holds the last tracked one (the first tracked one before it).
    std::size_t held = 0;
    std::size_t source = static_cast<std::size_t>(firstTracked - tracked.begin());
    for (std::size_t f = 0; f < times.size(); ++f)
    {
      if (tracked[f] != 0)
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
      result.warnings.push_back(path.string() + ": " + model::countOf(held, "frame") +
                                " held (success = 0 or confidence below " + shortNumber(minConfidence) + ")");
    }
    if (options.flag("neutral"))
    {
      for (std::size_t u = 0; u < units.size(); ++u)
      {
        const float rest = *std::min_element(values[u].begin(), values[u].end());
        for (float& v : values[u])
        {
          v -= rest;
        }
      }
    }

    model::Take& take = result.take;
    take.times = std::move(times);
    take.fps = model::frameRateOf(take.times);
    for (std::size_t u = 0; u < units.size(); ++u)
    {
      take.channels.push_back({"facs", units[u].second, std::move(values[u])});
    }
    take.channels.push_back({"", "left_eye_x", values[angles + 0]});
    take.channels.push_back({"", "right_eye_x", std::move(values[angles + 0])});
    take.channels.push_back({"", "left_eye_y", values[angles + 1]});
    take.channels.push_back({"", "right_eye_y", std::move(values[angles + 1])});
    take.channels.push_back({"", "head_x", std::move(values[angles + 2])});
    take.channels.push_back({"", "head_y", std::move(values[angles + 3])});
    return result;
  }
};

} // namespace

std::unique_ptr<ClipImporter> makeOpenFaceImporter()
{
  return std::make_unique<OpenFaceImporter>();
}

} // namespace mien::plugin
