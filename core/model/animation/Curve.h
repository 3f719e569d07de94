#pragma once
// Keyframe curves: a sorted list of keys and the rule for evaluating between and beyond them.
// Modelled on Natron's Engine/Curve.h and Blender's F-curves, without their UI state.
//
// Evaluation, segment by segment (the segment from key i to key i+1 uses key i's interpolation):
//   Constant  holds key i's value up to (not including) key i+1;
//   Linear    interpolates the two values;
//   Bezier    is the cubic Hermite with key i's outSlope and key i+1's inSlope, which is the cubic
//             Bezier whose handles are one third of the segment long (Natron's convention).
//
// Slopes are derivatives dv/dt. After every edit they are normalised by handle type:
//   Free         inSlope and outSlope are kept as given;
//   Aligned      inSlope is set to outSlope (the outgoing handle wins, as it does when dragging the
//                right handle in Natron/Blender: the key "leads" into the segment it owns);
//   Auto         Catmull-Rom, (v[i+1]-v[i-1]) / (t[i+1]-t[i-1]); at the first/last key 0, unless
//                that side extrapolates Linear, then the one-sided difference to the neighbour;
//   AutoClamped  as Auto, but 0 when the key is a local extremum or has a flat side (neighbour
//                values not strictly on opposite sides), and otherwise limited to
//                |slope| <= 3 * min(|dv_left|/dt_left, |dv_right|/dt_right). That is the
//                Fritsch-Carlson bound: a Hermite segment whose two end slopes have the sign of
//                its secant and are at most 3x the secant is monotone, so a segment between two
//                AutoClamped keys never overshoots either key's value. (A Free/Aligned neighbour
//                with a steep handle can of course still make its own side overshoot.)
//
// Extrapolation outside [startTime(), endTime()]:
//   Constant  holds the end key's value;
//   Linear    continues with the end slope: the first key's inSlope / the last key's outSlope
//             when the adjacent segment is Bezier; that segment's secant when it is Linear; 0 when
//             it is Constant. With a single key, its inSlope / outSlope;
//   Cycle     repeats the values of [startTime, endTime] with that period (no value offset);
//             with a single key, constant.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mien::model
{

class JsonReader;

enum class Interpolation
{
  Constant,
  Linear,
  Bezier
};

enum class HandleType
{
  Free,
  Aligned,
  Auto,
  AutoClamped
};

enum class Extrapolation
{
  Constant,
  Linear,
  Cycle
};

struct Key
{
  double time = 0;
  double value = 0;
  Interpolation interpolation = Interpolation::Bezier; // of the segment leaving this key
  HandleType handle = HandleType::AutoClamped;
  double inSlope = 0;  // derivative dv/dt arriving at the key (left side)
  double outSlope = 0; // derivative dv/dt leaving the key (right side)

  bool operator==(const Key&) const = default;
};

// Thrown by curveFromJson without a reader; the message starts with the JSON pointer of the
// offending value.
class CurveError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class Curve
{
public:
  // Two keys closer than this in time are "at the same time".
  static constexpr double timeTolerance = 1e-9;
  // curveFromJson refuses curves with more keys than this.
  static constexpr std::size_t maxKeys = 1'000'000;
  // curveFromJson refuses times, values and slopes larger than this in magnitude.
  static constexpr double maxMagnitude = 1e30;

  // Keys are kept sorted by time, at least timeTolerance apart. Inserting within timeTolerance of
  // existing keys replaces them (the new key's time is used). Returns the new key's index.
  // Throws std::invalid_argument if time, value or a slope is not finite.
  std::size_t insertKey(Key k);
  // Throws std::out_of_range for a bad index.
  void removeKey(std::size_t index);
  // Replaces key `index` by k, re-sorting; like insertKey, k replaces any other key at its time.
  // Throws std::out_of_range / std::invalid_argument (and then leaves the curve unchanged).
  void setKey(std::size_t index, Key k);
  // Changes a key's time and value, keeping everything else; returns its new index. Moving onto
  // another key's time replaces that key. Same exceptions as setKey.
  std::size_t moveKey(std::size_t index, double newTime, double newValue);

  const std::vector<Key>& keys() const { return keys_; }
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }

  // Changing extrapolation can change the end keys' Auto/AutoClamped slopes.
  void setPreExtrapolation(Extrapolation e);
  void setPostExtrapolation(Extrapolation e);
  Extrapolation preExtrapolation() const { return pre_; }
  Extrapolation postExtrapolation() const { return post_; }

  // Empty curve -> 0. NaN t -> NaN; an infinite t under Cycle extrapolation -> NaN.
  double evaluate(double t) const;
  // Time of the first / last key; 0 for an empty curve.
  double startTime() const;
  double endTime() const;

  bool operator==(const Curve&) const = default;

private:
  friend Curve curveFromJson(const JsonReader& reader, const nlohmann::ordered_json& j, const std::string& where);

  void normaliseSlopes(std::size_t index);
  void normaliseAround(std::size_t index); // index-1 .. index+1, the keys whose slopes can change
  void normaliseAll();
  double autoSlope(std::size_t index, bool clamped) const;
  double secant(std::size_t segment) const; // slope of the straight line from key i to key i+1
  double preSlope() const;
  double postSlope() const;
  double evaluateInside(double t) const; // t within [startTime, endTime]

  std::vector<Key> keys_;
  Extrapolation pre_ = Extrapolation::Constant;
  Extrapolation post_ = Extrapolation::Constant;
};

// {"keys":[{"t":..,"v":..,"interp":"constant|linear|bezier",
//           "handle":"free|aligned|auto|auto_clamped","in":..,"out":..}],
//  "pre":"constant|linear|cycle","post":"constant|linear|cycle"}
// toJson writes every field; curveFromJson(toJson(c), ...) == c exactly.
nlohmann::json toJson(const Curve& curve);

// Reads the format above. "keys", "t" and "v" are required; "interp", "handle", "in", "out",
// "pre" and "post" default to Key's / Curve's defaults. Keys may come in any order (they are
// sorted). The value is `j`, at JSON pointer `where`, read through `reader` (JsonReader.h, the
// project reader's): its errors are the reader's FileFormatError, "<file>: <where><pointer below
// it>: <problem>", e.g. "face.mien: /clips/0/curves/jaw/keys/3/t: expected a number, got "3""
// ("/" stands for an empty path; field names are escaped as in JSON pointers, "/" -> "~1").
// Errors: not an object / array, non-numeric or non-finite numbers, numbers beyond maxMagnitude,
// unknown enum strings (the message lists the valid ones), unknown or missing fields, two keys
// within Curve::timeTolerance (naming both indices), and more than Curve::maxKeys keys.
// Auto/AutoClamped/Aligned slopes are recomputed as after any edit.
Curve curveFromJson(const JsonReader& reader, const nlohmann::ordered_json& j, const std::string& where);
// The same for a curve outside any file: throws CurveError "<where><pointer below it>: <problem>".
Curve curveFromJson(const nlohmann::json& j, const std::string& where);

} // namespace mien::model
