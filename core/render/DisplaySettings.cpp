#include "render/DisplaySettings.h"

#include <array>
#include <string>
#include <utility>

namespace mien::render
{
namespace
{
constexpr std::array<std::pair<DisplayMode, const char*>, 6> names{{
  {DisplayMode::Smooth, "smooth"},
  {DisplayMode::Flat, "flat"},
  {DisplayMode::Wireframe, "wireframe"},
  {DisplayMode::WireframeXray, "wireframe-xray"},
  {DisplayMode::Points, "points"},
  {DisplayMode::Comic, "comic"},
}};
}

std::optional<DisplayMode> displayModeFromName(std::string_view name)
{
  for (const auto& [mode, text] : names)
  {
    if (name == text)
    {
      return mode;
    }
  }
  return std::nullopt;
}

std::string displayModeNames()
{
  std::string list;
  for (size_t i = 0; i < names.size(); ++i)
  {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i].second);
  }
  return list;
}

const char* displayModeName(DisplayMode mode)
{
  for (const auto& [m, text] : names)
  {
    if (m == mode)
    {
      return text;
    }
  }
  return "smooth";
}

} // namespace mien::render
