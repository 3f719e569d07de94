#include "model/document/RigEdits.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace mien::model
{

namespace
{

const std::vector<std::pair<std::string, std::string>> sidePrefixes{
  {"Left_", "Right_"}, {"left_", "right_"}, {"Left ", "Right "}, {"left ", "right "}, {"L_", "R_"}, {"l_", "r_"}};

} // namespace

std::string mirroredMuscleName(const std::string& name, Side side)
{
  for (const auto& [left, right] : sidePrefixes)
  {
    if (name.rfind(left, 0) == 0)
    {
      return right + name.substr(left.size());
    }
    if (name.rfind(right, 0) == 0)
    {
      return left + name.substr(right.size());
    }
  }
  return (side == Side::Left ? "Right_" : "Left_") + name;
}

Muscle mirroredMuscle(const Muscle& muscle)
{
  Muscle m = reflectedAcrossX(muscle);
  m.side = muscle.side == Side::Left ? Side::Right : muscle.side == Side::Right ? Side::Left : Side::Centre;
  m.name = mirroredMuscleName(muscle.name, muscle.side);
  m.mirror = muscle.name;
  return m;
}

int mirrorMuscle(Rig& rig, int index)
{
  Muscle& source = rig.muscles.at(static_cast<size_t>(index));
  if (source.side == Side::Centre)
  {
    return index;
  }
  Muscle partner = mirroredMuscle(source);
  int at = source.mirror.empty() ? -1 : rig.findMuscle(source.mirror);
  if (at < 0)
  {
    at = rig.findMuscle(partner.name);
  }
  if (at >= 0)
  {
    partner.name = rig.muscles[static_cast<size_t>(at)].name; // keep the partner's own name
    rig.muscles[static_cast<size_t>(at)] = partner;
  }
  else
  {
    rig.muscles.push_back(partner);
    at = static_cast<int>(rig.muscles.size()) - 1;
  }
  rig.muscles[static_cast<size_t>(index)].mirror = rig.muscles[static_cast<size_t>(at)].name;
  return at;
}

void renameMuscle(Rig& rig, int index, const std::string& to)
{
  Muscle& muscle = rig.muscles.at(static_cast<size_t>(index));
  const std::string from = muscle.name;
  muscle.name = to;
  for (Muscle& other : rig.muscles)
  {
    if (other.mirror == from)
    {
      other.mirror = to;
    }
  }
  for (Wrinkle& w : rig.wrinkles)
  {
    if (w.muscle == from)
    {
      w.muscle = to;
    }
  }
}

void removeMuscle(Rig& rig, int index)
{
  const std::string name = rig.muscles.at(static_cast<size_t>(index)).name;
  rig.muscles.erase(rig.muscles.begin() + index);
  for (Muscle& other : rig.muscles)
  {
    if (other.mirror == name)
    {
      other.mirror.clear();
    }
  }
  std::erase_if(rig.wrinkles, [&](const Wrinkle& w) { return w.muscle == name; });
}

void followPartner(Rig& rig, int index)
{
  const Muscle& source = rig.muscles.at(static_cast<size_t>(index));
  if (source.mirror.empty() || source.side == Side::Centre)
  {
    return;
  }
  const int at = rig.findMuscle(source.mirror);
  if (at < 0 || at == index)
  {
    return;
  }
  // The partner takes the source's kind and reflected shape, and keeps its own name, side and mirror.
  Muscle& partner = rig.muscles[static_cast<size_t>(at)];
  Muscle moved = reflectedAcrossX(source);
  moved.name = partner.name;
  moved.side = partner.side;
  moved.mirror = partner.mirror;
  partner = std::move(moved);
}

void renameReferences(const std::string& from, const std::string& to, ExpressionLibrary& library,
                      std::vector<Clip>& clips, Expression& pose)
{
  if (to.empty())
  {
    throw std::invalid_argument("a name cannot be empty");
  }
  if (from == to)
  {
    return;
  }
  const auto renameIn = [&](std::map<std::string, float>& values, const std::string& where) {
    if (values.count(to) != 0)
    {
      throw std::invalid_argument("\"" + to + "\" is already used in " + where);
    }
    if (auto node = values.extract(from))
    {
      node.key() = to;
      values.insert(std::move(node));
    }
  };
  ExpressionLibrary renamed;
  for (Expression e : library.expressions())
  {
    renameIn(e.values, "expression \"" + e.name + "\"");
    renamed.add(std::move(e));
  }
  std::vector<Clip> newClips = clips;
  for (Clip& clip : newClips)
  {
    if (clip.curves.count(to) != 0)
    {
      throw std::invalid_argument("\"" + to + "\" is already used in clip \"" + clip.name + "\"");
    }
    if (auto node = clip.curves.extract(from))
    {
      node.key() = to;
      clip.curves.insert(std::move(node));
    }
  }
  Expression newPose = pose;
  renameIn(newPose.values, "the current pose");
  library = std::move(renamed);
  clips = std::move(newClips);
  pose = std::move(newPose);
}

void paintTag(TagSet& tags, const std::string& name, const std::vector<int>& vertices,
              const std::vector<float>& strength, bool erase)
{
  Tag* tag = tags.find(name);
  if (tag == nullptr)
  {
    if (erase)
    {
      return;
    }
    tags.set(Tag{name, {}, {}});
    tag = tags.find(name);
  }
  std::unordered_map<int, size_t> at;
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    at[tag->vertices[i]] = i;
  }
  for (size_t i = 0; i < vertices.size() && i < strength.size(); ++i)
  {
    const float s = std::clamp(strength[i], 0.0f, 1.0f);
    const auto found = at.find(vertices[i]);
    if (found == at.end())
    {
      if (!erase && s > 0)
      {
        at[vertices[i]] = tag->vertices.size();
        tag->vertices.push_back(vertices[i]);
        tag->weights.push_back(s);
      }
      continue;
    }
    float& w = tag->weights[found->second];
    w = erase ? w * (1.0f - s) : w + (1.0f - w) * s;
  }
  // Vertices painted away leave the tag (kept in order).
  Tag kept{tag->name, {}, {}};
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    if (tag->weights[i] > 1e-3f)
    {
      kept.vertices.push_back(tag->vertices[i]);
      kept.weights.push_back(std::min(1.0f, tag->weights[i]));
    }
  }
  *tag = std::move(kept);
}

void smoothTag(TagSet& tags, const std::string& name, const std::vector<std::vector<int>>& neighbours, int iterations)
{
  Tag* tag = tags.find(name);
  if (tag == nullptr)
  {
    return;
  }
  for (int it = 0; it < iterations; ++it)
  {
    std::unordered_map<int, float> weight;
    for (size_t i = 0; i < tag->vertices.size(); ++i)
    {
      weight[tag->vertices[i]] = tag->weights[i];
    }
    for (size_t i = 0; i < tag->vertices.size(); ++i)
    {
      const int v = tag->vertices[i];
      if (v < 0 || v >= static_cast<int>(neighbours.size()) || neighbours[static_cast<size_t>(v)].empty())
      {
        continue;
      }
      float sum = weight[v];
      for (const int n : neighbours[static_cast<size_t>(v)])
      {
        const auto found = weight.find(n);
        sum += found == weight.end() ? 0.0f : found->second;
      }
      tag->weights[i] = sum / static_cast<float>(neighbours[static_cast<size_t>(v)].size() + 1);
    }
  }
}

} // namespace mien::model
