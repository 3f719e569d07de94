#include "model/animation/Curve.h"

#include "model/base/JsonReader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

namespace mien::model
{

namespace
{

void requireFinite(const Key& k)
{
  if (!std::isfinite(k.time) || !std::isfinite(k.value) || !std::isfinite(k.inSlope) || !std::isfinite(k.outSlope))
  {
    throw std::invalid_argument("Curve: key time, value and slopes must be finite");
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Editing

std::size_t Curve::insertKey(Key k)
{
  requireFinite(k);
  // Drop every key within the tolerance (at most two, since keys are >= tolerance apart), so
  // the spacing invariant holds whatever the new key's exact time is.
  const auto first = std::lower_bound(keys_.begin(), keys_.end(), k.time - timeTolerance,
                                      [](const Key& key, double t) { return key.time <= t; });
  auto last = first;
  while (last != keys_.end() && last->time < k.time + timeTolerance)
  {
    ++last;
  }
  const auto pos = keys_.erase(first, last);
  const auto index = static_cast<std::size_t>(pos - keys_.begin());
  keys_.insert(pos, k);
  normaliseAround(index);
  return index;
}

void Curve::removeKey(std::size_t index)
{
  if (index >= keys_.size())
  {
    throw std::out_of_range("Curve::removeKey: index out of range");
  }
  keys_.erase(keys_.begin() + static_cast<std::ptrdiff_t>(index));
  // The old neighbours, now at index-1 and index, lost a neighbour (or became an end key).
  if (index > 0)
  {
    normaliseSlopes(index - 1);
  }
  if (index < keys_.size())
  {
    normaliseSlopes(index);
  }
}

void Curve::setKey(std::size_t index, Key k)
{
  if (index >= keys_.size())
  {
    throw std::out_of_range("Curve::setKey: index out of range");
  }
  requireFinite(k); // before removing, so a bad key leaves the curve as it was
  removeKey(index);
  insertKey(k);
}

std::size_t Curve::moveKey(std::size_t index, double newTime, double newValue)
{
  if (index >= keys_.size())
  {
    throw std::out_of_range("Curve::moveKey: index out of range");
  }
  Key k = keys_[index];
  k.time = newTime;
  k.value = newValue;
  requireFinite(k);
  removeKey(index);
  return insertKey(k);
}

void Curve::setPreExtrapolation(Extrapolation e)
{
  pre_ = e;
  if (!keys_.empty())
  {
    normaliseSlopes(0);
  }
}

void Curve::setPostExtrapolation(Extrapolation e)
{
  post_ = e;
  if (!keys_.empty())
  {
    normaliseSlopes(keys_.size() - 1);
  }
}

double Curve::startTime() const
{
  return keys_.empty() ? 0.0 : keys_.front().time;
}

double Curve::endTime() const
{
  return keys_.empty() ? 0.0 : keys_.back().time;
}

// ---------------------------------------------------------------------------------------------
// Slopes

double Curve::secant(std::size_t segment) const
{
  const Key& a = keys_[segment];
  const Key& b = keys_[segment + 1];
  return (b.value - a.value) / (b.time - a.time);
}

double Curve::autoSlope(std::size_t i, bool clamped) const
{
  const std::size_t n = keys_.size();
  if (n < 2)
  {
    return 0.0;
  }
  // End keys: flat, so Constant extrapolation joins smoothly; under Linear extrapolation the
  // extrapolated line continues the direction towards the neighbour instead.
  if (i == 0)
  {
    return pre_ == Extrapolation::Linear ? secant(0) : 0.0;
  }
  if (i == n - 1)
  {
    return post_ == Extrapolation::Linear ? secant(n - 2) : 0.0;
  }
  const Key& a = keys_[i - 1];
  const Key& b = keys_[i];
  const Key& c = keys_[i + 1];
  const double catmullRom = (c.value - a.value) / (c.time - a.time);
  if (!clamped)
  {
    return catmullRom;
  }
  const double left = b.value - a.value;
  const double right = c.value - b.value;
  // Extremum or flat side: any nonzero slope would carry one of the segments past a key value.
  if (left == 0.0 || right == 0.0 || (left > 0.0) != (right > 0.0))
  {
    return 0.0;
  }
  // Fritsch-Carlson: slopes within 3x each adjacent secant keep both segments monotone.
  const double limit = 3.0 * std::min(std::abs(left) / (b.time - a.time), std::abs(right) / (c.time - b.time));
  return std::clamp(catmullRom, -limit, limit);
}

void Curve::normaliseSlopes(std::size_t i)
{
  Key& k = keys_[i];
  switch (k.handle)
  {
    case HandleType::Free: break;
    case HandleType::Aligned: k.inSlope = k.outSlope; break;
    case HandleType::Auto:
    case HandleType::AutoClamped: k.inSlope = k.outSlope = autoSlope(i, k.handle == HandleType::AutoClamped); break;
  }
}

void Curve::normaliseAround(std::size_t index)
{
  const std::size_t lo = index == 0 ? 0 : index - 1;
  const std::size_t hi = std::min(index + 1, keys_.size() - 1);
  for (std::size_t i = lo; i <= hi; ++i)
  {
    normaliseSlopes(i);
  }
}

void Curve::normaliseAll()
{
  for (std::size_t i = 0; i < keys_.size(); ++i)
  {
    normaliseSlopes(i);
  }
}

// ---------------------------------------------------------------------------------------------
// Evaluation

double Curve::preSlope() const
{
  const Key& k = keys_.front();
  if (keys_.size() == 1)
  {
    return k.inSlope;
  }
  switch (k.interpolation)
  {
    case Interpolation::Constant: return 0.0;
    case Interpolation::Linear: return secant(0);
    case Interpolation::Bezier: break;
  }
  return k.inSlope;
}

double Curve::postSlope() const
{
  const std::size_t n = keys_.size();
  const Key& k = keys_.back();
  if (n == 1)
  {
    return k.outSlope;
  }
  // The segment arriving at the last key is governed by the key before it.
  switch (keys_[n - 2].interpolation)
  {
    case Interpolation::Constant: return 0.0;
    case Interpolation::Linear: return secant(n - 2);
    case Interpolation::Bezier: break;
  }
  return k.outSlope;
}

double Curve::evaluateInside(double t) const
{
  // First key strictly after t; the segment is the one starting just before it.
  const auto next =
    std::upper_bound(keys_.begin(), keys_.end(), t, [](double time, const Key& k) { return time < k.time; });
  if (next == keys_.end())
  {
    return keys_.back().value; // t == endTime (or rounding in Cycle put it there)
  }
  if (next == keys_.begin())
  {
    return keys_.front().value; // only reachable through rounding
  }
  const Key& a = *(next - 1);
  const Key& b = *next;
  switch (a.interpolation)
  {
    case Interpolation::Constant: return a.value;
    case Interpolation::Linear: return a.value + (b.value - a.value) * ((t - a.time) / (b.time - a.time));
    case Interpolation::Bezier: break;
  }
  // Cubic Hermite basis; h scales the slopes from per-time to per-segment.
  const double h = b.time - a.time;
  const double s = (t - a.time) / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1;
  const double h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2;
  const double h11 = s3 - s2;
  return h00 * a.value + h10 * h * a.outSlope + h01 * b.value + h11 * h * b.inSlope;
}

double Curve::evaluate(double t) const
{
  if (keys_.empty())
  {
    return 0.0;
  }
  if (std::isnan(t))
  {
    return t;
  }
  const Key& first = keys_.front();
  const Key& last = keys_.back();
  const bool before = t < first.time;
  const bool after = t > last.time;
  if (!before && !after)
  {
    return evaluateInside(t);
  }
  const Extrapolation mode = before ? pre_ : post_;
  const Key& end = before ? first : last;
  switch (mode)
  {
    case Extrapolation::Constant: return end.value;
    case Extrapolation::Linear: {
      const double slope = before ? preSlope() : postSlope();
      // Guard 0 * inf, so a flat extrapolation stays flat even at infinity.
      return slope == 0.0 ? end.value : end.value + slope * (t - end.time);
    }
    case Extrapolation::Cycle: break;
  }
  const double period = last.time - first.time;
  if (period <= 0.0)
  {
    return end.value; // a single key: nothing to repeat
  }
  if (!std::isfinite(t))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double offset = std::fmod(t - first.time, period); // in (-period, period)
  if (offset < 0.0)
  {
    offset += period;
  }
  return evaluateInside(first.time + offset);
}

// ---------------------------------------------------------------------------------------------
// JSON

namespace
{

using nlohmann::json;

template <typename E>
using NameTable = std::array<std::pair<std::string_view, E>, 3>;

constexpr NameTable<Interpolation> interpolationNames{{
  {"constant", Interpolation::Constant},
  {"linear", Interpolation::Linear},
  {"bezier", Interpolation::Bezier},
}};

constexpr std::array<std::pair<std::string_view, HandleType>, 4> handleNames{{
  {"free", HandleType::Free},
  {"aligned", HandleType::Aligned},
  {"auto", HandleType::Auto},
  {"auto_clamped", HandleType::AutoClamped},
}};

constexpr NameTable<Extrapolation> extrapolationNames{{
  {"constant", Extrapolation::Constant},
  {"linear", Extrapolation::Linear},
  {"cycle", Extrapolation::Cycle},
}};

template <typename Table, typename E>
std::string nameOf(const Table& table, E value)
{
  for (const auto& [name, e] : table)
  {
    if (e == value)
    {
      return std::string(name);
    }
  }
  return {}; // unreachable for valid enum values
}

using Json = nlohmann::ordered_json;

// A time, value or slope: a finite number (JsonReader), and at most Curve::maxMagnitude in
// magnitude. Keys are at least timeTolerance apart, so with times, values and slopes within this
// bound every derived slope stays finite (|slope| <= 2e30 / 1e-9): a loaded curve saves as
// numbers (JSON has no infinity) and loads back.
double curveNumber(const JsonReader& reader, const Json& value, const std::string& path)
{
  const double d = reader.number(value, path);
  if (std::fabs(d) > Curve::maxMagnitude)
  {
    reader.expected(path, "a number of at most 1e30 in magnitude", value);
  }
  return d;
}

double optionalNumber(const JsonReader& reader, const Json& object, const std::string& path, const char* field,
                      double fallback)
{
  const Json* value = reader.optionalMember(object, field);
  return value == nullptr ? fallback : curveNumber(reader, *value, childPath(path, field));
}

template <typename Table>
auto optionalEnum(const JsonReader& reader, const Json& object, const std::string& path, const char* field,
                  const Table& table, decltype(table.begin()->second) fallback)
{
  const Json* value = reader.optionalMember(object, field);
  return value == nullptr ? fallback : reader.oneOf(*value, childPath(path, field), table);
}

Key readKey(const JsonReader& reader, const Json& item, const std::string& path)
{
  reader.object(item, path, {"t", "v", "interp", "handle", "in", "out"});
  const Key defaults;
  Key k;
  k.time = curveNumber(reader, reader.member(item, path, "t"), childPath(path, "t"));
  k.value = curveNumber(reader, reader.member(item, path, "v"), childPath(path, "v"));
  k.interpolation = optionalEnum(reader, item, path, "interp", interpolationNames, defaults.interpolation);
  k.handle = optionalEnum(reader, item, path, "handle", handleNames, defaults.handle);
  k.inSlope = optionalNumber(reader, item, path, "in", defaults.inSlope);
  k.outSlope = optionalNumber(reader, item, path, "out", defaults.outSlope);
  return k;
}

} // namespace

nlohmann::json toJson(const Curve& curve)
{
  json keys = json::array();
  for (const Key& k : curve.keys())
  {
    keys.push_back({
      {"t", k.time},
      {"v", k.value},
      {"interp", nameOf(interpolationNames, k.interpolation)},
      {"handle", nameOf(handleNames, k.handle)},
      {"in", k.inSlope},
      {"out", k.outSlope},
    });
  }
  return {
    {"keys", std::move(keys)},
    {"pre", nameOf(extrapolationNames, curve.preExtrapolation())},
    {"post", nameOf(extrapolationNames, curve.postExtrapolation())},
  };
}

Curve curveFromJson(const JsonReader& reader, const nlohmann::ordered_json& j, const std::string& where)
{
  reader.object(j, where, {"keys", "pre", "post"});
  Curve curve;
  curve.pre_ = optionalEnum(reader, j, where, "pre", extrapolationNames, Extrapolation::Constant);
  curve.post_ = optionalEnum(reader, j, where, "post", extrapolationNames, Extrapolation::Constant);

  const std::string keysPath = childPath(where, "keys");
  const Json& list = reader.array(reader.member(j, where, "keys"), keysPath, std::numeric_limits<std::size_t>::max());
  if (list.size() > Curve::maxKeys)
  {
    reader.fail(keysPath, "too many keys (" + std::to_string(list.size()) + ", the limit is " +
                            std::to_string(Curve::maxKeys) + ")");
  }
  std::vector<Key> keys;
  keys.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    keys.push_back(readKey(reader, list[i], childPath(keysPath, i)));
  }

  // Sort through an index permutation so a duplicate can be reported by its original indices.
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return keys[a].time < keys[b].time; });
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    const std::size_t a = std::min(order[i - 1], order[i]);
    const std::size_t b = std::max(order[i - 1], order[i]);
    if (keys[b].time - keys[a].time < Curve::timeTolerance && keys[a].time - keys[b].time < Curve::timeTolerance)
    {
      reader.fail(childPath(childPath(keysPath, b), "t"), "duplicate time " + json(keys[b].time).dump() + ", keys " +
                                                            std::to_string(a) + " and " + std::to_string(b) +
                                                            " are less than 1e-9 apart");
    }
  }

  curve.keys_.reserve(keys.size());
  for (const std::size_t i : order)
  {
    curve.keys_.push_back(keys[i]);
  }
  curve.normaliseAll(); // one O(n) pass instead of n insertKey calls
  return curve;
}

Curve curveFromJson(const nlohmann::json& j, const std::string& where)
{
  try
  {
    return curveFromJson(JsonReader(""), nlohmann::ordered_json(j), where);
  }
  catch (const FileFormatError& e)
  {
    throw CurveError(e.what()); // "<pointer>: <problem>": a reader without a file names none
  }
}

} // namespace mien::model
