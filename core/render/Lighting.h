#pragma once
// Light presets: where the lights of the three-point kit (key, fill, rim) stand. Every view uses
// `studio`; datasets draw one per item from a list (`mien dataset --lights`), so that a
// recogniser trained on them does not learn one lighting.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

class vtkRenderer;

namespace mien::render
{

enum class LightPreset
{
  studio, // key above and to the viewer's left, a cool fill from the right, a rim from behind
  left,   // key from the viewer's left, low: strong modelling
  right,  // the same from the right
  top,    // key from overhead: eye sockets and the under-nose in shadow
  soft,   // key and fill nearly equal: flat, overcast light
};

std::optional<LightPreset> lightPresetFromName(std::string_view name);
std::string lightPresetName(LightPreset preset);
// "studio, left, right, top, soft": for help texts and messages.
std::string lightPresetNames();

// One light of a kit, relative to the camera (degrees: azimuth to the viewer's right).
struct KitLight
{
  const char* role; // "key", "fill" or "rim"
  double elevation;
  double azimuth;
  double intensity;
  std::array<double, 3> colour;
};

// The preset's key, fill and rim lights, in that order.
std::vector<KitLight> threePointKit(LightPreset preset);

// Replaces the renderer's lights with the preset's kit (camera lights: they follow the camera).
void applyLightPreset(vtkRenderer* renderer, LightPreset preset);

} // namespace mien::render
