#include "model/pose/Wrinkles.h"

#include <stdexcept>
#include <string>

namespace mien::model::detail
{

std::vector<float> wrinkleContractions(const Rig& rig, const PrimitiveValues& values, int vertexCount)
{
  std::vector<float> contractions;
  contractions.reserve(rig.wrinkles.size());
  for (const Wrinkle& w : rig.wrinkles)
  {
    const int m = rig.findMuscle(w.muscle);
    if (m < 0)
    {
      throw std::invalid_argument("wrinkle \"" + w.name + "\": the rig has no muscle \"" + w.muscle + "\"");
    }
    if (w.depths.size() != w.vertices.size())
    {
      throw std::invalid_argument("wrinkle \"" + w.name + "\": " + std::to_string(w.depths.size()) +
                                  " depths for " + std::to_string(w.vertices.size()) + " vertices");
    }
    for (const int v : w.vertices)
    {
      if (v < 0 || v >= vertexCount)
      {
        throw std::invalid_argument("wrinkle \"" + w.name + "\" lists vertex " + std::to_string(v) +
                                    ", the mesh has " + std::to_string(vertexCount));
      }
    }
    const float value = values[static_cast<size_t>(m)];
    contractions.push_back(value > 0.0f ? value : 0.0f);
  }
  return contractions;
}

} // namespace mien::model::detail
