#pragma once
// Refining a vocabulary layer by expression analysis against a shape set: each shape, named by a
// unit of the layer (eyeBlinkLeft.obj ...), is fitted by the analysis solver (`mien analyze
// --refine-layer`), and the pose found becomes that unit's weighted set of primitives, its change
// from rest. The layer file is rewritten with those units replaced and every other unit kept as
// it was, and checked by the layer reader before it is returned.

#include "model/vocabulary/Vocabulary.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mien::model
{

// A fitted shape: the unit it refines and the pose (one value per primitive of the set).
struct RefinedUnit
{
  std::string name;
  PrimitiveValues pose;
};

class LayerRefinement
{
public:
  // A weight is kept where the pose moves its primitive by more than this share of the
  // primitive's usual range (0.001: 0.03° of the jaw's 0-30, 0.002 of a linear muscle's 0-2).
  static constexpr float keepShare = 1e-3f;

  // The layer file's text, read (and so checked) against `primitives` and `base` as
  // parseVocabulary reads it; `missing` likewise, for a face other than the default.
  LayerRefinement(const std::string& text, const std::string& source, const PrimitiveSet& primitives,
                  const Vocabulary* base = nullptr, std::vector<std::string>* missing = nullptr);

  const Vocabulary& layer() const { return layer_; }
  // Throws std::invalid_argument when `unit` cannot be refined: the layer has no unit of that
  // name (the message lists those it has), or it is one side of a unit with sides (refine the
  // sides' file entries by hand). Returns false, and says why in `why`, for a unit the layer
  // lists as unsupported: it is kept as it is.
  bool refinable(const std::string& unit, std::string& why) const;

  // The layer's text with each refinable unit of `units` as its pose's change from rest, and a
  // sentence saying so appended to its description ("`note`"), checked by parseVocabulary under
  // the name `target`. Throws std::invalid_argument for a unit refinable() refuses or a pose that
  // moves nothing; FileFormatError if the result does not read (a bug).
  std::string refined(const std::vector<RefinedUnit>& units, const std::string& note, const std::string& target) const;

private:
  const nlohmann::ordered_json* entry(const std::string& unit) const;

  nlohmann::ordered_json root_;
  const PrimitiveSet& primitives_;
  const Vocabulary* base_;
  std::vector<std::string>* missing_;
  Vocabulary layer_;
};

// A layer as text in the resources' layout: the header fields one a line, then one unit a line.
std::string layerText(const nlohmann::ordered_json& root);

} // namespace mien::model
