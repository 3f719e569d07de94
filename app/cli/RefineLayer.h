#pragma once
// `mien analyze --refine-layer LAYER -o OUT.json`: the layer to refine (a built-in layer's name,
// facs, arkit or visemes, or a layer file), checked against the shapes' names before anything is
// fitted, and written refined (model/vocabulary/LayerRefinement.h) atomically once every shape
// is fitted.

#include "model/vocabulary/LayerRefinement.h"

#include <optional>
#include <string>
#include <vector>

namespace mien::cli
{

class LayerToRefine
{
public:
  // Throws std::invalid_argument for an unknown name or an output that is not .json, a
  // FileFormatError for a layer file that does not read.
  LayerToRefine(const std::string& layer, const std::string& output, const model::PrimitiveSet& primitives);
  LayerToRefine(const LayerToRefine&) = delete;
  LayerToRefine& operator=(const LayerToRefine&) = delete;

  // A shape (read from `source`) must name a unit of the layer (std::invalid_argument naming the
  // source otherwise); one the layer lists as unsupported is reported on stderr and kept as it is.
  void check(const std::string& unit, const std::string& source) const;
  // Writes the refined layer to the output, atomically; prints what it did.
  void write(const std::vector<model::RefinedUnit>& units, const std::string& source) const;

private:
  std::string name_;
  std::string output_;
  model::Vocabularies builtIn_;
  std::vector<std::string> missing_;      // of the built-in layers
  std::vector<std::string> layerMissing_; // of the one refined
  std::optional<model::LayerRefinement> refinement_;
};

} // namespace mien::cli
