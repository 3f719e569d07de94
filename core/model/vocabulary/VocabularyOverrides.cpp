#include "model/vocabulary/VocabularyOverrides.h"

#include "model/base/JsonReader.h"

#include <cmath>

namespace mien::model
{

namespace
{

// As in a layer file: a weight beyond this is a typo.
constexpr float maxOverrideWeight = 1000.0f;

} // namespace

const NamedWeights* VocabularyOverrides::find(const std::string& layer, const std::string& unit) const
{
  const auto l = layers.find(layer);
  if (l == layers.end())
  {
    return nullptr;
  }
  const auto u = l->second.find(unit);
  return u == l->second.end() ? nullptr : &u->second;
}

VocabularyOverrides VocabularyOverrides::with(const std::string& layer, const std::string& unit,
                                              const NamedWeights& weights) const
{
  VocabularyOverrides result = *this;
  NamedWeights& kept = result.layers[layer][unit];
  kept.clear();
  for (const auto& [primitive, weight] : weights)
  {
    if (weight != 0.0f)
    {
      kept[primitive] = weight;
    }
  }
  return result;
}

VocabularyOverrides VocabularyOverrides::without(const std::string& layer, const std::string& unit) const
{
  VocabularyOverrides result = *this;
  const auto l = result.layers.find(layer);
  if (l != result.layers.end())
  {
    l->second.erase(unit);
    if (l->second.empty())
    {
      result.layers.erase(l);
    }
  }
  return result;
}

VocabularyOverrides VocabularyOverrides::renamed(const std::string& from, const std::string& to) const
{
  VocabularyOverrides result = *this;
  for (auto& [layer, units] : result.layers)
  {
    for (auto& [unit, weights] : units)
    {
      if (auto node = weights.extract(from))
      {
        node.key() = to;
        weights.insert(std::move(node));
      }
    }
  }
  return result;
}

NamedWeights namedWeights(const VocabularyUnit& unit, const PrimitiveSet& primitives)
{
  NamedWeights named;
  for (const UnitWeight& w : unit.weights)
  {
    if (w.primitive >= 0 && w.primitive < primitives.size())
    {
      named[primitives[w.primitive].name] = w.weight;
    }
  }
  return named;
}

void overrideUnits(Vocabulary& layer, const std::map<std::string, NamedWeights>& units, const PrimitiveSet& primitives,
                   const std::string& sourceName, const std::string& path, std::vector<std::string>* missing)
{
  const JsonReader json(sourceName);
  for (const auto& [unitName, weights] : units)
  {
    const std::string at = childPath(path, unitName);
    const auto index = layer.find(unitName);
    if (!index)
    {
      json.fail(at, "no unit named \"" + unitName + "\" in the layer \"" + layer.name() + "\"");
    }
    const VocabularyUnit& unit = layer[*index];
    if (!unit.supported())
    {
      json.fail(at, "\"" + unitName + "\" is unsupported in \"" + layer.name() + "\" (" + unit.unsupported +
                      "): it has no weights to change");
    }
    std::vector<float> sums(static_cast<size_t>(primitives.size()), 0.0f);
    for (const auto& [primitive, weight] : weights)
    {
      if (!(std::fabs(weight) <= maxOverrideWeight))
      {
        json.fail(childPath(at, primitive), "expected a weight in [-1000, 1000], got " + std::to_string(weight));
      }
      const auto p = primitives.find(primitive);
      if (!p)
      {
        if (missing != nullptr)
        {
          missing->push_back(sourceName + ": " + childPath(at, primitive) + ": the face has no primitive \"" +
                             primitive + "\"; left out");
        }
        continue;
      }
      sums[static_cast<size_t>(*p)] = weight;
    }
    std::vector<UnitWeight> resolved;
    for (size_t p = 0; p < sums.size(); ++p)
    {
      if (sums[p] != 0.0f)
      {
        resolved.push_back({static_cast<int>(p), sums[p]});
      }
    }
    layer.setWeights(*index, std::move(resolved));
  }
}

} // namespace mien::model
