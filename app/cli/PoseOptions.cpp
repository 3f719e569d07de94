#include "cli/PoseOptions.h"

#include "model/pose/MorphTargets.h"
#include "model/pose/PoseEvaluator.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mien::cli
{

void PoseOptions::addTo(CLI::App& command, bool clipNeedsTime)
{
  command.add_option("--expression,-e", expression, "Pose the face with this library expression");
  command.add_option("--set,-s", assignments, "Set a primitive: PRIMITIVE=VALUE (repeatable)")
    ->type_name("PRIMITIVE=VALUE");
  auto* clipOption = command.add_option("--clip", clip, "Evaluate this clip (with --time)");
  auto* timeOption = command.add_option("--time,-t", time, "Time in seconds within --clip");
  if (clipNeedsTime)
  {
    clipOption->needs(timeOption);
  }
  timeOption->needs(clipOption);
  command
    .add_option("--morph", morphs,
                "Add an imported morph target over the pose: NAME or NAME=WEIGHT (repeatable; `mien "
                "info` counts them)")
    ->type_name("NAME[=WEIGHT]");
}

model::MorphWeights PoseOptions::morphWeights(const model::Document& document) const
{
  try
  {
    model::MorphWeights weights;
    for (const std::string& morph : morphs)
    {
      weights.push_back(model::parseMorphWeight(morph));
    }
    model::PosedFace probe{document.face.mesh.restPositions(), document.face.mesh.restNormals(), {}, {}, {}, {}};
    model::addMorphTargets(document.face, weights, probe); // checks the names and weights
    return weights;
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(std::string("--morph: ") + e.what());
  }
}

void PoseOptions::evaluate(const model::Document& document, const model::PrimitiveValues& values,
                           model::PosedFace& posed) const
{
  const model::MorphWeights weights = morphWeights(document);
  model::PoseEvaluator(document.face).evaluate(values, posed);
  model::addMorphTargets(document.face, weights, posed);
}

const model::Clip& PoseOptions::findClip(const model::Document& document) const
{
  const model::Clip* c = clip ? document.findClip(*clip) : nullptr;
  if (c == nullptr)
  {
    std::string names;
    for (const model::Clip& x : document.clips)
    {
      names += (names.empty() ? "" : ", ") + x.name;
    }
    throw std::runtime_error("no clip named \"" + clip.value_or("") +
                             "\" (the project has: " + (names.empty() ? "none" : names) + ")");
  }
  return *c;
}

model::PrimitiveValues PoseOptions::resolve(const model::Document& document, std::optional<double> atTime) const
{
  const model::PrimitiveSet primitives = document.buildPrimitives();
  // The project's working pose (as the workstation left it), unless an expression is asked for.
  model::PrimitiveValues values = model::toValues(document.pose, primitives);
  if (expression)
  {
    const model::Expression* e = document.library.find(*expression);
    if (e == nullptr)
    {
      std::string names;
      for (const model::Expression& x : document.library.expressions())
      {
        names += (names.empty() ? "" : ", ") + x.name;
      }
      throw std::runtime_error("no expression named \"" + *expression +
                               "\" (the library has: " + (names.empty() ? "none" : names) + ")");
    }
    values = model::toValues(*e, primitives);
  }
  if (clip)
  {
    const std::optional<double> t = atTime ? atTime : time;
    if (!t)
    {
      throw std::runtime_error("--clip needs --time (or --frames with render)");
    }
    values = findClip(document).evaluate(*t, primitives, values);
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
      throw std::runtime_error("--set: no primitive named \"" + name + "\" (`mien info --primitives` lists them)");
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
