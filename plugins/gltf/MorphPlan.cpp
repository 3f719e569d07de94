#include "gltf/MorphPlan.h"

#include "model/vocabulary/DefaultVocabularies.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mien::gltf
{

ClipTargets parseClipTargets(const std::string& text, const std::string& owner)
{
  if (text == "frames")
  {
    return ClipTargets::frames;
  }
  if (text == "none")
  {
    return ClipTargets::none;
  }
  throw std::invalid_argument(owner + ": option 'clip_targets': '" + text +
                              "' is not one of: frames (every sampled frame a morph target), none (no animations)");
}

TargetNames parseTargetNames(const std::string& text, const std::string& owner)
{
  if (text == "expressions")
  {
    return TargetNames::expressions;
  }
  if (text == "arkit")
  {
    return TargetNames::arkit;
  }
  throw std::invalid_argument(owner + ": option 'target_names': '" + text +
                              "' is not one of: expressions (the library's), arkit (ARKit's 52 blend shapes, those "
                              "the face can make)");
}

FrameRange clipFrames(const model::Clip& clip, double fps)
{
  // A key set on a frame (keys snap to frames) must land on that frame, not one beside it.
  constexpr double slack = 1e-6;
  // Key times reach 1e30: clamped before converting (beyond long long is undefined behaviour);
  // a range that long is refused by the target limit anyway.
  constexpr double farthest = 1e15;
  const double first = std::clamp(std::floor(clip.startTime() * fps + slack), 0.0, farthest);
  const double last = std::clamp(std::ceil(clip.endTime() * fps - slack), first, farthest);
  return {static_cast<long long>(first), static_cast<long long>(last)};
}

MorphPlan planMorphTargets(const model::Document& doc, bool expressions, ClipTargets clipTargets, double fps,
                           std::size_t maxTargets, TargetNames names)
{
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  MorphPlan plan;
  if (names == TargetNames::arkit)
  {
    std::vector<std::string> missing; // another face: its shapes make what they can
    const model::Vocabularies layers = model::projectVocabularies(primitives, doc.vocabularies, &missing);
    const model::Vocabulary& arkit = *layers.find("arkit");
    for (const model::VocabularyUnit& shape : arkit.units())
    {
      if (shape.supported() && !shape.weights.empty())
      {
        plan.targets.push_back({shape.name, arkit.evaluate({{shape.name, 1.0f}}, primitives.defaults())});
      }
    }
  }
  else if (expressions)
  {
    for (const model::Expression& expression : doc.library.expressions())
    {
      plan.targets.push_back({expression.name, model::toValues(expression, primitives)});
    }
  }
  plan.expressionCount = static_cast<int>(plan.targets.size());
  if (clipTargets == ClipTargets::none)
  {
    return plan;
  }
  // Counted before anything is evaluated, so a refusal costs nothing.
  std::size_t total = plan.targets.size();
  for (const model::Clip& clip : doc.clips)
  {
    total += static_cast<std::size_t>(clipFrames(clip, fps > 0 ? fps : clip.fps).count());
  }
  if (total > maxTargets)
  {
    throw std::length_error(std::to_string(total) + " morph targets (" + std::to_string(plan.expressionCount) +
                            " expressions and " + std::to_string(total - plan.targets.size()) +
                            " clip frames) are more than " + std::to_string(maxTargets) +
                            "; lower the option fps, or set clip_targets=none");
  }
  for (const model::Clip& clip : doc.clips)
  {
    const double rate = fps > 0 ? fps : clip.fps;
    const FrameRange frames = clipFrames(clip, rate);
    PlannedClip planned{clip.name, static_cast<int>(plan.targets.size()), {}};
    for (long long f = frames.first; f <= frames.last; ++f)
    {
      const double time = static_cast<double>(f) / rate;
      plan.targets.push_back(
        {clip.name + "@" + std::to_string(f), clip.evaluate(time, primitives, primitives.defaults())});
      planned.times.push_back(static_cast<float>(time));
    }
    plan.clips.push_back(std::move(planned));
  }
  return plan;
}

} // namespace mien::gltf
