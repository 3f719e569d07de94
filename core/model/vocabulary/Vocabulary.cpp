#include "model/vocabulary/Vocabulary.h"

#include "model/base/JsonReader.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace mien::model
{

namespace
{

using Json = JsonReader::Json;

// An object of any members (its keys are names the caller checks).
void requireObject(const JsonReader& json, const Json& value, const std::string& path)
{
  if (!value.is_object())
  {
    json.expected(path, "an object", value);
  }
}

// A weight beyond this is a typo: no primitive's range is a hundredth of it.
constexpr float maxWeight = 1000.0f;

class VocabularyReader
{
public:
  VocabularyReader(const std::string& source, const PrimitiveSet& primitives, const Vocabulary* base,
                   std::vector<std::string>* missing)
    : json_(source)
    , source_(source)
    , primitives_(primitives)
    , base_(base)
    , missing_(missing)
  {
  }

  // Adds `object`'s {primitive: weight} to `sums` (one value per primitive).
  void addPrimitives(const Json& object, const std::string& path, std::vector<float>& sums) const
  {
    requireObject(json_, object, path);
    for (const auto& [name, weight] : object.items())
    {
      const std::string at = childPath(path, name);
      const float w = json_.numberInRange(weight, at, -maxWeight, maxWeight);
      const auto index = primitives_.find(name);
      if (!index)
      {
        if (missing_ == nullptr)
        {
          json_.fail(at,
                     "no primitive named \"" + name + "\" on this face (a muscle's name, or one of jaw, " +
                       "left_eyelid, right_eyelid, left_eye_x, left_eye_y, right_eye_x, right_eye_y, head_x, head_y)");
        }
        missing_->push_back(source_ + ": " + at + ": the face has no primitive \"" + name + "\"; left out");
        continue;
      }
      sums[static_cast<size_t>(*index)] += w;
    }
  }

  // Adds `object`'s {unit of the base vocabulary: weight} to `sums`.
  void addUnits(const Json& object, const std::string& path, std::vector<float>& sums) const
  {
    requireObject(json_, object, path);
    if (base_ == nullptr)
    {
      json_.fail(path, "units of another vocabulary, but this one names none in \"builds_on\"");
    }
    for (const auto& [name, weight] : object.items())
    {
      const std::string at = childPath(path, name);
      const float w = json_.numberInRange(weight, at, -maxWeight, maxWeight);
      const auto index = base_->find(name);
      if (!index)
      {
        json_.fail(at, "no unit named \"" + name + "\" in \"" + base_->name() + "\"");
      }
      const VocabularyUnit& unit = (*base_)[*index];
      if (!unit.supported())
      {
        json_.fail(at, "\"" + name + "\" is unsupported in \"" + base_->name() + "\" (" + unit.unsupported + ")");
      }
      for (const UnitWeight& uw : unit.weights)
      {
        sums[static_cast<size_t>(uw.primitive)] += w * uw.weight;
      }
    }
  }

  static std::vector<UnitWeight> weightsOf(const std::vector<float>& sums)
  {
    std::vector<UnitWeight> weights;
    for (size_t i = 0; i < sums.size(); ++i)
    {
      if (sums[i] != 0.0f)
      {
        weights.push_back({static_cast<int>(i), sums[i]});
      }
    }
    return weights;
  }

  const JsonReader json_;
  std::string source_;
  const PrimitiveSet& primitives_;
  const Vocabulary* base_;
  std::vector<std::string>* missing_;
};

// "AU12" -> 12, "AU12L" -> 12; nullopt for any other name.
std::optional<int> actionUnitNumber(const std::string& name)
{
  if (name.size() < 3 || name.compare(0, 2, "AU") != 0)
  {
    return std::nullopt;
  }
  size_t end = name.size();
  if (name.back() == 'L' || name.back() == 'R')
  {
    --end;
  }
  int number = 0;
  for (size_t i = 2; i < end; ++i)
  {
    if (name[i] < '0' || name[i] > '9' || i > 4)
    {
      return std::nullopt;
    }
    number = number * 10 + (name[i] - '0');
  }
  return end > 2 ? std::optional<int>(number) : std::nullopt;
}

} // namespace

std::optional<int> Vocabulary::find(const std::string& unit) const
{
  for (size_t i = 0; i < units_.size(); ++i)
  {
    if (units_[i].name == unit)
    {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

PrimitiveValues Vocabulary::evaluate(std::span<const float> unitValues, PrimitiveValues base) const
{
  base.resize(rest_.size(), 0.0f);
  std::vector<char> moved(base.size(), 0);
  const size_t count = std::min(unitValues.size(), units_.size());
  for (size_t u = 0; u < count; ++u)
  {
    const float value = unitValues[u];
    if (value == 0.0f)
    {
      continue;
    }
    for (const UnitWeight& w : units_[u].weights)
    {
      base[static_cast<size_t>(w.primitive)] += value * w.weight;
      moved[static_cast<size_t>(w.primitive)] = 1;
    }
  }
  for (size_t p = 0; p < base.size(); ++p)
  {
    if (moved[p] != 0)
    {
      base[p] = std::clamp(base[p], low_[p], high_[p]);
    }
  }
  return base;
}

PrimitiveValues Vocabulary::evaluate(const std::map<std::string, float>& unitValues, PrimitiveValues base) const
{
  std::vector<float> values(units_.size(), 0.0f);
  for (const auto& [name, value] : unitValues)
  {
    const auto index = find(name);
    if (!index)
    {
      throw std::invalid_argument("no unit named \"" + name + "\" in the vocabulary \"" + name_ + "\"");
    }
    values[static_cast<size_t>(*index)] += value;
  }
  return evaluate(values, std::move(base));
}

std::vector<UnitActivation> Vocabulary::readout(const PrimitiveValues& pose) const
{
  const std::vector<float> amounts = decompose(pose);
  std::vector<UnitActivation> result;
  for (size_t u = 0; u < amounts.size(); ++u)
  {
    if (amounts[u] >= readoutThreshold)
    {
      result.push_back({static_cast<int>(u), amounts[u]});
    }
  }
  return result;
}

std::vector<int> Vocabulary::unitsMoving(int primitive) const
{
  std::vector<int> found;
  for (size_t u = 0; u < units_.size(); ++u)
  {
    for (const UnitWeight& w : units_[u].weights)
    {
      if (w.primitive == primitive && w.weight != 0.0f)
      {
        found.push_back(static_cast<int>(u));
        break;
      }
    }
  }
  return found;
}

std::vector<float> Vocabulary::decompose(const PrimitiveValues& pose) const
{
  const size_t n = rest_.size();
  std::vector<double> residual(n, 0.0);
  std::vector<double> scale(n, 1.0);
  for (size_t p = 0; p < n && p < pose.size(); ++p)
  {
    scale[p] = 1.0 / std::max(1e-6, static_cast<double>(high_[p] - low_[p]));
    residual[p] = (pose[p] - rest_[p]) * scale[p];
  }
  std::vector<double> norm2(units_.size(), 0.0);
  for (size_t u = 0; u < units_.size(); ++u)
  {
    for (const UnitWeight& w : units_[u].weights)
    {
      const double x = w.weight * scale[static_cast<size_t>(w.primitive)];
      norm2[u] += x * x;
    }
  }
  std::vector<double> activation(units_.size(), 0.0);
  // Each step removes at least a noise floor's worth; the count bounds it anyway.
  constexpr double noise = 1e-8;
  for (size_t step = 0; step < 4 * units_.size() + 8; ++step)
  {
    int best = -1;
    double bestExplained = noise;
    double bestAmount = 0;
    for (size_t u = 0; u < units_.size(); ++u)
    {
      if (!units_[u].readout || norm2[u] == 0.0)
      {
        continue;
      }
      double dot = 0;
      for (const UnitWeight& w : units_[u].weights)
      {
        dot += residual[static_cast<size_t>(w.primitive)] * w.weight * scale[static_cast<size_t>(w.primitive)];
      }
      if (dot <= 0)
      {
        continue;
      }
      const double amount = std::min(dot / norm2[u], 1.0);
      const double explained = 2 * amount * dot - amount * amount * norm2[u];
      // Of units explaining as much (AU26 and AU27 both move only the jaw), the one more fully
      // used: a jaw at 14 degrees is AU26, not half of AU27.
      if (explained > bestExplained * (1 + 1e-9) ||
          (explained > bestExplained * (1 - 1e-9) && best >= 0 && amount > bestAmount))
      {
        best = static_cast<int>(u);
        bestExplained = explained;
        bestAmount = amount;
      }
    }
    if (best < 0)
    {
      break;
    }
    activation[static_cast<size_t>(best)] += bestAmount;
    for (const UnitWeight& w : units_[static_cast<size_t>(best)].weights)
    {
      residual[static_cast<size_t>(w.primitive)] -= bestAmount * w.weight * scale[static_cast<size_t>(w.primitive)];
    }
  }
  return {activation.begin(), activation.end()};
}

std::vector<float> Vocabulary::solve(const PrimitiveValues& pose) const
{
  const size_t n = rest_.size();
  std::vector<double> scale2(n, 1.0);
  std::vector<double> residual(n, 0.0); // what is left to explain, in the primitives' own units
  for (size_t p = 0; p < n && p < pose.size(); ++p)
  {
    const double s = 1.0 / std::max(1e-6, static_cast<double>(high_[p] - low_[p]));
    scale2[p] = s * s;
    residual[p] = pose[p] - rest_[p];
  }
  std::vector<double> norm2(units_.size(), 0.0);
  for (size_t u = 0; u < units_.size(); ++u)
  {
    for (const UnitWeight& w : units_[u].weights)
    {
      norm2[u] += scale2[static_cast<size_t>(w.primitive)] * w.weight * w.weight;
    }
  }
  std::vector<double> x(units_.size(), 0.0);
  // Coordinate descent on ½|residual|² + penalty × Σ x, each x in [0, 1].
  const auto descend = [&](double penalty, const std::vector<char>& allowed) {
    for (int sweep = 0; sweep < 1000; ++sweep)
    {
      double largestChange = 0;
      for (size_t u = 0; u < units_.size(); ++u)
      {
        if (norm2[u] == 0.0 || !units_[u].supported() || allowed[u] == 0)
        {
          continue;
        }
        double g = 0;
        for (const UnitWeight& w : units_[u].weights)
        {
          g += scale2[static_cast<size_t>(w.primitive)] * w.weight * residual[static_cast<size_t>(w.primitive)];
        }
        const double next = std::clamp(x[u] + (g - penalty) / norm2[u], 0.0, 1.0);
        const double change = next - x[u];
        if (change != 0.0)
        {
          for (const UnitWeight& w : units_[u].weights)
          {
            residual[static_cast<size_t>(w.primitive)] -= change * w.weight;
          }
          x[u] = next;
          largestChange = std::max(largestChange, std::fabs(change));
        }
      }
      if (largestChange < 1e-9)
      {
        break;
      }
    }
  };
  // First with a price on every unit used, so that of the mixes that make the same pose
  // the one with the fewest units wins (a blink is eyeBlink, not eyeBlink + eyeSquint + eyeWide
  // cancelling on the lid); then without it, on those units only, so their values are exact.
  // A price that drops a unit below about 2% of its intensity; the last pass, with every unit and
  // no price, gives back what that left.
  const std::vector<char> all(units_.size(), 1);
  descend(1e-2, all);
  std::vector<char> used(units_.size(), 0);
  for (size_t u = 0; u < units_.size(); ++u)
  {
    used[u] = x[u] > 0 ? 1 : 0;
  }
  descend(0.0, used);
  descend(0.0, all);
  for (double& value : x)
  {
    value = value < 1e-6 ? 0.0 : value; // what is left of cancelling steps, not a unit used
  }
  return {x.begin(), x.end()};
}

std::string Vocabulary::describe(const std::vector<UnitActivation>& activations) const
{
  if (activations.empty())
  {
    return "neutral";
  }
  bool allActionUnits = true;
  for (const UnitActivation& a : activations)
  {
    allActionUnits = allActionUnits && actionUnitNumber(units_[static_cast<size_t>(a.unit)].name).has_value();
  }
  std::vector<std::pair<int, std::string>> codes;
  for (const UnitActivation& a : activations)
  {
    const VocabularyUnit& unit = units_[static_cast<size_t>(a.unit)];
    if (!allActionUnits)
    {
      codes.emplace_back(static_cast<int>(codes.size()), unit.name);
      continue;
    }
    // FACS writes a unilateral unit with its side first: "L12".
    const int number = *actionUnitNumber(unit.name);
    const std::string side = unit.side == UnitSide::Left ? "L" : unit.side == UnitSide::Right ? "R" : "";
    codes.emplace_back(number, side + std::to_string(number));
  }
  std::stable_sort(codes.begin(), codes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string text = allActionUnits ? "AU" : "";
  for (size_t i = 0; i < codes.size(); ++i)
  {
    text += (i > 0 ? "+" : "") + codes[i].second;
  }
  return text;
}

Vocabulary parseVocabulary(const std::string& text, const std::string& sourceName, const PrimitiveSet& primitives,
                           const Vocabulary* base, std::vector<std::string>* missing)
{
  const Json root = parseJsonText(text, sourceName);
  const JsonReader json(sourceName);
  json.object(root, "", {"format", "version", "vocabulary", "builds_on", "description", "ranges", "units"});
  const Json& format = json.member(root, "", "format");
  if (format != "mien-vocabulary")
  {
    json.expected("/format", "\"mien-vocabulary\"", format);
  }
  json.integer(json.member(root, "", "version"), "/version", 1, 1);

  Vocabulary vocabulary;
  vocabulary.name_ = json.name(json.member(root, "", "vocabulary"), "/vocabulary");
  if (const Json* buildsOn = json.optionalMember(root, "builds_on"))
  {
    vocabulary.buildsOn_ = json.name(*buildsOn, "/builds_on");
    if (base == nullptr || base->name() != vocabulary.buildsOn_)
    {
      json.fail("/builds_on", "builds on \"" + vocabulary.buildsOn_ + "\", which was not given" +
                                (base != nullptr ? " (given: \"" + base->name() + "\")" : ""));
    }
  }
  else if (base != nullptr)
  {
    base = nullptr; // builds on nothing: its units may name primitives only
  }
  const VocabularyReader bound(sourceName, primitives, base, missing);
  if (const Json* description = json.optionalMember(root, "description"))
  {
    json.string(*description, "/description", limits::maxStringBytes);
  }

  const size_t n = static_cast<size_t>(primitives.size());
  vocabulary.rest_ = primitives.defaults();
  for (int p = 0; p < primitives.size(); ++p)
  {
    vocabulary.low_.push_back(primitives[p].usualMin);
    vocabulary.high_.push_back(primitives[p].usualMax);
  }
  if (const Json* ranges = json.optionalMember(root, "ranges"))
  {
    requireObject(json, *ranges, "/ranges");
    for (const auto& [name, range] : ranges->items())
    {
      const std::string at = childPath("/ranges", name);
      const Json& pair = json.array(range, at, 2);
      if (pair.size() != 2)
      {
        json.expected(at, "[low, high]", range);
      }
      const float lo = json.numberInRange(pair[0], childPath(at, 0), -maxWeight, maxWeight);
      const float hi = json.numberInRange(pair[1], childPath(at, 1), -maxWeight, maxWeight);
      if (!(lo < hi))
      {
        json.expected(at, "low < high", range);
      }
      const auto index = primitives.find(name);
      if (!index)
      {
        if (missing == nullptr)
        {
          json.fail(at, "no primitive named \"" + name + "\" on this face");
        }
        missing->push_back(sourceName + ": " + at + ": the face has no primitive \"" + name + "\"; left out");
        continue;
      }
      vocabulary.low_[static_cast<size_t>(*index)] = lo;
      vocabulary.high_[static_cast<size_t>(*index)] = hi;
    }
  }

  const Json& units = json.array(json.member(root, "", "units"), "/units", limits::maxVocabularyUnits);
  for (size_t i = 0; i < units.size(); ++i)
  {
    const std::string path = childPath("/units", i);
    const Json& u = units[i];
    json.object(u, path,
                {"name", "label", "muscles", "primitives", "units", "left", "right", "unsupported", "readout"});
    VocabularyUnit unit;
    unit.name = json.name(json.member(u, path, "name"), childPath(path, "name"));
    if (const Json* label = json.optionalMember(u, "label"))
    {
      unit.label = json.string(*label, childPath(path, "label"), limits::maxStringBytes);
    }
    if (const Json* muscles = json.optionalMember(u, "muscles"))
    {
      unit.muscles = json.string(*muscles, childPath(path, "muscles"), limits::maxStringBytes);
    }
    if (const Json* readout = json.optionalMember(u, "readout"))
    {
      if (!readout->is_boolean())
      {
        json.expected(childPath(path, "readout"), "true or false", *readout);
      }
      unit.readout = readout->get<bool>();
    }
    if (const Json* unsupported = json.optionalMember(u, "unsupported"))
    {
      unit.unsupported = json.string(*unsupported, childPath(path, "unsupported"), limits::maxStringBytes);
      if (unit.unsupported.empty())
      {
        json.expected(childPath(path, "unsupported"), "the reason the rig cannot make it", *unsupported);
      }
      for (const char* key : {"primitives", "units", "left", "right"})
      {
        if (json.optionalMember(u, key) != nullptr)
        {
          json.fail(childPath(path, key), "an unsupported unit has no weights");
        }
      }
      unit.readout = false;
    }
    std::vector<float> sums(n, 0.0f);
    if (const Json* p = json.optionalMember(u, "primitives"))
    {
      bound.addPrimitives(*p, childPath(path, "primitives"), sums);
    }
    if (const Json* p = json.optionalMember(u, "units"))
    {
      bound.addUnits(*p, childPath(path, "units"), sums);
    }
    unit.weights = VocabularyReader::weightsOf(sums);
    // The unit, then its sides (read as units of their own: "AU12L", "AU12R").
    std::vector<VocabularyUnit> made;
    made.reserve(3); // `both` stays valid while the sides are added
    made.push_back(std::move(unit));
    const VocabularyUnit& both = made.front();
    for (const auto& [key, side, suffix] : {std::tuple{"left", UnitSide::Left, "L"}, {"right", UnitSide::Right, "R"}})
    {
      if (const Json* s = json.optionalMember(u, key))
      {
        VocabularyUnit variant;
        variant.name = both.name + suffix;
        variant.label = both.label + (both.label.empty() ? "" : ", ") + key;
        variant.muscles = both.muscles;
        variant.side = side;
        variant.bilateral = both.name;
        variant.readout = both.readout;
        std::vector<float> sideSums(n, 0.0f);
        bound.addPrimitives(*s, childPath(path, key), sideSums);
        variant.weights = VocabularyReader::weightsOf(sideSums);
        made.push_back(std::move(variant));
      }
    }
    for (VocabularyUnit& one : made)
    {
      if (vocabulary.find(one.name))
      {
        json.fail(childPath(path, "name"), "a second unit named \"" + one.name + "\"");
      }
      vocabulary.units_.push_back(std::move(one));
    }
  }
  return vocabulary;
}

Vocabulary loadVocabulary(const std::filesystem::path& path, const PrimitiveSet& primitives, const Vocabulary* base,
                          std::vector<std::string>* missing)
{
  return parseVocabulary(readInputFile(path, limits::maxVocabularyBytes), path.string(), primitives, base, missing);
}

const Vocabulary* Vocabularies::find(const std::string& name) const
{
  for (const Vocabulary& layer : layers)
  {
    if (layer.name() == name)
    {
      return &layer;
    }
  }
  return nullptr;
}

} // namespace mien::model
