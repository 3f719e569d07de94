#pragma once
// Camera presets that frame the whole head.

#include <optional>
#include <string_view>

class vtkRenderer;

namespace mien::render
{

enum class CameraPreset
{
  Front,
  Left,  // looking at the face's left side (from +x)
  Right, // from -x
  ThreeQuarter,
  Top,
};

std::optional<CameraPreset> cameraPresetFromName(std::string_view name);
// Places the renderer's camera for the preset and frames everything visible in it. The face
// looks along +z with +y up.
void applyCameraPreset(vtkRenderer* renderer, CameraPreset preset);

} // namespace mien::render
