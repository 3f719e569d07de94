// The head's named parameters: their table, the text form users give them in, and the
// character (age, build, masculinity) folded into the proportions.
#include "model/generator/HeadGenerator.h"

#include "model/base/Strings.h"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mien::model
{

namespace
{

// The ranges are those the generator is tested at (HeadGenerator.EveryParameterAtEachExtreme...):
// beyond them the generator is not held to that (at a face width of 0.9 the closing upper lid's
// outer corner crosses the eye's lining in Blink).
constexpr std::array<HeadParameterInfo, 13> table{{
  {"age", &HeadParameters::age, -1.0f, 1.0f,
   "-1 about twenty, 1 about seventy-five: the nose longer and wider, the lips thinner, the cheeks' fat lower "
   "(jowls), the eyes deeper set"},
  {"build", &HeadParameters::build, -1.0f, 1.0f,
   "-1 lean, 1 heavy: the face, jaw and neck wider, the cheeks fuller, a fuller chin"},
  {"masculinity", &HeadParameters::masculinity, -1.0f, 1.0f,
   "-1 feminine-typical, 1 masculine-typical: the brow ridge, jaw, chin, nose and neck, the lips' fullness"},
  {"size", &HeadParameters::size, 0.8f, 1.25f, "overall scale (1: about 230 mm from the crown to the chin)"},
  {"face_width", &HeadParameters::faceWidth, 0.92f, 1.15f, "width at the cheekbones"},
  {"jaw_width", &HeadParameters::jawWidth, 0.85f, 1.2f, "width at the jaw's angles"},
  {"chin_length", &HeadParameters::chinLength, 0.85f, 1.2f, "mouth line to chin"},
  {"nose_length", &HeadParameters::noseLength, 0.85f, 1.2f, "bridge to tip, and how far the tip projects"},
  {"nose_width", &HeadParameters::noseWidth, 0.85f, 1.3f, "the nostrils' wings"},
  {"lip_fullness", &HeadParameters::lipFullness, 0.7f, 1.4f, "the lips' volume"},
  {"eye_spacing", &HeadParameters::eyeSpacing, 0.94f, 1.06f, "distance between the eyes"},
  {"eye_size", &HeadParameters::eyeSize, 0.9f, 1.1f, "the eyeballs and the eye openings"},
  {"hair_length", &HeadParameters::hairLength, 0.0f, 1.0f,
   "0 the short cut, 1 a bob to the jaw: the hair hangs past the hairline at the sides and back, over the ears"},
}};

std::string names()
{
  std::string out;
  for (const HeadParameterInfo& info : table)
  {
    out += std::string(out.empty() ? "" : ", ") + std::string(info.name);
  }
  return out + ", triangles";
}

std::string trimmed(std::string_view s)
{
  const size_t begin = s.find_first_not_of(" \t");
  const size_t end = s.find_last_not_of(" \t");
  return begin == s.npos ? std::string() : std::string(s.substr(begin, end - begin + 1));
}

double number(const std::string& item, const std::string& text)
{
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
  {
    throw std::invalid_argument("head parameter '" + item + "': '" + text + "' is not a number");
  }
  return value;
}

void applyItem(const std::string& item, HeadParameters& p)
{
  const size_t equals = item.find('=');
  if (equals == std::string::npos)
  {
    throw std::invalid_argument("head parameter '" + item + "': expected NAME=VALUE (names: " + names() + ")");
  }
  const std::string name = toLower(trimmed(std::string_view(item).substr(0, equals)));
  const double value = number(item, trimmed(std::string_view(item).substr(equals + 1)));
  if (name == "triangles")
  {
    if (value != std::floor(value) || value < minHeadTriangles || value > maxHeadTriangles)
    {
      throw std::invalid_argument("head parameter '" + item + "': triangles is a whole number from " +
                                  std::to_string(minHeadTriangles) + " to " + std::to_string(maxHeadTriangles));
    }
    p.triangles = static_cast<int>(value);
    return;
  }
  for (const HeadParameterInfo& info : table)
  {
    if (info.name == name)
    {
      if (value < info.low || value > info.high)
      {
        std::ostringstream range;
        range << info.low << " to " << info.high;
        throw std::invalid_argument("head parameter '" + item + "': " + name + " is from " + range.str());
      }
      p.*info.field = static_cast<float>(value);
      return;
    }
  }
  throw std::invalid_argument("head parameter '" + item + "': no parameter '" + name + "' (names: " + names() + ")");
}

} // namespace

std::span<const HeadParameterInfo> headParameterTable()
{
  return table;
}

HeadParameters parseHeadParameters(const std::vector<std::string>& assignments, HeadParameters base)
{
  for (const std::string& assignment : assignments)
  {
    std::stringstream items(assignment);
    std::string item;
    while (std::getline(items, item, ','))
    {
      if (!trimmed(item).empty())
      {
        applyItem(trimmed(item), base);
      }
    }
  }
  return base;
}

HeadParameters resolvedHeadParameters(const HeadParameters& parameters)
{
  HeadParameters p = parameters;
  const float a = parameters.age;
  const float b = parameters.build;
  const float m = parameters.masculinity;
  // Noses and ears go on growing with age, lips thin; heavier faces are wider at the cheeks and
  // more at the jaw; masculine-typical faces are a little larger, with a longer chin, a wider jaw
  // and nose and thinner lips. The factors are a few per cent: within what faces show, and each
  // extreme stays within the proportions' own tested ranges.
  p.size *= 1.0f + 0.03f * m;
  // A lean face is narrower by half what a heavy one is wider: the skull and jaw stay, only the
  // fat over them goes (and narrower still, with the feminine-typical jaw, the mouth's lining
  // crossed the skin at its corners in Sadness and Fear).
  const float widen = b > 0 ? b : 0.5f * b;
  p.faceWidth *= (1.0f + 0.06f * widen) * (1.0f + 0.02f * m);
  p.jawWidth *= (1.0f + 0.08f * widen) * (1.0f + 0.07f * m);
  p.chinLength *= (1.0f + 0.03f * a) * (1.0f + 0.07f * m);
  p.noseLength *= (1.0f + 0.07f * a) * (1.0f + 0.05f * m);
  p.noseWidth *= (1.0f + 0.06f * a) * (1.0f + 0.04f * b) * (1.0f + 0.06f * m);
  p.lipFullness *= (1.0f - 0.18f * a) * (1.0f + 0.05f * b) * (1.0f - 0.12f * m);
  p.eyeSize *= (1.0f - 0.03f * a) * (1.0f - 0.03f * m);
  return p;
}

std::string describeHeadParameters(const HeadParameters& parameters)
{
  const HeadParameters defaults;
  std::ostringstream out;
  for (const HeadParameterInfo& info : table)
  {
    if (parameters.*info.field != defaults.*info.field)
    {
      out << (out.tellp() > 0 ? ", " : "") << info.name << '=' << parameters.*info.field;
    }
  }
  if (parameters.triangles != defaults.triangles)
  {
    out << (out.tellp() > 0 ? ", " : "") << "triangles=" << parameters.triangles;
  }
  return out.str();
}

} // namespace mien::model
