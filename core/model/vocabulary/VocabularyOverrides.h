#pragma once
// A project's own weights for units of the built-in vocabulary layers: what the user changed in
// the workstation's AU and ARKit views (a primitive added or removed, a weight changed). Kept by
// name, as expressions are, so that the project file holds them without the layers' indices;
// the built-in layer is read as always and then each overridden unit's weights are replaced
// (docs/vocabularies.md, "A project's own layers").

#include "model/vocabulary/Vocabulary.h"

#include <map>
#include <string>
#include <vector>

namespace mien::model
{

// Primitive name -> the primitive's change at the unit's full intensity.
using NamedWeights = std::map<std::string, float>;

struct VocabularyOverrides
{
  // Layer ("facs", "arkit") -> unit ("AU12L", "mouthSmileLeft") -> the weights replacing the
  // unit's (resolved ones: an ARKit shape built on FACS units is stored as the primitives they
  // make). Empty when the project uses the built-in layers as they are.
  std::map<std::string, std::map<std::string, NamedWeights>> layers;

  bool empty() const { return layers.empty(); }
  // The override of one unit, or null.
  const NamedWeights* find(const std::string& layer, const std::string& unit) const;
  // With `unit`'s weights replaced by `weights` (a weight of 0 dropped).
  VocabularyOverrides with(const std::string& layer, const std::string& unit, const NamedWeights& weights) const;
  // Without an override of `unit` (back to the built-in layer's weights).
  VocabularyOverrides without(const std::string& layer, const std::string& unit) const;
  // With primitive `from` called `to` in every unit (a muscle renamed).
  VocabularyOverrides renamed(const std::string& from, const std::string& to) const;

  bool operator==(const VocabularyOverrides&) const = default;
};

// A unit's weights by primitive name: what the editor shows and an override stores.
NamedWeights namedWeights(const VocabularyUnit& unit, const PrimitiveSet& primitives);

// Replaces the weights of every unit `units` names in `layer`. Errors are FileFormatError
// "<sourceName>: <path>/<unit>: ..." for a unit the layer lacks, an unsupported unit (it has no
// weights: what the rig cannot make is not faked) or a weight beyond ±1000. A primitive the face
// lacks (a muscle deleted or renamed since) is left out and described in `missing` when given,
// as the built-in layers' are for another face.
void overrideUnits(Vocabulary& layer, const std::map<std::string, NamedWeights>& units, const PrimitiveSet& primitives,
                   const std::string& sourceName, const std::string& path, std::vector<std::string>* missing);

} // namespace mien::model
