#include "render/Camera.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <array>
#include <cmath>
#include <utility>

namespace mien::render
{

std::optional<CameraPreset> cameraPresetFromName(std::string_view name)
{
  constexpr std::array<std::pair<CameraPreset, std::string_view>, 5> names{{
    {CameraPreset::Front, "front"},
    {CameraPreset::Left, "left"},
    {CameraPreset::Right, "right"},
    {CameraPreset::ThreeQuarter, "three-quarter"},
    {CameraPreset::Top, "top"},
  }};
  for (const auto& [preset, text] : names)
  {
    if (name == text)
    {
      return preset;
    }
  }
  return std::nullopt;
}

void applyCameraPreset(vtkRenderer* renderer, CameraPreset preset)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  const double centre[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2};
  double direction[3] = {0, 0, 1}; // from the focal point towards the camera
  double up[3] = {0, 1, 0};
  switch (preset)
  {
    case CameraPreset::Front: break;
    case CameraPreset::Left: direction[0] = 1, direction[2] = 0; break;
    case CameraPreset::Right: direction[0] = -1, direction[2] = 0; break;
    case CameraPreset::ThreeQuarter:
      direction[0] = std::sin(0.6), direction[1] = 0.15, direction[2] = std::cos(0.6);
      break;
    case CameraPreset::Top:
      direction[0] = 0, direction[1] = 1, direction[2] = 0;
      up[1] = 0, up[2] = -1;
      break;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(up);
  camera->SetViewAngle(30);
  renderer->ResetCamera(bounds);
  camera->Zoom(1.15);
  renderer->ResetCameraClippingRange();
}

} // namespace mien::render
