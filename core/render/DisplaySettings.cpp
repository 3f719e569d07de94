#include "render/DisplaySettings.h"

#include <array>
#include <utility>

namespace mien::render
{
namespace
{
constexpr std::array<std::pair<DisplayMode, const char*>, 5> names{{
  {DisplayMode::Smooth, "smooth"},
  {DisplayMode::Flat, "flat"},
  {DisplayMode::Wireframe, "wireframe"},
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
