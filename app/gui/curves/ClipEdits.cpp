#include "gui/curves/ClipEdits.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mien::gui
{

namespace
{

// The references grouped by curve, each group's indices in descending order so that removing
// them one after another never shifts an index still to be removed.
std::map<std::string, std::vector<std::size_t>> byCurveDescending(const model::Clip& clip,
                                                                  const std::vector<KeyRef>& keys)
{
  std::map<std::string, std::vector<std::size_t>> groups;
  for (const KeyRef& ref : keys)
  {
    if (findKey(clip, ref) != nullptr)
    {
      groups[ref.primitive].push_back(ref.index);
    }
  }
  for (auto& [primitive, indices] : groups)
  {
    std::sort(indices.begin(), indices.end(), std::greater<>());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  }
  return groups;
}

// Index of the key at `time` (keys are unique by time), after an insertion.
std::size_t indexAt(const model::Curve& curve, double time)
{
  const auto& keys = curve.keys();
  const auto it = std::lower_bound(keys.begin(), keys.end(), time - model::Curve::timeTolerance,
                                   [](const model::Key& k, double t) { return k.time < t; });
  return static_cast<std::size_t>(it - keys.begin());
}

void sortUnique(std::vector<KeyRef>* refs)
{
  std::sort(refs->begin(), refs->end());
  refs->erase(std::unique(refs->begin(), refs->end()), refs->end());
}

template <typename Change>
model::Clip changeKeys(const model::Clip& clip, const std::vector<KeyRef>& keys, Change change)
{
  model::Clip result = clip;
  for (const KeyRef& ref : keys)
  {
    if (const model::Key* old = findKey(result, ref))
    {
      model::Key k = *old;
      change(k);
      result.curves[ref.primitive].setKey(ref.index, k); // same time: the index stays
    }
  }
  return result;
}

} // namespace

const model::Key* findKey(const model::Clip& clip, const KeyRef& ref)
{
  const auto it = clip.curves.find(ref.primitive);
  if (it == clip.curves.end() || ref.index >= it->second.size())
  {
    return nullptr;
  }
  return &it->second.keys()[ref.index];
}

double snapToFrame(double time, double fps)
{
  return fps > 0 ? std::round(time * fps) / fps : time;
}

model::Clip moveKeys(const model::Clip& clip, const std::vector<KeyRef>& keys, double dt, double dv, double snapFps,
                     std::vector<KeyRef>* moved)
{
  model::Clip result = clip;
  std::vector<KeyRef> refs;
  for (const auto& [primitive, indices] : byCurveDescending(clip, keys))
  {
    model::Curve& curve = result.curves[primitive];
    // Take all moving keys out first, so a moving key never replaces another moving key's old
    // position, then put them back at their new places.
    std::vector<model::Key> taken;
    for (std::size_t index : indices)
    {
      taken.push_back(curve.keys()[index]);
      curve.removeKey(index);
    }
    std::vector<double> times;
    for (model::Key k : taken)
    {
      k.time = snapToFrame(k.time + dt, snapFps);
      k.value += dv;
      curve.insertKey(k);
      times.push_back(k.time);
    }
    for (double t : times)
    {
      refs.push_back({primitive, indexAt(curve, t)});
    }
  }
  if (moved != nullptr)
  {
    sortUnique(&refs);
    *moved = std::move(refs);
  }
  return result;
}

model::Clip removeKeys(const model::Clip& clip, const std::vector<KeyRef>& keys)
{
  model::Clip result = clip;
  for (const auto& [primitive, indices] : byCurveDescending(clip, keys))
  {
    for (std::size_t index : indices)
    {
      result.curves[primitive].removeKey(index);
    }
  }
  return result;
}

model::Clip setInterpolation(const model::Clip& clip, const std::vector<KeyRef>& keys, model::Interpolation mode)
{
  return changeKeys(clip, keys, [mode](model::Key& k) { k.interpolation = mode; });
}

model::Clip setHandleType(const model::Clip& clip, const std::vector<KeyRef>& keys, model::HandleType type)
{
  return changeKeys(clip, keys, [type](model::Key& k) { k.handle = type; });
}

model::Clip setTangent(const model::Clip& clip, const KeyRef& key, TangentSide side, double slope)
{
  return changeKeys(clip, {key}, [side, slope](model::Key& k) {
    if (k.handle == model::HandleType::Aligned)
    {
      // The curve makes inSlope follow outSlope, so both are set.
      k.inSlope = slope;
      k.outSlope = slope;
      return;
    }
    k.handle = model::HandleType::Free;
    (side == TangentSide::In ? k.inSlope : k.outSlope) = slope;
  });
}

model::Clip insertKeys(const model::Clip& clip, const std::vector<std::string>& primitives, double time,
                       std::vector<KeyRef>* inserted)
{
  model::Clip result = clip;
  std::vector<KeyRef> refs;
  for (const std::string& primitive : primitives)
  {
    model::Curve& curve = result.curves[primitive];
    model::Key k;
    k.time = time;
    k.value = curve.evaluate(time);
    // Reuse the neighbouring key's interpolation so a linear or stepped curve stays so.
    if (!curve.empty())
    {
      const std::size_t next = indexAt(curve, time);
      const model::Key& neighbour = curve.keys()[next > 0 ? next - 1 : 0];
      k.interpolation = neighbour.interpolation;
    }
    refs.push_back({primitive, curve.insertKey(k)});
  }
  if (inserted != nullptr)
  {
    sortUnique(&refs);
    *inserted = std::move(refs);
  }
  return result;
}

std::vector<CopiedKey> copyKeys(const model::Clip& clip, const std::vector<KeyRef>& keys)
{
  std::vector<CopiedKey> copied;
  for (const KeyRef& ref : keys)
  {
    if (const model::Key* k = findKey(clip, ref))
    {
      copied.push_back({ref.primitive, *k});
    }
  }
  if (copied.empty())
  {
    return copied;
  }
  const double start = std::min_element(copied.begin(), copied.end(), [](const auto& a, const auto& b) {
                         return a.key.time < b.key.time;
                       })->key.time;
  for (CopiedKey& c : copied)
  {
    c.key.time -= start;
  }
  return copied;
}

model::Clip pasteKeys(const model::Clip& clip, const std::vector<CopiedKey>& keys, double time,
                      std::vector<KeyRef>* pasted)
{
  model::Clip result = clip;
  std::vector<std::pair<std::string, double>> placed;
  for (const CopiedKey& c : keys)
  {
    model::Key k = c.key;
    k.time += time;
    result.curves[c.primitive].insertKey(k);
    placed.emplace_back(c.primitive, k.time);
  }
  if (pasted != nullptr)
  {
    // Indices only after all insertions: a later key can shift an earlier one's index.
    std::vector<KeyRef> refs;
    for (const auto& [primitive, t] : placed)
    {
      refs.push_back({primitive, indexAt(result.curves[primitive], t)});
    }
    sortUnique(&refs);
    *pasted = std::move(refs);
  }
  return result;
}

model::Clip setExtrapolation(const model::Clip& clip, const std::vector<std::string>& primitives,
                             model::Extrapolation pre, model::Extrapolation post)
{
  model::Clip result = clip;
  for (const std::string& primitive : primitives)
  {
    const auto it = result.curves.find(primitive);
    if (it != result.curves.end())
    {
      it->second.setPreExtrapolation(pre);
      it->second.setPostExtrapolation(post);
    }
  }
  return result;
}

} // namespace mien::gui
