#pragma once
// The options every posing subcommand shares: --expression, --set, --clip/--time.

#include "Document.h"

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

  void addTo(CLI::App& command);
  // Defaults, then the expression, then the clip at the time, then each --set in order.
  // Throws std::runtime_error with a message for the user on unknown names or bad values.
  PrimitiveValues resolve(const Document& document) const;
};

} // namespace mien::cli
