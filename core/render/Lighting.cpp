#include "render/Lighting.h"

#include <vtkLightKit.h>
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

void applyLightPreset(vtkRenderer* renderer, LightPreset preset)
{
  renderer->RemoveAllLights();
  auto kit = vtkSmartPointer<vtkLightKit>::New();
  kit->SetKeyLightIntensity(0.9);
  kit->SetKeyToFillRatio(2.5);
  kit->SetKeyToBackRatio(3.0);
  // Angles are the kit's (degrees, relative to the camera: azimuth to the viewer's right).
  switch (preset)
  {
    case LightPreset::studio: break; // the kit's own angles: elevation 50, azimuth 10
    case LightPreset::left: kit->SetKeyLightAngle(20, -70); break;
    case LightPreset::right: kit->SetKeyLightAngle(20, 70); break;
    case LightPreset::top: kit->SetKeyLightAngle(85, 0); break;
    case LightPreset::soft: kit->SetKeyToFillRatio(1.2); break;
  }
  kit->AddLightsToRenderer(renderer);
}

} // namespace mien::render
