#pragma once
// Light presets: where the key light of the three-point kit stands. Every view uses `studio`;
// datasets draw one per item from a list (`mien dataset --lights`), so that a recogniser trained
// on them does not learn one lighting.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

class vtkRenderer;

namespace mien::render
{

enum class LightPreset
{
  studio, // key light above and slightly to the side (VTK's light kit, Mien's default look)
  left,   // key from the viewer's left, low: strong modelling
  right,  // the same from the right
  top,    // key from overhead: eye sockets and the under-nose in shadow
  soft,   // key and fill nearly equal: flat, overcast light
};

std::optional<LightPreset> lightPresetFromName(std::string_view name);
std::string lightPresetName(LightPreset preset);
// "studio, left, right, top, soft": for help texts and messages.
std::string lightPresetNames();

// Replaces the renderer's lights with the preset's kit (the lights follow the camera).
void applyLightPreset(vtkRenderer* renderer, LightPreset preset);

} // namespace mien::render
