#include "render/Lighting.h"

#include <vtkLight.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <array>
#include <utility>

namespace mien::render
{
namespace
{

constexpr std::array<std::pair<LightPreset, const char*>, 5> names = {{
  {LightPreset::studio, "studio"},
  {LightPreset::left, "left"},
  {LightPreset::right, "right"},
  {LightPreset::top, "top"},
  {LightPreset::soft, "soft"},
}};

} // namespace

std::optional<LightPreset> lightPresetFromName(std::string_view name)
{
  for (const auto& [preset, text] : names)
  {
    if (name == text)
    {
      return preset;
    }
  }
  return std::nullopt;
}

std::string lightPresetName(LightPreset preset)
{
  for (const auto& [p, text] : names)
  {
    if (p == preset)
    {
      return text;
    }
  }
  return "studio";
}

std::string lightPresetNames()
{
  std::string list;
  for (const auto& [preset, text] : names)
  {
    list += (list.empty() ? "" : ", ") + std::string(text);
  }
  return list;
}

std::vector<KitLight> threePointKit(LightPreset preset)
{
  // Angles are relative to the camera (degrees; azimuth to the viewer's right, elevation up).
  // The key is warm and from the upper left, the fill cool, low and from the other side, the
  // rim behind the head and above it, so the silhouette catches a bright edge; no headlight,
  // which lights every surface facing the viewer alike and flattens the forms.
  KitLight key{"key", 32, -40, 1.2, {1.0, 0.98, 0.95}};
  KitLight fill{"fill", 5, 58, 0.28, {0.82, 0.89, 1.0}};
  KitLight rim{"rim", 30, 150, 0.9, {0.95, 0.97, 1.0}};
  switch (preset)
  {
    case LightPreset::studio: break;
    case LightPreset::left:
      key.elevation = 20;
      key.azimuth = -70;
      break;
    case LightPreset::right:
      key.elevation = 20;
      key.azimuth = 70;
      fill.azimuth = -55;
      rim.azimuth = -155;
      break;
    case LightPreset::top:
      key.elevation = 85;
      key.azimuth = 0;
      break;
    case LightPreset::soft:
      key.intensity = 0.75;
      fill.intensity = 0.62;
      rim.intensity = 0.45;
      break;
  }
  return {key, fill, rim};
}

void applyLightPreset(vtkRenderer* renderer, LightPreset preset)
{
  renderer->RemoveAllLights();
  renderer->AutomaticLightCreationOff();
  for (const KitLight& k : threePointKit(preset))
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToCameraLight(); // they follow the camera, in the window too
    light->SetPositional(false);
    light->SetDirectionAngle(k.elevation, k.azimuth);
    light->SetIntensity(k.intensity);
    light->SetColor(k.colour[0], k.colour[1], k.colour[2]);
    renderer->AddLight(light);
  }
}

} // namespace mien::render
