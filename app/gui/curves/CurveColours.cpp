#include "gui/curves/CurveColours.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace mien::gui
{

namespace
{

// Bright on a dark background and far apart in hue or lightness: no two can be confused at
// a glance, which matters more than having many.
const std::array<QColor, 10> palette = {
  QColor(0xe8, 0x5d, 0x5d), // red
  QColor(0x6c, 0xc0, 0x4a), // green
  QColor(0x4f, 0x84, 0xe8), // blue
  QColor(0xe8, 0xcc, 0x48), // yellow
  QColor(0xb4, 0x6c, 0xe8), // violet
  QColor(0x40, 0xc8, 0xd8), // cyan
  QColor(0xf0, 0x7a, 0xb4), // pink
  QColor(0xf0, 0x8a, 0x3c), // orange
  QColor(0xd4, 0xd4, 0xd4), // light grey
  QColor(0xb8, 0x8c, 0x5c), // brown
};

std::size_t preferredSlot(const std::string& primitive)
{
  // FNV-1a: std::hash may differ between library versions; this never does.
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : primitive)
  {
    hash = (hash ^ c) * 16777619u;
  }
  return hash % palette.size();
}

} // namespace

QColor automaticCurveColour(const std::string& primitive)
{
  return palette[preferredSlot(primitive)];
}

std::map<std::string, QColor> automaticCurveColours(std::vector<std::string> primitives)
{
  std::sort(primitives.begin(), primitives.end());
  primitives.erase(std::unique(primitives.begin(), primitives.end()), primitives.end());
  std::array<bool, palette.size()> taken{};
  std::size_t used = 0;
  std::map<std::string, QColor> colours;
  for (const std::string& name : primitives)
  {
    std::size_t slot = preferredSlot(name);
    if (used < palette.size())
    {
      while (taken[slot])
      {
        slot = (slot + 1) % palette.size();
      }
      taken[slot] = true;
      ++used;
    }
    colours[name] = palette[slot];
  }
  return colours;
}

} // namespace mien::gui
