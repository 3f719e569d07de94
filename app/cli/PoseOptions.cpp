#include "PoseOptions.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mien::cli
{

void PoseOptions::addTo(CLI::App& command)
{
  command.add_option("--expression,-e", expression, "Pose the face with this library expression");
  command.add_option("--set,-s", assignments, "Set a primitive: PRIMITIVE=VALUE (repeatable)")
    ->type_name("PRIMITIVE=VALUE");
  auto* clipOption = command.add_option("--clip", clip, "Evaluate this clip (with --time)");
  auto* timeOption = command.add_option("--time,-t", time, "Time in seconds within --clip");
  clipOption->needs(timeOption);
  timeOption->needs(clipOption);
}

PrimitiveValues PoseOptions::resolve(const Document& document) const
{
  const PrimitiveSet primitives = document.primitives();
  PrimitiveValues values = primitives.defaults();
  if (expression)
  {
    const Expression* e = document.library.find(*expression);
    if (e == nullptr)
    {
      std::string names;
      for (const Expression& x : document.library.expressions())
      {
        names += (names.empty() ? "" : ", ") + x.name;
      }
      throw std::runtime_error("no expression named \"" + *expression + "\" (the library has: " +
                               (names.empty() ? "none" : names) + ")");
    }
    values = toValues(*e, primitives);
  }
  if (clip)
  {
    const Clip* c = document.findClip(*clip);
    if (c == nullptr)
    {
      throw std::runtime_error("no clip named \"" + *clip + "\"");
    }
    values = c->evaluate(*time, primitives, values);
  }
  for (const std::string& assignment : assignments)
  {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
    {
      throw std::runtime_error("--set expects PRIMITIVE=VALUE, got \"" + assignment + "\"");
    }
    const std::string name = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    const auto index = primitives.find(name);
    if (!index)
    {
      throw std::runtime_error("--set: no primitive named \"" + name +
                               "\" (`mien info --primitives` lists them)");
    }
    float value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
    {
      throw std::runtime_error("--set " + name + ": expected a number, got \"" + text + "\"");
    }
    values[static_cast<size_t>(*index)] = value;
  }
  return values;
}

} // namespace mien::cli
