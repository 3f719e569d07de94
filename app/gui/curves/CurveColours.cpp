#include "CurveColours.h"

#include <cmath>
#include <cstdint>

namespace mien::gui
{

QColor automaticCurveColour(const std::string& primitive)
{
  // FNV-1a: std::hash may differ between library versions; this never does.
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : primitive)
  {
    hash = (hash ^ c) * 16777619u;
  }
  // Golden-ratio steps spread consecutive hash values around the hue circle; saturation and
  // value vary a little too, so two names with close hues still differ.
  const double hue = std::fmod(static_cast<double>(hash) * 0.6180339887498949, 1.0);
  const double saturation = 0.55 + 0.25 * static_cast<double>((hash >> 8) % 4) / 3.0;
  const double value = 0.85 + 0.15 * static_cast<double>((hash >> 16) % 2);
  return QColor::fromHsvF(static_cast<float>(hue), static_cast<float>(saturation),
                          static_cast<float>(value));
}

} // namespace mien::gui
