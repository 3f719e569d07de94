#pragma once
// The options every posing subcommand shares: --expression, --set, --clip/--time.

#include "model/document/Document.h"
#include "model/pose/MorphTargets.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mien::cli
{

struct PoseOptions
{
  std::optional<std::string> expression;
  std::vector<std::string> assignments; // "PRIMITIVE=VALUE"
  std::optional<std::string> clip;
  std::optional<double> time;
  std::vector<std::string> morphs; // "NAME" or "NAME=WEIGHT": imported morph targets over the pose

  // `clipNeedsTime`: --clip and --time go together (false where the command walks the clip's
  // frames itself).
  void addTo(CLI::App& command, bool clipNeedsTime = true);
  // The project's working pose (or the expression instead), then the clip at the time (`time`
  // when given, else --time), then each --set in order. Throws std::runtime_error with a message
  // for the user on unknown names or bad values.
  model::PrimitiveValues resolve(const model::Document& document, std::optional<double> atTime = std::nullopt) const;
  const model::Clip& findClip(const model::Document& document) const;
  // The pose evaluated, then the --morph targets added (std::runtime_error on unknown names).
  void evaluate(const model::Document& document, const model::PrimitiveValues& values, model::PosedFace& posed) const;
  model::MorphWeights morphWeights(const model::Document& document) const; // checked against the face's targets
};

} // namespace mien::cli
