#include "model/vocabulary/LayerRefinement.h"

#include "model/base/JsonReader.h"
#include "model/base/JsonText.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace mien::model
{

namespace
{

using Json = nlohmann::ordered_json;

// One line of JSON with a blank after each ':' and ',', as the resources are written.
std::string oneLine(const Json& value)
{
  if (value.is_object())
  {
    std::string out = "{";
    for (auto it = value.begin(); it != value.end(); ++it)
    {
      out += (it == value.begin() ? "" : ", ") + Json(it.key()).dump() + ": " + oneLine(it.value());
    }
    return out + "}";
  }
  if (value.is_array())
  {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i)
    {
      out += (i == 0 ? "" : ", ") + oneLine(value[i]);
    }
    return out + "]";
  }
  return value.dump();
}

// Five significant digits: what a fit can tell, and a file that reads.
float rounded(float value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.5g", static_cast<double>(value));
  return std::strtof(text, nullptr);
}

} // namespace

std::string layerText(const Json& root)
{
  std::string out = "{\n";
  for (auto it = root.begin(); it != root.end(); ++it)
  {
    out += "  " + Json(it.key()).dump() + ": ";
    if (it.key() == "units" && it.value().is_array())
    {
      out += "[\n";
      for (std::size_t i = 0; i < it.value().size(); ++i)
      {
        out += "    " + oneLine(it.value()[i]) + (i + 1 < it.value().size() ? ",\n" : "\n");
      }
      out += "  ]";
    }
    else
    {
      out += oneLine(it.value());
    }
    out += std::next(it) == root.end() ? "\n" : ",\n";
  }
  return out + "}\n";
}

LayerRefinement::LayerRefinement(const std::string& text, const std::string& source, const PrimitiveSet& primitives,
                                 const Vocabulary* base, std::vector<std::string>* missing)
  : root_(parseJsonText(text, source))
  , primitives_(primitives)
  , base_(base)
  , missing_(missing)
  , layer_(parseVocabulary(text, source, primitives, base, missing))
{
}

const Json* LayerRefinement::entry(const std::string& unit) const
{
  for (const Json& u : root_.at("units"))
  {
    if (u.at("name") == unit)
    {
      return &u;
    }
  }
  return nullptr;
}

bool LayerRefinement::refinable(const std::string& unit, std::string& why) const
{
  const Json* found = entry(unit);
  if (found == nullptr)
  {
    if (const auto side = layer_.find(unit))
    {
      throw std::invalid_argument(unit + ": one side of \"" + layer_[*side].bilateral + "\" in the layer \"" +
                                  layer_.name() + "\"; refining a unit's sides is not supported");
    }
    std::string names;
    for (const Json& u : root_.at("units"))
    {
      names += (names.empty() ? "" : ", ") + u.at("name").get<std::string>();
    }
    throw std::invalid_argument(unit + ": not a unit of the layer \"" + layer_.name() + "\" (its units: " + names +
                                ")");
  }
  if (found->contains("left") || found->contains("right"))
  {
    throw std::invalid_argument(unit + ": a unit with sides in the layer \"" + layer_.name() +
                                "\"; refining a unit with sides is not supported");
  }
  if (found->contains("unsupported"))
  {
    why = (*found)["unsupported"].get<std::string>();
    return false;
  }
  return true;
}

std::string LayerRefinement::refined(const std::vector<RefinedUnit>& units, const std::string& note,
                                     const std::string& target) const
{
  Json root = root_;
  for (const RefinedUnit& unit : units)
  {
    std::string why;
    if (!refinable(unit.name, why))
    {
      continue;
    }
    if (unit.pose.size() != static_cast<std::size_t>(primitives_.size()))
    {
      throw std::invalid_argument(unit.name + ": a pose of " + std::to_string(unit.pose.size()) + " values for " +
                                  std::to_string(primitives_.size()) + " primitives");
    }
    Json weights = Json::object();
    for (int p = 0; p < primitives_.size(); ++p)
    {
      const PrimitiveInfo& primitive = primitives_[p];
      const float change = unit.pose[static_cast<std::size_t>(p)] - primitive.defaultValue;
      if (std::fabs(change) > keepShare * std::fabs(primitive.usualMax - primitive.usualMin))
      {
        weights[primitive.name] = jsonFloat(rounded(change));
      }
    }
    if (weights.empty())
    {
      throw std::invalid_argument(unit.name + ": the shape is the rest pose (the fit moves no primitive)");
    }
    for (Json& u : root["units"])
    {
      if (u["name"] == unit.name)
      {
        u.erase("units");
        u.erase("primitives");
        u["primitives"] = std::move(weights);
        break;
      }
    }
  }
  if (!note.empty())
  {
    root["description"] = (root.contains("description") ? root["description"].get<std::string>() + " " : "") + note;
  }
  const std::string text = layerText(root);
  parseVocabulary(text, target, primitives_, base_, missing_); // what is written reads back
  return text;
}

} // namespace mien::model
