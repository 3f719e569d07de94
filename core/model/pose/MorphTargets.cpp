#include "model/pose/MorphTargets.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mien::model
{

void addMorphTargets(const Face& face, const MorphWeights& weights, PosedFace& posed)
{
  if (weights.empty())
  {
    return;
  }
  for (const auto& [name, weight] : weights)
  {
    const MorphTarget* target = nullptr;
    for (const MorphTarget& t : face.morphTargets)
    {
      target = t.name == name ? &t : target;
    }
    if (target == nullptr)
    {
      std::string known;
      for (const MorphTarget& t : face.morphTargets)
      {
        known += (known.empty() ? "" : ", ") + t.name;
      }
      throw std::invalid_argument("no morph target \"" + name + "\" (" +
                                  (known.empty() ? "the face has none" : "the face has: " + known) + ")");
    }
    if (!std::isfinite(weight))
    {
      throw std::invalid_argument("morph target \"" + name + "\": the weight is not a finite number");
    }
    if (target->deltas.cols() != posed.positions.cols())
    {
      throw std::invalid_argument("morph target \"" + name + "\" does not match the skin's vertex count");
    }
    posed.positions += weight * target->deltas;
  }
  face.mesh.computeVertexNormals(posed.positions, posed.normals);
}

std::pair<std::string, float> parseMorphWeight(const std::string& text)
{
  const size_t equals = text.rfind('=');
  if (equals == std::string::npos)
  {
    return {text, 1.0f};
  }
  const std::string value = text.substr(equals + 1);
  float weight = 0.0f;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), weight);
  if (equals == 0 || value.empty() || error != std::errc() || end != value.data() + value.size() ||
      !std::isfinite(weight))
  {
    throw std::invalid_argument("--morph expects NAME or NAME=WEIGHT, got \"" + text + "\"");
  }
  return {text.substr(0, equals), weight};
}

} // namespace mien::model
