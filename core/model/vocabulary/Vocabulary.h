#pragma once
// A vocabulary layer: the names animators, engines and trackers use for what a face does (FACS
// action units, ARKit's blend shapes, visemes), each a weighted set of the rig's primitives. The
// layers are data (resources/vocabularies/*.json, docs/vocabularies.md), read against a primitive
// set so that every name they use is checked once, when they are read.
//
// A unit's value is its intensity, 0 to 1 (FACS intensity E, ARKit's 1). A pose is the rest pose
// plus the sum of value × weight over the units, each primitive clamped to its range; the readout
// goes the other way and says which units a pose contains ("AU6+12").

#include "model/rig/Primitive.h"

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mien::model
{

// Which side of the face a unit moves. Left and right are the subject's own, as the rig's are.
enum class UnitSide
{
  Both,
  Left,
  Right,
};

struct UnitWeight
{
  int primitive = 0; // index into the PrimitiveSet the vocabulary was read against
  float weight = 0;  // the primitive's change at the unit's full intensity, in its own unit

  bool operator==(const UnitWeight&) const = default;
};

struct VocabularyUnit
{
  std::string name;    // "AU12", "AU12L", "mouthSmileLeft"
  std::string label;   // "lip corner puller"
  std::string muscles; // FACS's naming: "zygomaticus major"
  UnitSide side = UnitSide::Both;
  std::string bilateral;           // a side's unit: the unit it is one side of ("AU12"); else empty
  std::vector<UnitWeight> weights; // each primitive once, in the set's order
  std::string unsupported;         // why the rig cannot make it; empty when it can
  bool readout = true;             // false: never reported by readout (AU45 is AU43's pose)

  bool supported() const { return unsupported.empty(); }
};

// How much of a unit a pose contains.
struct UnitActivation
{
  int unit = 0;
  float value = 0;
};

class Vocabulary
{
public:
  // Reported units: at least this much of their full intensity.
  static constexpr float readoutThreshold = 0.1f;

  const std::string& name() const { return name_; }
  const std::string& buildsOn() const { return buildsOn_; }
  const std::vector<VocabularyUnit>& units() const { return units_; }
  const VocabularyUnit& operator[](int i) const { return units_[static_cast<size_t>(i)]; }
  int size() const { return static_cast<int>(units_.size()); }
  std::optional<int> find(const std::string& unit) const;
  // Replaces unit `unit`'s weights (each primitive once, in the set's order): a project's own
  // weights for it (VocabularyOverrides.h). Layers read after this one and built on it see them.
  void setWeights(int unit, std::vector<UnitWeight> weights)
  {
    units_[static_cast<size_t>(unit)].weights = std::move(weights);
  }
  // The range each primitive is clamped to: its usual range, widened by the file's "ranges".
  float low(int primitive) const { return low_[static_cast<size_t>(primitive)]; }
  float high(int primitive) const { return high_[static_cast<size_t>(primitive)]; }

  // `base` plus value × weight of every unit (one value per unit; a shorter span leaves the rest
  // at 0), every primitive a unit moves clamped to its range. Unsupported units add nothing.
  PrimitiveValues evaluate(std::span<const float> unitValues, PrimitiveValues base) const;
  // The same by unit name; throws std::invalid_argument naming a unit the vocabulary lacks.
  PrimitiveValues evaluate(const std::map<std::string, float>& unitValues, PrimitiveValues base) const;

  // The units `pose` contains beyond the rest pose, in the file's order, each at least
  // readoutThreshold. Matching pursuit over the units' weights, each primitive measured in
  // fractions of its range (so degrees and contractions compare): the unit that explains most of
  // what is left is taken, at most at full intensity, until nothing explains more than noise. A
  // bilateral unit explains a symmetric pose better than either side, so a smile reads "AU12",
  // not "AU12L+AU12R".
  std::vector<UnitActivation> readout(const PrimitiveValues& pose) const;
  // What readout finds, before the threshold: one amount per unit, each in [0, 1] (the value a
  // unit's slider shows in the workstation, so that the sliders and the readout agree).
  std::vector<float> decompose(const PrimitiveValues& pose) const;
  // The units whose weights move `primitive`, in the file's order (a muscle's action units).
  std::vector<int> unitsMoving(int primitive) const;
  // The unit values (one per unit, each in [0, 1]) whose evaluation is nearest `pose`: least
  // squares over the primitives, each in fractions of its range, by coordinate descent (the
  // problem is convex, so it converges to the best fit). Where several mixes of units make the
  // same pose, a small price per unit first picks the one with the fewest, which is then fitted
  // exactly. Unsupported units stay 0. What the layer cannot make is left as near as it gets.
  std::vector<float> solve(const PrimitiveValues& pose) const;
  // "AU6+12" for FACS units (a side's unit as "L12"), "jawOpen+mouthSmileLeft" for others;
  // "neutral" when empty.
  std::string describe(const std::vector<UnitActivation>& activations) const;

private:
  friend Vocabulary parseVocabulary(const std::string&, const std::string&, const PrimitiveSet&, const Vocabulary*,
                                    std::vector<std::string>*);

  std::string name_;
  std::string buildsOn_;
  std::vector<VocabularyUnit> units_;
  std::vector<float> low_;
  std::vector<float> high_;
  PrimitiveValues rest_;
};

// Reads a vocabulary file ({"format": "mien-vocabulary", "version": 1, "vocabulary": NAME,
// "builds_on": NAME?, "ranges": {primitive: [low, high]}?, "units": [...]}; each unit
// {"name", "label"?, "muscles"?, "primitives"?: {primitive: weight}, "units"?: {unit of the
// vocabulary it builds on: weight}, "left"?/"right"?: {primitive: weight} (its sides, read as
// the units NAME+"L"/NAME+"R"), "unsupported"?: why, "readout"?: bool}) against `primitives`.
// `base` is the vocabulary "builds_on" names. Errors are FileFormatError "<sourceName>:
// <JSON pointer>: <what was expected>". A primitive the set lacks is refused by name, unless
// `missing` is given: it is then left out and described there (a face other than the default).
Vocabulary parseVocabulary(const std::string& text, const std::string& sourceName, const PrimitiveSet& primitives,
                           const Vocabulary* base = nullptr, std::vector<std::string>* missing = nullptr);
Vocabulary loadVocabulary(const std::filesystem::path& path, const PrimitiveSet& primitives,
                          const Vocabulary* base = nullptr, std::vector<std::string>* missing = nullptr);

// The layers a take is read through, by name.
struct Vocabularies
{
  std::vector<Vocabulary> layers; // those built on another after it

  const Vocabulary* find(const std::string& name) const;
};

} // namespace mien::model
